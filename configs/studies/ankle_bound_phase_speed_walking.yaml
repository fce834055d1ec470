# Study: held out, ankle_bound_speed_search_swc's winner (every stance ankle within its sole's room counting the damper,
# the damper fed forward on every sole; 7 passes on the search's cells against the shipped 5) at push_phase_speed_walking's
# 8 instants. Its rule, and the ship rule, are in ankle_bound_speed_search_swc.yaml.
# Run:  repro sweep configs/studies/ankle_bound_phase_speed_walking.yaml --workers 2
name: ankle_bound_phase_speed_walking
description: "Fig. 12 walking (SWC) with every stance ankle within its sole's room and the ankles' damper fed forward: the -1500 N push at push_phase_speed_walking's 8 instants (held out)"
base: configs/speed_walking.yaml
set:
  sim.loop: compiled
  controller.ankle_bound.enabled: true
  controller.ankle_bound.damper: 20.0
  controller.damping.ankle_model: 20.0
  controller.damping.ankle_feedforward: all
grid:
  scenario.pushes.0.start: [4.00, 4.04, 4.08, 4.12, 4.16, 4.20, 4.24, 4.28]   # s (paper: 4.0 s)
metric: survived                               # 1 when the run finished without a fall
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
