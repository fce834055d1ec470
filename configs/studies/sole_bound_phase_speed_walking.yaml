# Study: held out, the pelvis hold within the soles' room (controller.pelvis.sole_bound: true) on push_phase_speed_walking's
# 8 push instants (SWC): a held-out check of sole_bound_speed_search_swc's winner (its rule is in that file). Not
# shipped: speed_reference and the shipped run's verdict are worse (docs/walking.md, "The pelvis hold within the sole").
# Run:  repro sweep configs/studies/sole_bound_phase_speed_walking.yaml --workers 2
name: sole_bound_phase_speed_walking
description: "Fig. 12 walking (SWC) with the pelvis hold within the soles' room: the -1500 N push at push_phase_speed_walking's 8 instants (held out)"
base: configs/speed_walking.yaml
set:
  sim.loop: compiled                          # the same laws in numba (corner springs), ~1.6 x real time
  controller.pelvis.sole_bound: true
grid:
  scenario.pushes.0.start: [4.00, 4.04, 4.08, 4.12, 4.16, 4.20, 4.24, 4.28]   # s (paper: 4.0 s)
metric: survived                               # 1 when the run finished without a fall
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
