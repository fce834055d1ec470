# Study: the pushed half of the search over the stepping gait's swing force bound and step time (rule:
# configs/studies/swing_bound_speed_search.yaml). Fig. 12's -1500 N, 0.1 s push at bias_search_fig12_stepping's 16
# start instants, none of push_phase_speed_walking_stepping's; a cell passes when it walks 12 s.
# Run:  repro sweep configs/studies/swing_bound_push_search.yaml --workers 2
name: swing_bound_push_search
description: "Fig. 12 walking with the stepping layer: survival after the -1500 N push vs the swing force bound and the step time, on push instants the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  scenario.stepping.max_swing_force: [200.0, 350.0, 500.0]   # N (shipped: 200)
  scenario.stepping.step_time: [0.3, 0.25]                   # s (shipped: 0.3)
  scenario.pushes.0.start: [4.005, 4.025, 4.045, 4.065, 4.085, 4.105, 4.125, 4.145, 4.165, 4.185, 4.205, 4.225, 4.245, 4.265, 4.285, 4.305]  # s
metric: survived
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
