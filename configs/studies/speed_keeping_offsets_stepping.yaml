# Study: held out, speed_keeping_schedule_search's winner (the speed memory 1.0, the speed loop 0.4, a 700 N swing bound,
# K_PY 100, soles up to 0.55 m apart, lateral_gain 0.5, on session 24's ankle bound, the damper fed forward and eq. 24's
# yaw to the pelvis; 2 schedules and 30 pushes on the search's offsets against the shipped 0 and 7) on
# push_offsets_stepping's 16 offsets. Its rule, and the ship rule, are in that file.
# Run:  repro sweep configs/studies/speed_keeping_offsets_stepping.yaml --workers 2
name: speed_keeping_offsets_stepping
description: "Fig. 11 walking with the stepping layer keeping the speed each push gives (speed memory 1.0, the speed loop 0.4), a 700 N swing bound, K_PY 100, soles up to 0.55 m apart and lateral_gain 0.5, with the ankles within their soles, the damper fed forward and eq. 24's yaw to the pelvis: the five-push schedule over push_offsets_stepping's 16 offsets (held out)"
base: configs/push_walking_stepping.yaml
set:
  controller.pelvis.kd: 100.0                  # push_walking_stepping before pelvis_hold_schedule_search (the gait this study was run on)
  scenario.stepping.unfreeze_distance: 0.0  # push_walking_stepping before unfreeze_schedule_search (the gait this study was run on)
  sim.loop: compiled
  controller.ankle_bound.enabled: true
  controller.ankle_bound.damper: 20.0
  controller.damping.ankle_model: 20.0
  controller.damping.ankle_feedforward: all
  controller.attitude.yaw: pelvis
  scenario.stepping.speed_memory: 1.0
  scenario.stepping.speed_integral: 0.4
  scenario.stepping.max_swing_force: 700.0
  controller.yaw.kp: 100.0
  scenario.stepping.step_width: [0.10, 0.55]
  scenario.stepping.lateral_gain: 0.5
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
