# Study: held out, the pelvis hold within the soles' room (controller.pelvis.sole_bound: true) on push_offsets_stepping's
# 16 offsets: the held-out check of sole_bound_schedule_search's winner (its rule is in that file). Not shipped: the
# schedule and the shipped run's verdict are as without the bound (docs/walking.md, "The pelvis hold within the sole").
# Run:  repro sweep configs/studies/sole_bound_offsets_stepping.yaml --workers 2
name: sole_bound_offsets_stepping
description: "Fig. 11 walking with the stepping layer and the pelvis hold within the soles' room: the five-push schedule over push_offsets_stepping's 16 offsets (held out)"
base: configs/push_walking_stepping.yaml
set:
  controller.pelvis.kd: 100.0                  # push_walking_stepping before pelvis_hold_schedule_search (the gait this study was run on)
  scenario.stepping.unfreeze_distance: 0.0  # push_walking_stepping before unfreeze_schedule_search (the gait this study was run on)
  controller.attitude.yaw: world               # push_walking_stepping before speed_keeping_schedule_search (the gait this study was run on)
  controller.damping.ankle_model: 0.0          # (the same)
  controller.damping.ankle_feedforward: swing  # (the same)
  controller.ankle_bound.enabled: false        # (the same)
  controller.ankle_bound.damper: 0.0           # (the same)
  controller.yaw.kp: 1000.0                    # (the same)
  scenario.stepping.step_width: [0.10, 0.40]   # (the same)
  scenario.stepping.lateral_gain: 0.8          # (the same)
  scenario.stepping.speed_memory: 0.1          # (the same)
  scenario.stepping.speed_integral: 0.0        # (the same)
  scenario.stepping.max_swing_force: 500.0     # (the same)
  sim.loop: compiled                          # the same laws in numba (corner springs), ~1.6 x real time
  controller.pelvis.sole_bound: true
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
