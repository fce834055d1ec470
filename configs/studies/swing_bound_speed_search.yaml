# Study: the unpushed half of a search over the stepping gait's swing force bound and step time on
# speed_walking_stepping as shipped (the swing's moment compensation on, the bias bounded at 0.1 m; docs/walking.md,
# "The swing's moment and the swing sole's attitude"). Why (written before the runs): above 1 m/s the gait falls
# within 6 s; its top speed was put down to the 200 N swing bound, whose larger values had spun the stance sole before
# the swing's moment was compensated. Rule, fixed before the runs: the candidate with the most passes over this study
# (a cell passes when it walks 12 s with its mean forward speed over the last 2 s within 0.1 m/s of the reference) and
# swing_bound_push_search (a cell passes when it walks 12 s); ties by fewer knobs changed from speed_walking_stepping
# (200 N, 0.3 s), then the smaller bound, then the longer step. The winner, if not the shipped config, is checked on
# the held-out studies (push_phase_speed_walking_stepping, speed_reference_stepping unpushed and pushed, the shipped
# run) and shipped only if every target there is at least as good and one better. The speeds are
# stepping_speed_search's, the push instants bias_search_fig12_stepping's; none is an evaluation study's.
# Run:  repro sweep configs/studies/swing_bound_speed_search.yaml --workers 2
name: swing_bound_speed_search
description: "Fig. 12 walking with the stepping layer, unpushed: the speed walked vs the swing force bound and the step time, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.pushes.0.force: [0.0, 0.0, 0.0]   # unpushed
grid:
  scenario.stepping.max_swing_force: [200.0, 350.0, 500.0]   # N (shipped: 200)
  scenario.stepping.step_time: [0.3, 0.25]                   # s (shipped: 0.3)
  scenario.speed: [1.05, 1.15, 1.25, 1.35, 1.45]             # m/s
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
