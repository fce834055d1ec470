# Study: held out, lateral_step_speed_search's winner (lateral_gain 0.5) at push_phase_speed_walking_stepping's 8
# push instants. Its rule, and the ship rule, are in lateral_step_speed_search.yaml.
# Run:  repro sweep configs/studies/lateral_step_phase_speed_walking.yaml --workers 2
name: lateral_step_phase_speed_walking
description: "Fig. 12 walking with the stepping layer, half the lateral DCM deviation removed per step: survival after the -1500 N, 0.1 s push vs its start time (held out)"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.stepping.lateral_gain: 0.5
grid:
  scenario.pushes.0.start: [4.00, 4.04, 4.08, 4.12, 4.16, 4.20, 4.24, 4.28]   # s (paper: 4.0 s)
metric: survived
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
