# Study: eq. 21's yaw gain for push_walking (docs/walking.md, "Eq. 21's yaw gain on the SWC configs"). Rule, fixed
# before the runs: the gain whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16
# offsets (none of push_offsets', which is held out); ties by the pushes survived (the run goes on 1 s past a push's
# end) summed over the offsets, then the larger gain.
# Run:  repro sweep configs/studies/yaw_gain_search_push_walking.yaml --workers 2
name: yaw_gain_search_push_walking
description: "Fig. 11 walking (SWC): the five-push schedule vs eq. 21's yaw gain, at schedule offsets the evaluation does not use"
base: configs/push_walking.yaml
set:
  sim.loop: compiled
grid:
  controller.yaw.kp: [1000.0, 300.0, 100.0]   # N m/rad (paper: 1000)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
y: controller.yaw.kp
labels:
  controller.yaw.kp: "yaw gain $K_{PY}$ [N m/rad]"
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
figure: figures/studies/yaw_gain_search_push_walking.png
