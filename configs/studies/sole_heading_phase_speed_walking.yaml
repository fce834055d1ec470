# Study: held out, the swing sole turned with the pelvis on speed_walking_stepping at push_phase_speed_walking_stepping's
# 8 push instants. Its rule, and the ship rule, are in sole_heading_speed_search.yaml (written before the runs); run
# only if that rule switches it on.
# Run:  repro sweep configs/studies/sole_heading_phase_speed_walking.yaml --workers 2
name: sole_heading_phase_speed_walking
description: "Fig. 12 walking: survival after the -1500 N, 0.1 s push vs its start time (stepping layer), the swing sole turned with the pelvis (held out)"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.stepping.sole_heading: pelvis
grid:
  scenario.pushes.0.start: [4.00, 4.04, 4.08, 4.12, 4.16, 4.20, 4.24, 4.28]   # s (paper: 4.0 s)
metric: survived                               # 1 when the run finished without a fall
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
