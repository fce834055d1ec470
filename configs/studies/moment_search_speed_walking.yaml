# Study: the floating forces' moment compensation (controller.swing.compensate_moment) on speed_walking (docs/walking.md,
# "The swing's moment"). Rule, fixed before the runs: switched on only if its gait survives Fig. 12's -1500 N, 0.1 s
# push (walks to 12 s) at more of these 16 start instants (yaw_gain_search_speed_walking's, none of
# push_phase_speed_walking's, which is held out, as are speed_reference and the shipped run) than the shipped config;
# a tie keeps it off. Before the rule was written the shipped run (push at 4.0 s) had been run once with it on.
# Run:  repro sweep configs/studies/moment_search_speed_walking.yaml --workers 2
name: moment_search_speed_walking
description: "Fig. 12 walking (SWC): survival after the -1500 N push with and without the swing's moment compensation, on push instants the evaluation does not use"
base: configs/speed_walking.yaml
set:
  sim.loop: compiled
grid:
  controller.swing.compensate_moment: [false, true]   # shipped: false (eq. 15 as printed: the force only)
  scenario.pushes.0.start: [4.01, 4.02, 4.05, 4.06, 4.09, 4.10, 4.13, 4.14, 4.17, 4.18, 4.21, 4.22, 4.25, 4.26, 4.29, 4.30]  # s
metric: survived
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
