# Study: the push half of torso_yaw_speed_search_swc (its rule and its candidates are in that file).
# Run:  repro sweep configs/studies/torso_yaw_push_search_swc.yaml --workers 2
name: torso_yaw_push_search_swc
description: "Fig. 12 walking (SWC): survival after the -1500 N push with eq. 24's yaw held to the world or to the pelvis, on push instants the evaluation does not use"
base: configs/speed_walking.yaml
set:
  sim.loop: compiled
grid:
  controller.attitude.yaw: [world, pelvis]                      # shipped: world
  scenario.pushes.0.start: [4.02, 4.06, 4.10, 4.14, 4.18, 4.22, 4.26, 4.30]  # s
metric: survived
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
