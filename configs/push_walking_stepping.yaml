# Fig. 11 with the stepping layer (beyond the paper; issue 20): Fig. 11's five pushes on a gait whose steps come from
# the stepping layer and whose ZMP comes from a DCM tracking law (scenario.stepping, balance: dcm) instead of SWC's
# mirror (eq. 22) with f_xu = f_yu = 0. The gait (swing gains, CoM height) is speed_walking_stepping's; without a
# speed reference the layer keeps the speed it walks (speed_memory). Its numbers come from the searches in
# docs/walking.md, "The stepping layer" (chosen on unpushed runs and single pushes other than Fig. 11's schedule); the
# fields marked "speed_keeping_schedule_search" from configs/studies/speed_keeping_schedule_search.yaml (16 offsets of the
# schedule that the evaluation does not use), held out on push_offsets_stepping's 16 offsets
# (speed_keeping_offsets_stepping: 2/16 schedules survived against 0/16, verdict 4 of 7 against 2 of 7; docs/walking.md,
# "Keeping the speed a push gives"), unfreeze_distance from unfreeze_schedule_search (held out 3/16), the pelvis
# hold's damping from pelvis_hold_schedule_search (held out 5/16), and the CoM height, the lift and outward_deadbeat
# from rescreen_schedule_search and outward_schedule_search (56 tuning offsets; held out on 72, 27 schedules against
# 17, sign test p = 0.015; docs/walking.md, "The lateral deviation the next step cannot take"). REPORT.md gives
# it its own verdict beside push_walking_printed and push_walking.
name: push_walking_stepping
description: "Fig. 11: walking with the stepping layer (DCM balance and placement) pushed 1500/1500/1000/1000/500 N, model I"
duration: 19.0            # s: pushes at 4, 7, 10, 13, 16 s; >= 2 s after the last
model: model_i
sim:
  physics_step: 0.0005    # s
  control_period: 0.001   # s
  log_period: 0.005       # s
  loop: compiled          # repro.fast; the stepping layer's tick is compiled calls made from Python (docs/performance.md)
  contact:
    model: corner_springs
    stiffness: 1.0e5      # N/m per corner
    damping: 300.0        # N s/m per corner
    tangential_stiffness: 1.0e5  # N/m
    tangential_damping: 300.0    # N s/m
    friction: 1.0
  ankle_damping: 20.0     # N m s/rad, departure: passive ankle damping (as push_walking, speed_walking)
  torque_limits: true     # clamp to the URDF effort (realistic for 75 kg, docs/torque_limits.md; the paper had none): issue 20's walking results with the limits on
initial:                  # the documented initial state of the walking configs
  knee: 0.85              # rad
  feet_y: 0.05            # m, sole centres 0.10 m apart
  feet_x: [0.075, -0.075] # m, left sole ahead, right behind
  com_velocity: [0.5, 0.0, 0.0]  # m/s
controller:
  com:                    # departure: eq. 23 on the height only; the horizontal GAF is M omega^2 (r_C - ZMP) of the
    kp_xy: 0.0            # stepping layer's DCM tracking law (scenario.stepping.balance: dcm), given as M r_C,des''
    kd_xy: 0.0            # through the feed-forward (the paper: f_xu = f_yu = 0 in Fig. 11, K_DC on the speed in Fig. 12)
    kp_z: 5000.0          # N/m (paper)
    kd_z: 500.0           # N s/m (paper)
    feedforward: true     # departure: M r_C,des'', the DCM law's horizontal acceleration
  gaf:
    fz_min: 150.0         # N
    zmp_margin: 0.0       # m
  distribution: qp        # departure: unilateral corners (the pseudo-inverse pulls at the sole's edges)
  damping:
    legs: 2.0             # N m s/rad (paper)
    torso: 8.0            # N m s/rad (paper)
    ankle_model: 20.0     # N m s/rad, departure: the passive ankle damper (sim.ankle_damping) fed forward ...
    ankle_feedforward: all  # ... on every sole (speed_keeping_schedule_search)
  ankle_bound:            # departure: every stance ankle's torque within its sole's room (speed_keeping_schedule_search)
    enabled: true
    damper: 20.0          # N m s/rad, the passive damper it counts (= ankle_model)
  attitude:               # eq. 24, torso attitude reference zero
    kp: 1000.0            # N m/rad (paper)
    kd: 10.0              # N m s/rad (paper)
    yaw: pelvis           # departure: eq. 24's yaw relative to the pelvis, "a local feedback" (speed_keeping_schedule_search)
  pelvis:                 # departure: pelvis roll/pitch hold
    enabled: true
    kp: 1000.0            # N m/rad
    kd: 250.0             # N m s/rad (100 before pelvis_hold_schedule_search: held out 5/16 schedules against 3/16)
  swing:                  # eq. 14 on the 4 swing-sole corners, eq. 15 on; the gains of speed_walking
    kp: 1000.0            # N/m per corner (paper)
    kd: 32.83             # N s/m per corner (departure: paper 10)
    kp_z: 2139.0          # N/m per corner, departure: a stiffer vertical swing (speed_walking's)
    kd_z: 78.41           # N s/m per corner
    points: corners
    compensate: true
    attitude_kp: 50.0     # N m/rad, departure: swing-sole level through its ankle
    attitude_kd: 0.5      # N m s/rad
  yaw:                    # eq. 21 with eqs. 19 and 20
    heading: true
    kp: 100.0             # N m/rad, departure (paper: 1000): speed_keeping_schedule_search (speed_walking_stepping's)
    kd: 10.0              # N m s/rad (paper)
    compensate_swing: true
