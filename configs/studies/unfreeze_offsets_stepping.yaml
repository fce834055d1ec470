# Study: held out, unfreeze_schedule_search's winner (a frozen landing point re-planned once the placement's point has
# moved 0.1 m from it; 3 schedules and 37 pushes on the search's offsets against the shipped 2 and 30) on
# push_offsets_stepping's 16 offsets. Its rule, and the ship rule, are in that file.
# Run:  repro sweep configs/studies/unfreeze_offsets_stepping.yaml --workers 2
name: unfreeze_offsets_stepping
description: "Fig. 11 walking with the stepping layer, a frozen landing point re-planned once the placement's point has moved 0.1 m from it: the five-push schedule over push_offsets_stepping's 16 offsets (held out)"
base: configs/push_walking_stepping.yaml
set:
  controller.pelvis.kd: 100.0                  # push_walking_stepping before pelvis_hold_schedule_search (the gait this study was run on)
  sim.loop: compiled
  scenario.stepping.unfreeze_distance: 0.1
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
