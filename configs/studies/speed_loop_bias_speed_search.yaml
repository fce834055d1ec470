# Study: the stepping layer's speed loop in place of the learnt bias, on speed_walking_stepping (docs/walking.md, "The
# speed loop"). Why (written before the runs): speed_loop_search's choice (the loop at 0.2 on top of the bias) fell
# on the held-out studies (Fig. 12's push at 0/8 instants); in its unpushed 1 m/s run the loop wound up to 0.15 m/s
# while the bias, the other integrator on the same model error, sat at its 0.1 m bound, and the gait overshot to
# 1.26 m/s and fell. So the loop is tried alone, the bias off. Without the bias the gait's shortfall reaches 0.53 m/s
# (asked for -1.2 m/s, it walks -0.67 m/s), beyond speed_loop_search's 0.5 m/s bound on the correction, so the bound
# here is 1.0 m/s (a round number, fixed before the runs, for every candidate). Candidates: bias_gain {0.3 (shipped),
# 0} x speed_integral {0 (shipped), 0.2, 0.3}. Rule, fixed before the runs: the candidate with the most passes over
# this study's 12 cells and speed_loop_bias_push_search's 8 (a speed cell passes when it walks 12 s with its mean
# forward speed over the last 2 s within 0.1 m/s of the reference, a push cell when it walks 12 s); ties by the
# shipped candidate (0.3, 0), then the smaller speed_integral, then the larger bias_gain. None of the cells is an
# evaluation study's. They are speed_loop_search's speeds; speed_loop_search's held-out results (its 0.2 with the bias,
# 0.5 m/s bound) were seen before this rule was written. The winner, if not the shipped candidate, is shipped only if
# every held-out target (push_phase_speed_walking_stepping, speed_reference_stepping unpushed and pushed, the shipped
# run) is at least as good and one better.
# Run:  repro sweep configs/studies/speed_loop_bias_speed_search.yaml --workers 2
name: speed_loop_bias_speed_search
description: "Fig. 12 walking with the stepping layer, forwards and backwards: the speed walked, unpushed and after the -1500 N push, vs the speed loop's gain and the learnt bias, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.stepping.max_speed_correction: 1.0   # m/s
grid:
  scenario.stepping.bias_gain: [0.3, 0.0]                       # 1 (shipped: 0.3)
  scenario.stepping.speed_integral: [0.0, 0.2, 0.3]             # 1 (shipped: 0, off)
  scenario.speed: [-1.0, -0.5, 0.45, 0.75, 1.05, 1.35]          # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]                      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
