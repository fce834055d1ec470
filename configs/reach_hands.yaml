# Fig. 4(b) (Sec. III-D): on one foot, the other sole and both hands as floating points, model II.
name: reach_hands
description: "Fig. 4(b): one sole in contact (alpha = 4), the other sole and both hands floating (beta = 12), 0.2 Hz targets, model II, DART contact"
model: model_ii
duration: 12.0            # s: 10 s (two periods) of the 0.2 Hz targets
sim:
  physics_step: 0.001     # s (DART's constraint contact at 1 ms, as configs/squat_full_body.yaml)
  control_period: 0.001   # s
  log_period: 0.005       # s
  loop: compiled          # repro.fast: the same laws in numba (docs/performance.md); python: the loop of another --controller
  contact:
    model: dart           # DART's LCP contact with Coulomb friction, the paper's "advanced" contact for model II
    friction: 1.0
initial:
  knee: 1.1               # rad, as configs/reach.yaml
controller:
  com:                    # eq. 23; z is not controlled in this scenario (only damped by kd_z)
    kp_xy: 100.0          # N/m
    kd_xy: 50.0           # N s/m
    kp_z: 5000.0          # N/m (unused: no height reference)
    kd_z: 500.0           # N s/m
  gaf:
    fz_min: 150.0         # N
    zmp_margin: 0.0       # m
  distribution: pinv
  damping:
    legs: 2.0             # N m s/rad
    torso: 8.0            # N m s/rad
    arms: 0.2             # N m s/rad (docs/model_ii.md: explicit damping stable at 1 ms)
  attitude:
    kp: 1000.0            # N m/rad
    kd: 10.0              # N m s/rad
  pelvis:                 # departure: pelvis roll/pitch hold
    enabled: true
    kp: 1000.0            # N m/rad
    kd: 100.0             # N m s/rad
  swing:                  # eqs. 14-15, per floating point (4 sole corners, 4 points per hand)
    kp: 1000.0            # N/m
    kd: 10.0              # N s/m
    points: corners
    compensate: true      # eq. 15 (all 12 floating points)
  yaw:                    # eqs. 19-21
    heading: true         # eq. 19
    kp: 1000.0            # N m/rad
    kd: 10.0              # N m s/rad
    compensate_swing: true  # eq. 20 over all 12 floating points (sole and hands)
scenario:
  type: reach_hands
  support: left
  shift_time: 1.5         # s, CoM moved over the left sole
  lift_time: 0.5          # s
  frequency: 0.2          # Hz (paper)
  amplitude: [0.10, 0.05, 0.04]   # m, swing sole x y z (as configs/reach.yaml)
  phase: [0.0, 1.5708, 0.0]       # rad
  offset: [0.0, 0.04, 0.10]       # m
  hand_frequency: 0.2     # Hz (as the sole's)
  hand_amplitude: [0.10, 0.05, 0.05]  # m, x y z (y outward; paper: not stated)
  hand_phase: [0.0, 1.5708, 0.0]      # rad
  hand_offset: [0.15, 0.0, 0.15]      # m, centre forward and up from the hanging hand (elbow bent)
