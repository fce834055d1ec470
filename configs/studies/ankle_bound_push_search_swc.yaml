# Study: the push half of ankle_bound_speed_search_swc (its rule and its candidates are in that file).
# Run:  repro sweep configs/studies/ankle_bound_push_search_swc.yaml --workers 2
name: ankle_bound_push_search_swc
description: "Fig. 12 walking (SWC): survival after the -1500 N push with every stance ankle within its sole's room and the ankles' damper fed forward, on push instants the evaluation does not use"
base: configs/speed_walking.yaml
set:
  sim.loop: compiled
  controller.ankle_bound.damper: 20.0                           # N m s/rad, = sim.ankle_damping (used with the bound on)
  controller.damping.ankle_feedforward: all                     # used with ankle_model > 0
grid:
  controller.ankle_bound.enabled: [false, true]                 # shipped: false
  controller.damping.ankle_model: [0.0, 20.0]                   # N m s/rad (shipped: 0)
  scenario.pushes.0.start: [4.02, 4.06, 4.10, 4.14, 4.18, 4.22, 4.26, 4.30]  # s
metric: survived
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
