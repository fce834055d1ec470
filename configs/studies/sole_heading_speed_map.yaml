# Study: held out, the swing sole turned with the pelvis on speed_walking_stepping over push_phase_speed_map_stepping's
# 12 speeds x 8 push instants. Its rule, and the ship rule, are in sole_heading_speed_search.yaml (written before the
# runs); run only if that rule switches it on.
# Run:  repro sweep configs/studies/sole_heading_speed_map.yaml --workers 2
name: sole_heading_speed_map
description: "Fig. 12 walking with the stepping layer: survival and the speed walked after the -1500 N push vs the speed reference and the push's start, the swing sole turned with the pelvis (held out)"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.stepping.sole_heading: pelvis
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
