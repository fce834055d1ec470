# Study: held out, ankle_bound_schedule_search's winner (K_PY 300, every stance ankle within its sole's room counting the
# damper, the damper fed forward on every sole; 0 schedules and 14 pushes on the search's offsets against the shipped 0
# and 7) on push_offsets_stepping's 16 offsets. Its rule, and the ship rule, are in that file.
# Run:  repro sweep configs/studies/ankle_bound_offsets_stepping.yaml --workers 2
name: ankle_bound_offsets_stepping
description: "Fig. 11 walking with the stepping layer, every stance ankle within its sole's room, the ankles' damper fed forward and K_PY 300: the five-push schedule over push_offsets_stepping's 16 offsets (held out)"
base: configs/push_walking_stepping.yaml
set:
  controller.pelvis.kd: 100.0                  # push_walking_stepping before pelvis_hold_schedule_search (the gait this study was run on)
  scenario.stepping.unfreeze_distance: 0.0  # push_walking_stepping before unfreeze_schedule_search (the gait this study was run on)
  controller.attitude.yaw: world              # push_walking_stepping before speed_keeping_schedule_search (the gait this study was run on)
  scenario.stepping.step_width: [0.10, 0.40]  # (the same)
  scenario.stepping.lateral_gain: 0.8         # (the same)
  scenario.stepping.speed_memory: 0.1         # (the same)
  scenario.stepping.speed_integral: 0.0       # (the same)
  scenario.stepping.max_swing_force: 500.0    # (the same)
  sim.loop: compiled
  controller.yaw.kp: 300.0
  controller.ankle_bound.enabled: true
  controller.ankle_bound.damper: 20.0
  controller.damping.ankle_model: 20.0
  controller.damping.ankle_feedforward: all
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  scenario.pushes.*.start+: [0.000, 0.035, 0.070, 0.105, 0.140, 0.175, 0.210, 0.245,
                             0.280, 0.315, 0.350, 0.385, 0.420, 0.455, 0.490, 0.525]  # s, added to every push's start
metric: survived                               # 1 when the run finished (19 s) without a fall
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
