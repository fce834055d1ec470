# Study: held out, the stance soles' yaw bound (controller.yaw.sole_bound) on speed_walking_stepping at
# push_phase_speed_walking_stepping's 8 push instants. Its rule, and the ship rule, are in yaw_bound_speed_search.yaml
# (written before the runs); run only if that rule switches the bound on.
# Run:  repro sweep configs/studies/yaw_bound_phase_speed_walking.yaml --workers 2
name: yaw_bound_phase_speed_walking
description: "Fig. 12 walking: survival after the -1500 N, 0.1 s push vs its start time (stepping layer), with the stance soles' yaw bound (held out)"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  controller.yaw.sole_bound: true
grid:
  scenario.pushes.0.start: [4.00, 4.04, 4.08, 4.12, 4.16, 4.20, 4.24, 4.28]   # s (paper: 4.0 s)
metric: survived                               # 1 when the run finished without a fall
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
