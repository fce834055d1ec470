# Study: the pushed half of the search over the stepping gait's shortest step (rule:
# configs/studies/min_step_speed_search.yaml). Fig. 12's -1500 N, 0.1 s push on the 1 m/s reference at 8 start
# instants 4.02-4.30 s, none of push_phase_speed_walking_stepping's; a cell passes when it walks 12 s.
# Run:  repro sweep configs/studies/min_step_push_search.yaml --workers 2
name: min_step_push_search
description: "Fig. 12 walking with the stepping layer: survival after the -1500 N push vs the shortest step, on push instants the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  scenario.stepping.min_step_time: [0.15, 0.2, 0.25]            # s (shipped: 0.15)
  scenario.pushes.0.start: [4.02, 4.06, 4.10, 4.14, 4.18, 4.22, 4.26, 4.30]  # s
metric: survived
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
