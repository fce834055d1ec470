# Study: held out, slow_push_search's winner (the swing force bound 350 N instead of 200 N: 32 passes of 40 against
# the shipped 23) on push_phase_speed_map_stepping's cells. Its rule, and the ship rule, are in slow_push_search.yaml.
# Run:  repro sweep configs/studies/swing350_speed_map.yaml --workers 2
name: swing350_speed_map
description: "Fig. 12 walking with the stepping layer: survival and the speed walked after the -1500 N push vs the speed reference and the push's start, the swing bound 350 N (held out)"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.stepping.max_swing_force: 350.0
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
