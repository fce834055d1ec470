# Study: push_walking_stepping as shipped since outward_schedule_search (the CoM height 0.67 m, the 0.01 s lift,
# outward_deadbeat) against six changes, each alone, aimed at the lateral pushes 3 and 4, where most of its schedules
# now end (on outward_offsets_stepping's 72 held-out offsets it takes push 2 at 65, push 3 at 47, push 4 at 32).
# Why (written before the runs):
#   - inner_quick_005, inner_quick_008: the quick inner step (inner_margin 0.05 / 0.08 m): a push towards the stance
#     side asks the swing sole to cross, outward_deadbeat cannot help that step, and the stance sole should step out
#     sooner (inner_step_schedule_search kept it off on the gait before, 4 schedules of 16 against 0-3);
#   - reach065: the leg's reach and the sole spacing's upper bound 0.65 m instead of 0.55 m, since outward_deadbeat
#     asks the outer step for the whole deviation (step_time_schedule_search found 0.65 m no better on the gait before);
#   - lateral_gain08: lateral_gain 0.8 on the deviations outward_deadbeat leaves (towards the stance side);
#   - dcm_gain25, torso_kd30: the two other near misses that did better than the gait before on rescreen_schedule_search
#     (13 and 12 of 56 against 9).
# Disclosed: these 56 offsets are rescreen_schedule_search's and outward_schedule_search's, on which the shipped gait's
# CoM height, lift and outward_deadbeat were chosen (24 of 56); no run of these candidates on the shipped gait was
# made before this rule.
# Rule: the candidate whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 56 offsets;
# ties by the pushes survived (repro tally), then the shipped config. The winner, if not the shipped config, is held
# out on 56 fresh offsets (0.009 + 0.01 k s) and push_offsets_stepping's 16, 72 in all, in a study file committed
# before its run, and shipped only if (rescreen_schedule_search's rule): it survives more of the 72 schedules than the
# shipped gait, with the one-sided exact sign test on the offsets where the two differ at p <= 0.05; at least as many
# pushes; the shipped run's verdict (repro check) at least 4 of 7.
# Run:  repro sweep configs/studies/lateral_round_schedule_search.yaml --workers 2
name: lateral_round_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule at 56 offsets, the shipped gait against six changes aimed at the lateral pushes, each alone"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
candidates:
  shipped: {}
  inner_quick_005: {scenario.stepping.inner_margin: 0.05}          # m (shipped: null, off)
  inner_quick_008: {scenario.stepping.inner_margin: 0.08}          # m
  reach065: {scenario.stepping.max_step: 0.65, scenario.stepping.step_width: [0.10, 0.65]}  # m (shipped: 0.55, [0.10, 0.55])
  lateral_gain08: {scenario.stepping.lateral_gain: 0.8}            # 1 (shipped: 0.5)
  dcm_gain25: {scenario.stepping.dcm_gain: 2.5}                    # 1/s (shipped: 2.0)
  torso_kd30: {controller.attitude.kd: 30.0}                       # N m s/rad (shipped: 10, the paper's)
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
