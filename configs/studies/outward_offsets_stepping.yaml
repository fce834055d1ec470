# Study: the held-out check of outward_schedule_search (rule in that file), written after its tuning runs and before
# this one. The tuning winner, the CoM height 0.67 m with the 0.01 s lift and the lateral deviation towards the swing
# side removed whole (24 of 56 tuning schedules, 193 pushes, against the shipped gait's 9 and 128), against the shipped
# gait, at 56 fresh offsets (0.004 + 0.01 k s, none run before) and push_offsets_stepping's 16 (0.035 k s): 72 in all.
# Ship rule (outward_schedule_search's): more schedules survived than the shipped gait over the 72, the one-sided exact
# sign test on the offsets where the two differ at p <= 0.05, at least as many pushes survived, and the shipped run's
# verdict (offset 0, repro check) at least 4 of 7.
# Run:  repro sweep configs/studies/outward_offsets_stepping.yaml --workers 2
name: outward_offsets_stepping
description: "Fig. 11 walking with the stepping layer: the five-push schedule at 72 held-out offsets, the shipped gait against the CoM height 0.67 m with the 0.01 s lift and the lateral deviation towards the swing side removed whole"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
candidates:
  shipped: {}
  low_com_short_lift_outward: {scenario.com_height: 0.67, scenario.stepping.lift_time: 0.01, scenario.stepping.outward_deadbeat: true}
grid:
  scenario.pushes.*.start+: [0, 0.004, 0.014, 0.024, 0.034, 0.035, 0.044, 0.054,
                           0.064, 0.07, 0.074, 0.084, 0.094, 0.104, 0.105, 0.114,
                           0.124, 0.134, 0.14, 0.144, 0.154, 0.164, 0.174, 0.175,
                           0.184, 0.194, 0.204, 0.21, 0.214, 0.224, 0.234, 0.244,
                           0.245, 0.254, 0.264, 0.274, 0.28, 0.284, 0.294, 0.304,
                           0.314, 0.315, 0.324, 0.334, 0.344, 0.35, 0.354, 0.364,
                           0.374, 0.384, 0.385, 0.394, 0.404, 0.414, 0.42, 0.424,
                           0.434, 0.444, 0.454, 0.455, 0.464, 0.474, 0.484, 0.49,
                           0.494, 0.504, 0.514, 0.524, 0.525, 0.534, 0.544, 0.554]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
