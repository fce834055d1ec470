# Study: the held-out check of rescreen_schedule_search (rule in that file), written after its tuning runs and
# before this one. The tuning winner, the CoM height 0.67 m with the 0.01 s lift (15 of 56 tuning schedules, 184
# pushes, against the shipped gait's 9 and 128), against the shipped gait, at sole_heading_offsets56's 56 offsets
# (0.0015 + 0.01 k s) and push_offsets_stepping's 16 (0.035 k s): 72 offsets, none of the tuning ones.
# Ship rule (rescreen_schedule_search's): more schedules survived than the shipped gait over the 72, the one-sided exact
# sign test on the offsets where the two differ at p <= 0.05, at least as many pushes survived, and the shipped run's
# verdict (offset 0, repro check) at least 4 of 7.
# Run:  repro sweep configs/studies/rescreen_offsets_stepping.yaml --workers 2
name: rescreen_offsets_stepping
description: "Fig. 11 walking with the stepping layer: the five-push schedule at 72 held-out offsets, the shipped gait against the CoM height 0.67 m with the 0.01 s lift"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
candidates:
  shipped: {}
  low_com_short_lift: {scenario.com_height: 0.67, scenario.stepping.lift_time: 0.01}  # m, s (shipped: 0.6909, 0.03)
grid:
  scenario.pushes.*.start+: [0, 0.0015, 0.0115, 0.0215, 0.0315, 0.035, 0.0415, 0.0515,
                           0.0615, 0.07, 0.0715, 0.0815, 0.0915, 0.1015, 0.105, 0.1115,
                           0.1215, 0.1315, 0.14, 0.1415, 0.1515, 0.1615, 0.1715, 0.175,
                           0.1815, 0.1915, 0.2015, 0.21, 0.2115, 0.2215, 0.2315, 0.2415,
                           0.245, 0.2515, 0.2615, 0.2715, 0.28, 0.2815, 0.2915, 0.3015,
                           0.3115, 0.315, 0.3215, 0.3315, 0.3415, 0.35, 0.3515, 0.3615,
                           0.3715, 0.3815, 0.385, 0.3915, 0.4015, 0.4115, 0.42, 0.4215,
                           0.4315, 0.4415, 0.4515, 0.455, 0.4615, 0.4715, 0.4815, 0.49,
                           0.4915, 0.5015, 0.5115, 0.5215, 0.525, 0.5315, 0.5415, 0.5515]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
