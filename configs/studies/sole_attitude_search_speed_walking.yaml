# Study: the swing sole's attitude gain (controller.swing.attitude_kp, a departure: 50 N m/rad shipped) on speed_walking
# (docs/walking.md, "The swing's moment and the swing sole's attitude"). Rule, fixed before the runs: the gain whose
# gait survives Fig. 12's -1500 N, 0.1 s push (walks to 12 s) at the most of these 16 start instants
# (yaw_gain_search_speed_walking's, none of push_phase_speed_walking's, which is held out, as are speed_reference and
# the shipped run); ties by the soles flat longer (tilt < 0.1 rad, share of the stance soles' contact time, mean over
# the 16 cells), then the shipped gain.
# Run:  repro sweep configs/studies/sole_attitude_search_speed_walking.yaml --workers 2
name: sole_attitude_search_speed_walking
description: "Fig. 12 walking (SWC): survival after the -1500 N push vs the swing sole's attitude gain, on push instants the evaluation does not use"
base: configs/speed_walking.yaml
set:
  sim.loop: compiled
grid:
  controller.swing.attitude_kp: [50.0, 250.0, 500.0, 1000.0]   # N m/rad (shipped: 50)
  scenario.pushes.0.start: [4.01, 4.02, 4.05, 4.06, 4.09, 4.10, 4.13, 4.14, 4.17, 4.18, 4.21, 4.22, 4.25, 4.26, 4.29, 4.30]  # s
metric: survived
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
