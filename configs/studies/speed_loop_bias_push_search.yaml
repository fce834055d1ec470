# Study: the pushed half of the search over the speed loop in place of the learnt bias (rule:
# configs/studies/speed_loop_bias_speed_search.yaml). Fig. 12's -1500 N, 0.1 s push on the 1 m/s reference at 8 start
# instants 4.02-4.30 s, none of push_phase_speed_walking_stepping's; a cell passes when it walks 12 s.
# Run:  repro sweep configs/studies/speed_loop_bias_push_search.yaml --workers 2
name: speed_loop_bias_push_search
description: "Fig. 12 walking with the stepping layer: survival after the -1500 N push vs the speed loop's gain and the learnt bias, on push instants the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.stepping.max_speed_correction: 1.0   # m/s
grid:
  scenario.stepping.bias_gain: [0.3, 0.0]                       # 1 (shipped: 0.3)
  scenario.stepping.speed_integral: [0.0, 0.2, 0.3]             # 1 (shipped: 0, off)
  scenario.pushes.0.start: [4.02, 4.06, 4.10, 4.14, 4.18, 4.22, 4.26, 4.30]  # s
metric: survived
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
