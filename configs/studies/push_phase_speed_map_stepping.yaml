# Study: a measurement, not a search: Fig. 12's -1500 N, 0.1 s push on speed_walking_stepping (as shipped) at each
# of speed_reference_stepping's 12 speed references and each of push_phase_speed_walking_stepping's 8 start instants.
# Why: speed_reference_stepping pushes each speed at one instant (4.0 s), and its falls (0.5, 0.6, 1.2 m/s) sit between
# speeds that survive, while the tuning speeds between them (0.45, 0.55, 0.65 m/s) survive in lateral_step_speed_search:
# the outcome may hang on where in its step the push finds the gait. This study gives each speed's survival over 8
# instants one step apart (docs/evaluation.md). Its 4.00 s column is speed_reference_stepping's pushed row and its
# 1.0 m/s row push_phase_speed_walking_stepping.
# Run:  repro sweep configs/studies/push_phase_speed_map_stepping.yaml --workers 2
name: push_phase_speed_map_stepping
description: "Fig. 12 walking with the stepping layer: survival and the speed walked after the -1500 N push vs the speed reference and the push's start"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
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
