# Study: the lateral placement's outward deviation removed whole (scenario.stepping.outward_deadbeat, a departure) on
# Fig. 11's stepping gait, as shipped and on rescreen_schedule_search's winner (the CoM height 0.67 m with the 0.01 s
# lift). Why (written before the runs): on push_walking_stepping's lateral band (soles 0.10 m apart and no nearer:
# step_width's lower bound is the width) the placement's lateral rule removes lateral_gain 0.5 of the DCM's deviation
# per step; a rest that points to the side of the sole just placed cannot be taken by the next step, which may not
# land inside the band, and over that step's stance it grows by e^{omega T} = 3.1. On the LIPM that makes the shipped
# rule unstable sideways (a 0.2 m/s kick runs away; with the departure the gait is back on its steady sway,
# tests/test_stepping.py::test_stepping_outward_deadbeat_removes_a_drift_the_width_band_keeps_from_the_next_step), and
# on the robot rescreen_schedule_search's winner, which takes pushes 1 and 2 at 125 of 128 offsets, loses most of its
# schedules 1-2 s after the lateral pushes 3 and 4 while walking sideways at 0.7-1.3 m/s. The departure has no number.
# Disclosed: rescreen_schedule_search's and rescreen_offsets_stepping's results (the two gaits without the departure,
# at these 56 offsets and at 72 others) were seen before this rule, and one probe was run with the departure on the
# winner at these offsets' 0.0665 s (it walked to the end; without the departure that cell falls at 11.38 s).
# Rule: the candidate whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 56 offsets
# (rescreen_schedule_search's, 0.0065 + 0.01 k s); ties by the pushes survived (repro tally), then fewer fields changed
# from push_walking_stepping. The winner, if not the shipped config, is held out on 56 fresh offsets (0.004 + 0.01 k s)
# and push_offsets_stepping's 16 (0.035 k s), 72 in all, in a study file committed before its run, and shipped only if
# all of these hold (rescreen_schedule_search's rule):
#   - it survives more of the 72 schedules than the shipped gait, and the one-sided exact sign test on the offsets
#     where the two differ gives p <= 0.05;
#   - it survives at least as many pushes over the 72 as the shipped gait;
#   - the shipped run (offset 0) keeps its verdict (repro check: 4 of 7) or improves it.
# Run:  repro sweep configs/studies/outward_schedule_search.yaml --workers 2, then repro tally outward_schedule_search
name: outward_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule at 56 offsets, with and without the lateral deviation towards the swing side removed whole, on the shipped gait and on the CoM height 0.67 m with the 0.01 s lift"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
candidates:
  shipped: {}
  outward: {scenario.stepping.outward_deadbeat: true}
  low_com_short_lift: {scenario.com_height: 0.67, scenario.stepping.lift_time: 0.01}
  low_com_short_lift_outward: {scenario.com_height: 0.67, scenario.stepping.lift_time: 0.01, scenario.stepping.outward_deadbeat: true}
grid:
  scenario.pushes.*.start+: [0.0065, 0.0165, 0.0265, 0.0365, 0.0465, 0.0565, 0.0665, 0.0765,
                           0.0865, 0.0965, 0.1065, 0.1165, 0.1265, 0.1365, 0.1465, 0.1565,
                           0.1665, 0.1765, 0.1865, 0.1965, 0.2065, 0.2165, 0.2265, 0.2365,
                           0.2465, 0.2565, 0.2665, 0.2765, 0.2865, 0.2965, 0.3065, 0.3165,
                           0.3265, 0.3365, 0.3465, 0.3565, 0.3665, 0.3765, 0.3865, 0.3965,
                           0.4065, 0.4165, 0.4265, 0.4365, 0.4465, 0.4565, 0.4665, 0.4765,
                           0.4865, 0.4965, 0.5065, 0.5165, 0.5265, 0.5365, 0.5465, 0.5565]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
