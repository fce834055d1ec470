# Fig. 12: speed-controlled symmetric walking on model I (Sec. V-C): x_C velocity reference 1 m/s in eq. 23.
# Paper values: f_xu = f_yu = 0, CoM height held, switching stride 0.15 m, torso reference 0,
# swing by eq. 14, yaw by eq. 21, pushes 1500/1500/1000/1000/500 N for 0.1 s on the base link.
# The SWC readings and departures marked "departure" are measured in docs/walking.md. The gait's numbers
# (swing gains, CoM height, clearance, landing, lead, stride law, width bound) come from a local random search
# (docs/walking.md, appendix, session 7): it survives the push started at 3 of 5 instants 40 ms apart (4.00, 4.04,
# 4.16 s) and each survivor walks 0.90-0.91 m/s over its last 2 s; configs/studies/push_phase_speed_walking.yaml.
# That search ran with eq. 20's printed sign; with the sign corrected it walked 0.81 m/s, and with its landing
# departure then retired (the only one whose removal helped, docs/walking.md) 0.83 m/s (REPORT.md). Eq. 21's yaw
# gain is 300 N m/rad, chosen by configs/studies/yaw_gain_search_speed_walking.yaml (docs/walking.md, "Eq. 21's yaw
# gain on the SWC configs"): at 1000 the stance sole spins after the push.
name: speed_walking
description: "Fig. 12: speed-controlled symmetric walking to 1 m/s (eq. 23 on the CoM velocity), -1500 N push at 4 s, model I"
model: model_i
duration: 12.0            # s (>= 12 s)
sim:
  physics_step: 0.0005    # s
  control_period: 0.001   # s
  log_period: 0.005       # s
  loop: compiled          # repro.fast with the compiled QP step between its two parts (docs/performance.md); python: the loop its reference was made in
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
    kp_xy: 0.0            # N/m: x position not controlled (eq. 23 with a velocity reference only)
    kd_xy: 50.0           # N s/m, paper's horizontal K_DC, on the forward velocity (y left free)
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
    kd: 32.83             # N s/m per corner (departure: paper 10, the sole oscillates)
    kp_z: 2139.0          # N/m per corner, departure: a stiffer vertical swing (eq. 14 has one gain on all axes)
    kd_z: 78.41           # N s/m per corner, so that the sole lands within the step above 0.5 m/s
                          # (without them this config falls at 5.3 s unpushed: docs/walking.md, appendix, session 7)
    points: corners
    compensate: true
    attitude_kp: 50.0     # N m/rad, departure: swing-sole level through its ankle
    attitude_kd: 0.5      # N m s/rad
  yaw:                    # eq. 21 with eqs. 19 and 20
    heading: true
    kp: 300.0             # N m/rad, departure (paper: 1000): configs/studies/yaw_gain_search_speed_walking.yaml's choice
    kd: 10.0              # N m s/rad
    compensate_swing: true
scenario:
  type: walking
  com_height: 0.6909      # m (paper: 0.8 m on its model; ours stands at 0.787 m with straight legs; a crouched
                          # gait, push_walking holds 0.74 m)
  stride: 0.15            # m, switching stride (paper)
  clearance: 0.09809      # m, clearance at d_xy = 0 (paper: not stated)
  mirror: sole            # reading: mirror the stance sole's centre (the printed ZMP jumps at exchanges)
  distance: target        # d_xy of the mirrored target
  stride_axes: heading    # departure: stride along the CoM heading (the lateral spacing would eat it)
  landing: 1.0            # printed (clearance zero at dbar); the search's 0.8215 retired with eq. 20 corrected: at
                          # 1.0 the push is survived at 4 of 8 instants 4.00-4.28 s (3 at 0.8215) and 1.3 m/s is
                          # walked for 12 s (docs/walking.md, "The departures measured again")
  touchdown_height: 0.01  # m, a sole within 1 cm of the ground counts as down
  lead_time: 0.001191     # s, departure: mirror through the CoM 1.2 ms ahead (swing lag)
  land_on_stride: true    # departure: the sole comes to rest on the stride circle
  lateral_velocity_gain: 1.0   # departure: lateral capture-point feedback on the swing target
  min_swing_time: 0.15    # s
  stride_per_speed: 0.2583  # s, footnote 5 ("the switching stride may vary acc. the walking speed"):
                          # stride = max(0.15 m, 0.2583 s x |v_C|); without it this config walks unpushed but
                          # falls after the push at all five instants 4.00-4.16 s
  step_width: [0.0, 0.1269]  # m, departure: the swing target at most 0.127 m sideways of the stance sole
                          # (without it this config falls at 10.4 s unpushed)
  first_stance: left
  speed: 1.0              # m/s, desired forward CoM velocity (paper)
  speed_ramp: 3.0         # s, departure: the reference ramps from 0.5 to 1 m/s (with a step the push is
                          # survived at 2 of the 5 instants, not at 4.00 s)
  pushes:
    - {start: 4.0, duration: 0.1, force: [-1500.0, 0.0, 0.0]}   # -1500 N during 4.0-4.1 s (paper)
