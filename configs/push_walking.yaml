# Fig. 11: externally driven symmetric walking on model I, pushed on the base link (Sec. V-C).
# Paper values: f_xu = f_yu = 0, CoM height held, switching stride 0.15 m, torso reference 0,
# swing by eq. 14, yaw by eq. 21, pushes 1500/1500/1000/1000/500 N for 0.1 s on the base link.
# The SWC readings and departures marked "departure" are measured in docs/walking.md.
name: push_walking
description: "Fig. 11: symmetric walking (eq. 22) at 0.5 m/s pushed 1500/1500/1000/1000/500 N, model I"
model: model_i
duration: 19.0            # s: pushes at 4, 7, 10, 13, 16 s; >= 2 s after the last
sim:
  physics_step: 0.0005    # s
  control_period: 0.001   # s
  log_period: 0.005       # s
  loop: compiled          # repro.fast: the same laws in numba (docs/performance.md); python: the loop of another --controller
  contact:
    model: corner_springs
    stiffness: 1.0e5      # N/m per corner
    damping: 300.0        # N s/m per corner
    tangential_stiffness: 1.0e5  # N/m
    tangential_damping: 300.0    # N s/m
    friction: 1.0
  ankle_damping: 20.0     # N m s/rad, departure: passive ankle damping (without it a sole rolled onto an edge
                          # spins into DART's 30 rad/s joint velocity limit: docs/walking.md)
  torque_limits: true     # clamp to the URDF effort (realistic for 75 kg, docs/torque_limits.md; the paper had none): issue 20's walking results with the limits on
initial:                  # the documented initial state: the symmetric exchange instant of SWC
  knee: 0.85              # rad: CoM near the walking height
  feet_y: 0.05            # m, sole centres 0.10 m apart
  feet_x: [0.075, -0.075] # m, left sole ahead, right behind: d_xy = dbar at t = 0
  com_velocity: [0.5, 0.0, 0.0]  # m/s
controller:
  com:                    # eq. 23: horizontal balancing off (f_xu = f_yu = 0), height held
    kp_xy: 0.0            # N/m
    kd_xy: 0.0            # N s/m
    kp_z: 5000.0          # N/m
    kd_z: 500.0           # N s/m
  gaf:
    fz_min: 150.0         # N
    zmp_margin: 0.0       # m
  distribution: qp        # departure: unilateral corners (the pseudo-inverse pulls at the sole's edges)
  damping:
    legs: 2.0             # N m s/rad
    torso: 8.0            # N m s/rad
  attitude:               # eq. 24, torso attitude reference zero
    kp: 1000.0            # N m/rad
    kd: 10.0              # N m s/rad
  pelvis:                 # departure: pelvis roll/pitch hold
    enabled: true
    kp: 1000.0            # N m/rad
    kd: 100.0             # N m s/rad
  swing:                  # eq. 14 on the 4 swing-sole corners, eq. 15 on
    kp: 1000.0            # N/m per corner (paper)
    kd: 50.0              # N s/m per corner (departure: paper 10, the sole oscillates)
    points: corners
    compensate: true
    attitude_kp: 50.0     # N m/rad, departure: swing-sole level through its ankle
    attitude_kd: 0.5      # N m s/rad
  yaw:                    # eq. 21 with eqs. 19 and 20
    heading: true
    kp: 1000.0            # N m/rad
    kd: 10.0              # N m s/rad
    compensate_swing: true
scenario:
  type: walking
  com_height: 0.74        # m (paper: 0.8 m on its model; ours stands at 0.787 m with straight legs)
  stride: 0.15            # m, switching stride (paper)
  clearance: 0.08         # m, clearance at d_xy = 0 (paper: not stated)
  mirror: sole            # reading: mirror the stance sole's centre (the printed ZMP jumps at exchanges)
  distance: target        # d_xy of the mirrored target
  stride_axes: heading    # departure: stride along the CoM heading (the lateral spacing would eat it)
  landing: 0.8            # departure: clearance zero at 0.8 dbar so the lagging sole is down by dbar
  touchdown_height: 0.01  # m, a sole within 1 cm of the ground counts as down
  lead_time: 0.03         # s, departure: mirror through the CoM 30 ms ahead (swing lag)
  lead_fade: 0.25         # the lead fades in over a quarter stride past the stance sole (no jump at lift-off)
  stride_per_speed: 0.3   # s, footnote 5: stride = max(0.15 m, 0.3 s x |v_C|) (fixed 0.15 m up to 0.5 m/s)
  land_on_stride: true    # departure: the sole comes to rest on the stride circle
  lateral_velocity_gain: 1.0   # departure: lateral capture-point feedback on the swing target
  min_swing_time: 0.15    # s
  first_stance: left
  speed: null             # f_xu = 0
  pushes:                 # on the base link, 0.1 s each (paper's order and magnitudes)
    - {start: 4.0, duration: 0.1, force: [-1500.0, 0.0, 0.0]}   # from the front
    - {start: 7.0, duration: 0.1, force: [1500.0, 0.0, 0.0]}    # from the back
    - {start: 10.0, duration: 0.1, force: [0.0, -1000.0, 0.0]}  # from the left
    - {start: 13.0, duration: 0.1, force: [0.0, 1000.0, 0.0]}   # from the right
    - {start: 16.0, duration: 0.1, force: [0.0, -500.0, 0.0]}   # from the left
