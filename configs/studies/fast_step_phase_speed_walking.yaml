# Study: held out, fast_push_search's winner (the fast gait above 1 m/s with 0.3 s steps, the slow gait's, and its
# 350 N swing bound: 8 passes of 20 against the shipped 0.25 s's 7; tied with 500 N and chosen by the smaller bound)
# on push_phase_speed_walking_stepping's cells. Its rule, and the ship rule, are in fast_push_search.yaml.
# Run:  repro sweep configs/studies/fast_step_phase_speed_walking.yaml --workers 2
name: fast_step_phase_speed_walking
description: "Fig. 12 walking: survival after the -1500 N, 0.1 s push vs its start time (stepping layer), the fast gait with 0.3 s steps (held out)"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.stepping.fast_step_time: 0.3
grid:
  scenario.pushes.0.start: [4.00, 4.04, 4.08, 4.12, 4.16, 4.20, 4.24, 4.28]   # s (paper: 4.0 s)
metric: survived                               # 1 when the run finished without a fall
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
