# Study: eq. 21's yaw gain for speed_walking (docs/walking.md, "Eq. 21's yaw gain on the SWC configs"). Rule, fixed
# before the runs: the gain whose gait survives Fig. 12's -1500 N, 0.1 s push (walks to 12 s) at the most of these
# 16 start instants (none of push_phase_speed_walking's, which is held out, as is speed_reference); ties by the larger
# gain.
# Run:  repro sweep configs/studies/yaw_gain_search_speed_walking.yaml --workers 2
name: yaw_gain_search_speed_walking
description: "Fig. 12 walking (SWC): survival after the -1500 N push vs eq. 21's yaw gain, on push instants the evaluation does not use"
base: configs/speed_walking.yaml
set:
  sim.loop: compiled
grid:
  controller.yaw.kp: [1000.0, 300.0, 100.0]   # N m/rad (paper: 1000)
  scenario.pushes.0.start: [4.01, 4.02, 4.05, 4.06, 4.09, 4.10, 4.13, 4.14, 4.17, 4.18, 4.21, 4.22, 4.25, 4.26, 4.29, 4.30]  # s
metric: survived
x: scenario.pushes.0.start
y: controller.yaw.kp
labels:
  controller.yaw.kp: "yaw gain $K_{PY}$ [N m/rad]"
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
figure: figures/studies/yaw_gain_search_speed_walking.png