scenario:
  type: walking
  com_height: 0.67        # m (paper: 0.8 m on its model; 0.6909, speed_walking's crouched height, before
                          # outward_schedule_search: held out 27/72 schedules against 17/72, docs/walking.md)
  clearance: 0.05         # m, the swing sole's height held mid-step (stepping: phase-based)
  first_stance: left
  speed: null             # no speed reference (Fig. 11)
  stepping:               # departure: the stepping layer (repro.control.stepping, docs/walking.md, "The stepping layer")
    balance: dcm          # the ZMP from the DCM tracking law, inside the stance sole (the printed balancing: none)
    dcm_gain: 2.0         # 1/s, DCM error decay rate
    zmp_inset: 0.02       # m, the desired ZMP this far inside the sole's edges
    step_time: 0.3        # s, nominal single support
    min_step_time: 0.15   # s
    max_step: 0.55        # m, reach from the stance sole centre
    width: 0.10           # m, steady sole spacing (side by side, as the start)
    step_width: [0.10, 0.55]  # m (0.40 before speed_keeping_schedule_search: the lateral pushes need wider steps)
    lateral_gain: 0.5     # 1, lateral DCM deviation removed per step (0.8 before speed_keeping_schedule_search)
    outward_deadbeat: true  # departure: a lateral deviation towards the swing side removed whole, since the next step
                          # may not land inside step_width's lower bound (outward_schedule_search, with com_height and
                          # lift_time)
    lift_time: 0.01       # s, the swing sole's rise before it moves (0.03 before outward_schedule_search)
    speed_gain: 1.0       # 1, forward DCM offset moved to the steady gait's at the kept speed each step
    speed_memory: 1.0     # 1, the kept speed is each step's mean speed (0.1 before speed_keeping_schedule_search)
    speed_integral: 0.4   # 1, departure: the speed loop, the gait walks the kept speed (speed_keeping_schedule_search)
    bias_gain: 0.3        # 1, learnt start-offset bias (the robot's DCM grows slower than the LIPM's)
    max_bias: 0.2         # m
    touchdown_phase: 0.85 # 1
    unfreeze_distance: 0.1  # m, departure: a landing point frozen late in the step (freeze_phase 0.6) is re-planned once
                          # the placement's point has moved this far from it, after a push: configs/studies/
                          # unfreeze_schedule_search.yaml's choice, held out 3/16 schedules against 2/16 (docs/walking.md)
    swing_bound: pd_xy    # the swing force bound on eq. 14's whole horizontal force (stiffness and damping)
    max_swing_force: 700.0  # N (speed_walking_stepping: 200 N; 500 before speed_keeping_schedule_search)
    torso_counter: 1.0    # 1, the HAT counter-rotates against the swing force's moment about the CoM (eq. 24's
                          # reference shifted): the measured ZMP moves 0.2 mm per N of swing force, not 0.8
    swing_mass: 0.0       # kg, feed-forward off
  pushes:                 # on the base link, 0.1 s each (paper's order and magnitudes)
    - {start: 4.0, duration: 0.1, force: [-1500.0, 0.0, 0.0]}   # from the front
    - {start: 7.0, duration: 0.1, force: [1500.0, 0.0, 0.0]}    # from the back
    - {start: 10.0, duration: 0.1, force: [0.0, -1000.0, 0.0]}  # from the left
    - {start: 13.0, duration: 0.1, force: [0.0, 1000.0, 0.0]}   # from the right
    - {start: 16.0, duration: 0.1, force: [0.0, -500.0, 0.0]}   # from the left
