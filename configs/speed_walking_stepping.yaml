# Fig. 12 with the stepping layer (beyond the paper; issue 20): speed-controlled walking whose steps come from the
# stepping layer and whose ZMP comes from a DCM tracking law (scenario.stepping, balance: dcm); the speed reference
# sets the DCM offset the steps aim at (the steady LIPM gait at that speed) instead of eq. 23's K_DC. Its numbers come
# from the searches in docs/walking.md, "The stepping layer" (chosen on the unpushed run at 1 m/s only), the yaw gain
# and the speed rate bound from configs/studies/stepping_speed_search.yaml and stepping_push_search.yaml (docs/walking.md,
# "The yaw gain, the swing bound and the speed rate"), the swing's moment compensation and the swing-sole attitude gain
# from configs/studies/moment_push_search_fig12.yaml and the bias's bound from bias_search_fig12_stepping.yaml ("The
# swing's moment and the swing sole's attitude"), the lateral gain from lateral_step_speed_search.yaml and
# lateral_step_push_search.yaml ("The lateral step bounds on Fig. 12's gait"); REPORT.md
# gives it its own verdict beside speed_walking_printed and speed_walking.
name: speed_walking_stepping
description: "Fig. 12: speed-controlled walking to 1 m/s with the stepping layer (DCM balance and placement), -1500 N push at 4 s, model I"
duration: 12.0            # s (>= 12 s)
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
  attitude:               # eq. 24, torso attitude reference zero
    kp: 1000.0            # N m/rad (paper)
    kd: 10.0              # N m s/rad (paper)
  pelvis:                 # departure: pelvis roll/pitch hold
    enabled: true
    kp: 1000.0            # N m/rad
    kd: 100.0             # N m s/rad
  swing:                  # eq. 14 on the 4 swing-sole corners, eq. 15 on; the gains of speed_walking
    kp: 1000.0            # N/m per corner (paper)
    kd: 32.83             # N s/m per corner (departure: paper 10)
    kp_z: 2139.0          # N/m per corner, departure: a stiffer vertical swing (speed_walking's)
    kd_z: 78.41           # N s/m per corner
    points: corners
    compensate: true
    compensate_moment: true  # departure: eq. 15 for the swing forces' roll and pitch moment too, in the desired ZMP;
                          # with attitude_kp 250 the choice of configs/studies/moment_push_search_fig12.yaml (docs/walking.md,
                          # "The swing's moment and the swing sole's attitude"): Fig. 12's push survived at 6/8 held-out
                          # instants (4/8 without), the shipped run walks the 12 s (fell at 5.25 s)
    attitude_kp: 250.0    # N m/rad, departure: swing-sole level through its ankle (50 before the search above)
    attitude_kd: 0.5      # N m s/rad
  yaw:                    # eq. 21 with eqs. 19 and 20
    heading: true
    kp: 100.0             # N m/rad, departure (paper: 1000): the search's choice; at 1000 the stance sole spins after a push
    kd: 10.0              # N m s/rad (paper)
    compensate_swing: true
scenario:
  type: walking
  com_height: 0.6909      # m (paper: 0.8 m on its model; speed_walking's crouched height)
  clearance: 0.05         # m, the swing sole's height held mid-step (stepping: phase-based)
  first_stance: left
  speed: 1.0              # m/s, desired forward CoM velocity (paper), here the stepping layer's
  speed_ramp: 3.0         # s, departure: the reference ramps from 0.5 to 1 m/s (as speed_walking)
  stepping:               # departure: the stepping layer (repro.control.stepping, docs/walking.md, "The stepping layer")
    balance: dcm          # the ZMP from the DCM tracking law, inside the stance sole (the printed balancing: none)
    dcm_gain: 2.0         # 1/s, DCM error decay rate
    zmp_inset: 0.02       # m, the desired ZMP this far inside the sole's edges
    step_time: 0.3        # s, nominal single support
    min_step_time: 0.15   # s
    max_step: 0.55        # m, reach from the stance sole centre
    width: 0.10           # m, steady sole spacing (side by side, as the start)
    step_width: [0.10, 0.40]  # m
    lateral_gain: 0.5     # 1, lateral DCM deviation removed per step (0.8 before lateral_step_speed_search: held out
                          # speed_reference_stepping pushed 9/12 against 8/12, the rest the same; push_walking_stepping's)
    speed_gain: 1.0       # 1, forward DCM offset moved to the steady gait's at the kept speed each step
    speed_rate: 0.5       # m/s^2, the kept speed within 0.5 x step_time of the last step's mean speed (the search's choice)
    bias_gain: 0.3        # 1, learnt start-offset bias (the robot's DCM grows slower than the LIPM's)
    max_bias: 0.1         # m, the bias's bound: configs/studies/bias_search_fig12_stepping.yaml's choice (0.2 before; docs/walking.md)
    touchdown_phase: 0.85 # 1
    swing_bound: pd_xy    # the swing force bound on eq. 14's whole horizontal force (stiffness and damping)
    max_swing_force: 200.0  # N
    fast_above: 1.0       # m/s, departure: asked for more, the gait steps every 0.25 s with a 350 N bound (below); the
                          # values from configs/studies/swing_bound_speed_search.yaml (docs/walking.md, "The fast gait");
                          # at and below 1 m/s (Fig. 12's push) the gait above is unchanged
    fast_step_time: 0.25  # s
    fast_max_swing_force: 350.0  # N
    fast_speed_rate: 2.0  # m/s^2, speed_rate above 1 m/s: configs/studies/fast_rate_search_stepping.yaml's choice (at
                          # 0.5 the gait came back from Fig. 12's push at 1.3-1.5 m/s only to 1.12-1.13 m/s in the 12 s)
    swing_mass: 0.0       # kg, feed-forward off
  pushes:
    - {start: 4.0, duration: 0.1, force: [-1500.0, 0.0, 0.0]}   # -1500 N during 4.0-4.1 s (paper)
