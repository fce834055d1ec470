# Fig. 12 as printed: speed-controlled symmetric walking on model I (Sec. V-C), eq. 22 with the paper's gains and
# structure, the paper's errata only (README "Departures": eqs. 10, 12, 13, 17, 20's sign, 22's third row; each fixed
# in the code for every config) and what the contact model itself needs. None of the shipped walking configs' readings and
# departures: the swing sole mirrors the truncated ZMP (eq. 22), d_xy is measured on the actual swing sole, no lead,
# no capture-point feedback, no stride law, the pseudo-inverse distribution (eq. 10), no pelvis hold, swing gains
# (1000, 10). Its figure and verdict sit beside speed_walking's (the stepping layer) in REPORT.md.
name: speed_walking_printed
description: "Fig. 12 as printed: speed-controlled symmetric walking to 1 m/s (eq. 23 on the CoM velocity, paper's gains, errata only), -1500 N push at 4 s, model I"
model: model_i
duration: 12.0            # s (>= 12 s, as speed_walking)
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
  ankle_damping: 0.0      # N m s/rad: none, as the paper's model. push_walking's 20 N m s/rad does not keep DART's 30 rad/s
                          # joint velocity limit away here (it moves the first hit from an ankle roll at 0.59 s to a hip
                          # roll at 0.49 s, and the fall from 1.30 to 1.09 s): the controller itself diverges first
  torque_limits: true     # clamp to the URDF effort (realistic for 75 kg, docs/torque_limits.md; the paper had none)
initial:                  # the documented initial state: the symmetric exchange instant of SWC (as push_walking)
  knee: 0.85              # rad: CoM near the walking height
  feet_y: 0.05            # m, sole centres 0.10 m apart
  feet_x: [0.075, -0.075] # m, left sole ahead, right behind: d_xy = dbar at t = 0
  com_velocity: [0.5, 0.0, 0.0]  # m/s
controller:
  com:                    # eq. 23: horizontal balancing off (f_xu = f_yu = 0), height held
    kp_xy: 0.0            # N/m: x position not controlled (eq. 23 with a velocity reference only)
    kd_xy: 50.0           # N s/m, paper's horizontal K_DC, on the forward velocity (y left free)
    kp_z: 5000.0          # N/m
    kd_z: 500.0           # N s/m
  gaf:
    fz_min: 150.0         # N
    zmp_margin: 0.0       # m
  distribution: pinv      # eq. 10 (paper)
  damping:
    legs: 2.0             # N m s/rad
    torso: 8.0            # N m s/rad
  attitude:               # eq. 24, torso attitude reference zero
    kp: 1000.0            # N m/rad
    kd: 10.0              # N m s/rad
  pelvis:
    enabled: false        # the paper holds no pelvis attitude
  swing:                  # eq. 14 on the 4 swing-sole corners (Fig. 4(b)), eq. 15 on
    kp: 1000.0            # N/m per corner (paper)
    kd: 10.0              # N s/m per corner (paper)
    points: corners
    compensate: true
    attitude_kp: 0.0      # N m/rad: no swing-sole attitude control (paper)
    attitude_kd: 0.0      # N m s/rad
  yaw:                    # eq. 21 with eqs. 19 and 20 (eq. 20 with its sign corrected, an erratum)
    heading: true
    kp: 1000.0            # N m/rad
    kd: 10.0              # N m s/rad
    compensate_swing: true
scenario:
  type: walking
  com_height: 0.74        # m (paper: 0.8 m on its model; ours stands at 0.787 m with straight legs)
  stride: 0.15            # m, switching stride (paper)
  clearance: 0.08         # m, clearance at d_xy = 0 (paper: not stated; as push_walking)
  mirror: zmp             # eq. 22: the swing sole mirrors the (truncated) ZMP through the CoM
  distance: foot          # eq. 22: d_xy of the actual swing sole
  stride_axes: xy         # eq. 22: d_xy over both horizontal axes
  landing: 1.0            # the clearance reaches zero at the switching stride (as printed)
  touchdown_height: 0.0   # m: touchdown = contact
  lead_time: 0.0          # s: no lead
  lateral_velocity_gain: 0.0
  stride_per_speed: 0.0   # s: fixed switching stride
  land_on_stride: false
  min_swing_time: 0.15    # s, a reading (what counts as touchdown; as push_walking)
  first_stance: left
  speed: 1.0              # m/s, desired forward CoM velocity (paper)
  speed_ramp: 0.0         # s: a step, as printed
  pushes:
    - {start: 4.0, duration: 0.1, force: [-1500.0, 0.0, 0.0]}   # -1500 N during 4.0-4.1 s (paper)
