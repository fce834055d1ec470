# Study: where the stepping gait's fast values start (scenario.stepping.fast_above) on speed_walking_stepping
# (docs/walking.md, "The fast gait"). Why (written before the runs): after Fig. 12's push the gait asked for 0.4-0.6 m/s
# walks backwards at -1.2 to -1.6 m/s and falls (speed_reference_stepping), with the 1 m/s gait's 200 N swing bound,
# 0.3 s steps and 0.5 m/s^2 speed rate bound; the fast values (0.25 s, 350 N, 2 m/s^2) were chosen above 1 m/s only,
# and at 1 m/s (Fig. 12's pushes) they survived fewer pushes than the slow ones (swing_bound_push_search: 11 against
# 15 of 16, before fast_speed_rate). Candidates: fast_above 1.0 (shipped), 0.7 and 0.35 m/s (the fast gait at every
# reference from 0.4 m/s). Rule, fixed before the runs: the candidate with the most passes over this study's 12 cells
# and fast_gait_push_search's 8 (a speed cell passes when it walks 12 s with its mean forward speed over the last 2 s
# within 0.1 m/s of the reference, a push cell when it walks 12 s); ties by the shipped value, then the larger
# fast_above. None of the cells is an evaluation study's (speed_reference_stepping: 0.4-1.5 m/s in steps of 0.1;
# push_phase_speed_walking_stepping: pushes at 4.00-4.28 s in steps of 0.04). The winner, if not the shipped value, is
# shipped only if every held-out target (push_phase_speed_walking_stepping, speed_reference_stepping unpushed and
# pushed, the shipped run) is at least as good and one better.
# Run:  repro sweep configs/studies/fast_gait_speed_search.yaml --workers 2
name: fast_gait_speed_search
description: "Fig. 12 walking with the stepping layer at 0.45-0.95 m/s: the speed walked, unpushed and after the -1500 N push, vs the speed above which the gait steps fast, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  scenario.stepping.fast_above: [1.0, 0.7, 0.35]                 # m/s (shipped: 1.0)
  scenario.speed: [0.45, 0.55, 0.65, 0.75, 0.85, 0.95]           # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]                      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
