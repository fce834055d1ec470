# Study: held out, the swing sole turned with the pelvis (scenario.stepping.sole_heading: pelvis) on push_walking_stepping
# at push_offsets_stepping's 16 schedule offsets. Its rule, and the ship rule, are in sole_heading_schedule_search.yaml
# (written before the runs); run only if that rule switches it on.
# Run:  repro sweep configs/studies/sole_heading_offsets_stepping.yaml --workers 2
name: sole_heading_offsets_stepping
description: "Fig. 11 walking: the five-push schedule survived to the end, shifted by 16 offsets over one stride (stepping layer), the swing sole turned with the pelvis (held out)"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.stepping.sole_heading: pelvis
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
