# Study: held out, slow_push_search's winner (the swing force bound 350 N instead of 200 N: 32 passes of 40 against
# the shipped 23) on push_phase_speed_walking_stepping's cells. Its rule, and the ship rule, are in slow_push_search.yaml.
# Run:  repro sweep configs/studies/swing350_phase_speed_walking.yaml --workers 2
name: swing350_phase_speed_walking
description: "Fig. 12 walking: survival after the -1500 N, 0.1 s push vs its start time (stepping layer), the swing bound 350 N (held out)"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.stepping.max_swing_force: 350.0
grid:
  scenario.pushes.0.start: [4.00, 4.04, 4.08, 4.12, 4.16, 4.20, 4.24, 4.28]   # s (paper: 4.0 s)
metric: survived                               # 1 when the run finished without a fall
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
