# Figs. 9-10: continuous reaching with one leg, balancing on the other, model I (Sec. V-B).
name: reach
description: "Figs. 9-10: leg reach on one foot (0.2 Hz swing-foot targets), model I, corner-spring contact"
model: model_i
duration: 22.0            # s (>= 20 s of reaching)
sim:
  physics_step: 0.0005    # s
  control_period: 0.001   # s
  log_period: 0.005       # s
  loop: compiled          # repro.fast: the Python loop's laws in numba, 8x faster (docs/performance.md); python: the reference
  contact:
    model: corner_springs
    stiffness: 1.0e5      # N/m per corner
    damping: 300.0        # N s/m per corner
    tangential_stiffness: 1.0e5  # N/m
    tangential_damping: 300.0    # N s/m
    friction: 1.0
initial:
  knee: 1.1               # rad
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
  attitude:
    kp: 1000.0            # N m/rad
    kd: 10.0              # N m s/rad
  pelvis:                 # departure: pelvis roll/pitch hold
    enabled: true
    kp: 1000.0            # N m/rad
    kd: 100.0             # N m s/rad
  swing:                  # eqs. 14-15, per floating point (the 4 swing-sole corners)
    kp: 1000.0            # N/m
    kd: 10.0              # N s/m
    points: corners
    compensate: true      # eq. 15
  yaw:                    # eqs. 19-21
    heading: true         # eq. 19
    kp: 1000.0            # N m/rad
    kd: 10.0              # N m s/rad
    compensate_swing: true  # eq. 20
scenario:
  type: reach
  support: left
  shift_time: 1.5         # s, CoM moved over the left sole
  lift_time: 0.5          # s
  frequency: 0.2          # Hz (paper)
  amplitude: [0.10, 0.05, 0.04]   # m, x y z (paper: not stated)
  phase: [0.0, 1.5708, 0.0]       # rad
  offset: [0.0, 0.04, 0.10]       # m, centre from the initial right sole (y outward)
