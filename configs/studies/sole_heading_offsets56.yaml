# Study: a measurement (no rule, no ship decision; written before its run): Fig. 11's five-push schedule at 56
# offsets 0.01 s apart over one stride (0.0015-0.5515 s, none of the tuning or held-out offsets), with the swing sole
# held at the world's yaw (shipped) and turned with the pelvis. sole_heading_schedule_search gave the pelvis 6/16
# schedules against 4/16 and the held-out offsets 3/16 against 5/16; on 16 offsets each count's Wilson interval is
# about 40 points wide, so this asks which of the two was the chance result.
# Run:  repro sweep configs/studies/sole_heading_offsets56.yaml --workers 2
name: sole_heading_offsets56
description: "Fig. 11 walking with the stepping layer: the five-push schedule at 56 offsets over one stride, the swing sole held at the world's yaw or turned with the pelvis (a measurement)"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  scenario.stepping.sole_heading: [world, pelvis]   # shipped: world
  scenario.pushes.*.start+: [0.0015, 0.0115, 0.0215, 0.0315, 0.0415, 0.0515, 0.0615, 0.0715,
                             0.0815, 0.0915, 0.1015, 0.1115, 0.1215, 0.1315, 0.1415, 0.1515,
                             0.1615, 0.1715, 0.1815, 0.1915, 0.2015, 0.2115, 0.2215, 0.2315,
                             0.2415, 0.2515, 0.2615, 0.2715, 0.2815, 0.2915, 0.3015, 0.3115,
                             0.3215, 0.3315, 0.3415, 0.3515, 0.3615, 0.3715, 0.3815, 0.3915,
                             0.4015, 0.4115, 0.4215, 0.4315, 0.4415, 0.4515, 0.4615, 0.4715,
                             0.4815, 0.4915, 0.5015, 0.5115, 0.5215, 0.5315, 0.5415, 0.5515]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
