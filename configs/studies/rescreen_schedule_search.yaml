# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) against the near misses of the earlier
# Fig. 11 searches, each alone, at 56 schedule offsets instead of 16.
# Why (written before the runs): sole_heading_offsets56 found that two gaits whose 16-offset counts differed by two
# schedules both way survive 14 of 56 (docs/walking.md, "The swing sole turned with the pelvis"), so the earlier
# searches, which chose on 16 offsets and held out on 16 more, could not tell a real gain of two or three schedules
# from chance. The candidates are the changes that won or tied their 16-offset tuning on the present gait and were
# then not shipped on the held-out offsets, plus the trunk's CoM, which was last measured on a gait that survived no
# schedule; each is one set of fields changed from push_walking_stepping, as in its own search:
#   - torso_kd30: eq. 24's K_DA 30 (torso_gain_low_schedule_search: 6/16, 45 pushes; held out 5/16, 42);
#   - short_double_support: the longest double support 0.02 s (step_delay_schedule_search: 5/16, 41; held out 5/16, 45);
#   - dcm_gain25: the DCM law's gain 2.5 1/s (dcm_lateral_schedule_search: 4/16, 41; held out 4/16, 42);
#   - low_com: the CoM height 0.67 m (com_height_schedule_search: 4/16, 47; held out 4/16, 44);
#   - low_com_short_lift: 0.67 m and the 0.01 s lift (combined_schedule_search: 4/16, 51, the most pushes of any);
#   - trunk: the DCM law and placement on the trunk's CoM (trunk_estimate_schedule_search, an older gait: 0/16 either way).
# Disclosed: every candidate was chosen by its own 16-offset search (0.0175 + 0.035 k s), and 16 of these 56 offsets
# lie within 1 ms of those, where outcomes of neighbouring offsets agree more often than not; so this search's tuning
# numbers favour the candidates, and the held-out check below decides. No run of these cells was made before this rule.
# Rule: the candidate whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 56
# offsets (0.0065 + 0.01 k s, none of push_offsets_stepping's or sole_heading_offsets56's); ties by the pushes survived
# (a push counts when the run goes on 1 s past its end; repro tally), then the shipped config. The winner, if not the
# shipped config, is held out on sole_heading_offsets56's 56 offsets (0.0015 + 0.01 k s) and push_offsets_stepping's 16
# (0.035 k s), 72 in all, in a study file committed before its run, and shipped only if all of these hold:
#   - it survives more of the 72 schedules than the shipped gait, and the one-sided exact sign test on the offsets
#     where the two differ (it survives and the shipped gait falls, or the reverse) gives p <= 0.05;
#   - it survives at least as many pushes over the 72 as the shipped gait;
#   - the shipped run (offset 0) keeps its verdict (repro check: 4 of 7) or improves it.
#   This is stricter than the earlier searches' rule (at least as good on every held-out target and better on one),
#   which a gain of one schedule in 16 met by chance.
# Run:  repro sweep configs/studies/rescreen_schedule_search.yaml --workers 2, then repro tally rescreen_schedule_search
name: rescreen_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule at 56 offsets, the shipped gait against the earlier searches' near misses, each alone"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
candidates:
  shipped: {}
  torso_kd30: {controller.attitude.kd: 30.0}                        # N m s/rad (shipped: 10, the paper's)
  short_double_support: {scenario.stepping.max_double_support: 0.02}  # s (shipped: 0.05)
  dcm_gain25: {scenario.stepping.dcm_gain: 2.5}                     # 1/s (shipped: 2.0)
  low_com: {scenario.com_height: 0.67}                              # m (shipped: 0.6909)
  low_com_short_lift: {scenario.com_height: 0.67, scenario.stepping.lift_time: 0.01}  # m, s (shipped: 0.6909, 0.03)
  trunk: {scenario.stepping.com_estimate: trunk}                    # (shipped: com)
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
