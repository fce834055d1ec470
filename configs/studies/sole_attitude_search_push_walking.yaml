# Study: the swing sole's attitude gain (controller.swing.attitude_kp, a departure: 50 N m/rad shipped) on push_walking
# (docs/walking.md, "The swing's moment and the swing sole's attitude"). Rule, fixed before the runs: the gain whose
# gait survives the whole five-push schedule (walks to 19 s) at the most of these 16 offsets
# (yaw_gain_search_push_walking's, none of push_offsets', which is held out, as is the shipped run); ties by the
# pushes survived (the run goes on 1 s past a push's end) summed over the offsets, then the shipped gain.
# Run:  repro sweep configs/studies/sole_attitude_search_push_walking.yaml --workers 2
name: sole_attitude_search_push_walking
description: "Fig. 11 walking (SWC): the five-push schedule vs the swing sole's attitude gain, at schedule offsets the evaluation does not use"
base: configs/push_walking.yaml
set:
  sim.loop: compiled
grid:
  controller.swing.attitude_kp: [50.0, 250.0, 500.0, 1000.0]   # N m/rad (shipped: 50)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
