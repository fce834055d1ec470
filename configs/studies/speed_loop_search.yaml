# Study: the stepping layer's speed loop (scenario.stepping.speed_integral, a departure) on speed_walking_stepping
# (docs/walking.md, "The speed loop"). Why (written before the runs): asked to walk backwards the gait keeps about
# -0.37 m/s whatever it is asked (-0.5, -1.0 or -1.3 m/s, unpushed, 10 s): the speed rate bound holds each step's
# target within 0.15 m/s of the last step's speed, and the gait walks only 0.56-0.83 of the LIPM speed its placement
# aims at (bias off: 0.41, 0.60, 0.96 m/s asked 0.4, 0.8, 1.2; -0.33, -0.51, -0.67 asked -0.4, -0.8, -1.2), so the two
# settle short of the reference; forwards the learnt bias, saturated at its 0.1 m bound, happens to make up the
# difference near 1 m/s. The loop adds to the kept speed a correction that moves, at each touchdown, by the gain x
# (the step's target - its mean speed), each step's error bounded by 0.1 m/s and the correction by 0.5 m/s (round
# numbers fixed before the runs, not searched). Rule, fixed before the runs: the gain with the most passes over these
# 48 cells' 12 per gain (a cell passes when it walks 12 s with its mean forward speed over the last 2 s within 0.1 m/s
# of the reference); ties by the shipped value (0: off), then the smaller gain. None of the speeds is an evaluation
# study's (speed_reference_stepping: 0.4-1.5 m/s in steps of 0.1; push_phase_speed_walking_stepping: 1 m/s, pushes at
# 4.00-4.28 s). The winner, if not 0, is shipped only if every held-out target (push_phase_speed_walking_stepping,
# speed_reference_stepping unpushed and pushed, the shipped run) is at least as good and one better.
# Run:  repro sweep configs/studies/speed_loop_search.yaml --workers 2
name: speed_loop_search
description: "Fig. 12 walking with the stepping layer, forwards and backwards: the speed walked, unpushed and after the -1500 N push, vs the speed loop's gain, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  scenario.stepping.speed_integral: [0.0, 0.2, 0.3, 0.5]        # 1 (shipped: 0, off)
  scenario.speed: [-1.0, -0.5, 0.45, 0.75, 1.05, 1.35]          # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]                      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
