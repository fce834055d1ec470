# Study: the stepping gait's fast values while it walks backwards (scenario.stepping.fast_backwards, a departure) on
# speed_walking_stepping (docs/walking.md, "The fast gait"). Why (written before the runs): after Fig. 12's push the
# gait asked for 0.4-0.6 m/s walks backwards at -1.2 to -1.6 m/s and falls (speed_reference_stepping), on the 1 m/s
# gait's 0.3 s steps, 200 N swing bound and 0.5 m/s^2 speed rate bound; unpushed, that gait walks -1.0 m/s steadily and
# falls within 8.4 s at -1.26 m/s and more (docs/walking.md, "The speed loop"), as forwards it falls from 1.1 m/s,
# where the fast values take over. The fast values everywhere (fast_gait_speed_search, fast_above 0.35) passed every
# pushed cell at 0.45-0.95 m/s but survived Fig. 12's push at 1 m/s at 2 of 8 instants: there the push leaves the
# gait at -0.7 to -1.0 m/s. So the switch here is on the measured speed: from a touchdown whose last step's mean
# speed is below -fast_above (-1 m/s) the layer steps with the fast values, until a step's is not. Candidates: off
# (shipped), on. Rule, fixed before the runs: the candidate with the more passes over this study's 12 cells and
# fast_backwards_push_search's 8 (fast_gait_speed_search's cells and pass rule); a tie keeps the shipped config. None
# of the cells is an evaluation study's. The shipped config's 19 passes on these cells are known (fast_gait_*_search).
# The winner, if on, is shipped only if every held-out target (push_phase_speed_walking_stepping,
# speed_reference_stepping unpushed and pushed, the shipped run) is at least as good and one better.
# Run:  repro sweep configs/studies/fast_backwards_speed_search.yaml --workers 2
name: fast_backwards_speed_search
description: "Fig. 12 walking with the stepping layer at 0.45-0.95 m/s: the speed walked, unpushed and after the -1500 N push, with and without the fast gait while walking backwards, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  scenario.stepping.fast_backwards: [false, true]                # (shipped: false)
  scenario.speed: [0.45, 0.55, 0.65, 0.75, 0.85, 0.95]           # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]                      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
