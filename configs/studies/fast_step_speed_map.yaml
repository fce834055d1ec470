# Study: held out, fast_push_search's winner (the fast gait above 1 m/s with 0.3 s steps, the slow gait's, and its
# 350 N swing bound: 8 passes of 20 against the shipped 0.25 s's 7; tied with 500 N and chosen by the smaller bound)
# on push_phase_speed_map_stepping's cells. Its rule, and the ship rule, are in fast_push_search.yaml.
# Run:  repro sweep configs/studies/fast_step_speed_map.yaml --workers 2
name: fast_step_speed_map
description: "Fig. 12 walking with the stepping layer: survival and the speed walked after the -1500 N push vs the speed reference and the push's start, the fast gait with 0.3 s steps (held out)"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.stepping.fast_step_time: 0.3
grid:
  scenario.speed: [0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5]   # m/s
  scenario.pushes.0.start: [4.00, 4.04, 4.08, 4.12, 4.16, 4.20, 4.24, 4.28]   # s
metric: survived                               # and mean_forward_com_speed_over_the_last_2_s_m_s (m/s)
x: scenario.pushes.0.start
y: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
