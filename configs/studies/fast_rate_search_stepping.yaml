# Study: the speed rate bound of the stepping gait's fast gait (scenario.stepping.fast_speed_rate: speed_rate above
# fast_above) on speed_walking_stepping (docs/walking.md, "The fast gait"). Why (written before the runs): after Fig. 12's
# push, asked for 1.3-1.5 m/s, the gait re-accelerates at about 0.18 m/s^2 and walks only 1.12-1.13 m/s over its last
# 2 s; the bound (0.5 m/s^2 x 0.25 s a step) was chosen at 1 m/s. Rule, fixed before the runs: the rate with the most
# passes over these cells (a cell passes when it walks 12 s with its mean forward speed over the last 2 s within
# 0.1 m/s of the reference), pushed at the four speeds and unpushed at the same speeds; ties by the shipped value
# (null: 0.5 m/s^2), then the smaller rate. None of the speeds is an evaluation study's (speed_reference_stepping's
# are 0.4-1.5 m/s in steps of 0.1). The winner, if not the shipped value, is shipped only if every held-out target
# (push_phase_speed_walking_stepping, speed_reference_stepping unpushed and pushed, the shipped run) is at least as
# good and one better.
# Run:  repro sweep configs/studies/fast_rate_search_stepping.yaml --workers 2
name: fast_rate_search_stepping
description: "Fig. 12 walking with the stepping layer above 1 m/s: the speed walked, unpushed and after the -1500 N push, vs the fast gait's speed rate bound, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  scenario.stepping.fast_speed_rate: [null, 1.0, 2.0]        # m/s^2 (shipped: null, speed_rate's 0.5)
  scenario.speed: [1.15, 1.25, 1.35, 1.45]                   # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]                  # N: unpushed, Fig. 12's push (4.0 s)
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
