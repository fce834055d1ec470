# Study: Fig. 12's push at 1 m/s for slow_push_search's swing force bounds (the rule, the candidates and the held-out
# check are in configs/studies/slow_push_search.yaml), at lateral_step_push_search's 16 instants.
# Run:  repro sweep configs/studies/slow_push_search_fig12.yaml --workers 2
name: slow_push_search_fig12
description: "Fig. 12 walking with the stepping layer: survival after the -1500 N push vs the swing force bound, on 16 push instants the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  scenario.stepping.max_swing_force: [200.0, 350.0, 500.0, 700.0]  # N (shipped: 200)
  scenario.pushes.0.start: [4.015, 4.03, 4.035, 4.055, 4.07, 4.075, 4.095, 4.11, 4.115, 4.135, 4.15, 4.155, 4.19, 4.23, 4.27, 4.31]  # s
metric: survived
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
