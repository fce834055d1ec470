# Study: the pushed half of the search over the floating forces' moment compensation and the swing-sole attitude
# gain of the stepping gait (rule: configs/studies/moment_speed_search.yaml). Fig. 12's -1500 N, 0.1 s push at the
# 16 start instants of stepping_push_search, none of push_phase_speed_walking_stepping's; a cell passes when it
# walks 12 s.
# Run:  repro sweep configs/studies/moment_push_search.yaml --workers 2
name: moment_push_search
description: "Fig. 12 walking with the stepping layer: survival after the -1500 N push vs the swing's moment compensation and the swing-sole attitude gain, on push instants the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  controller.swing.compensate_moment: [false, true]        # shipped: false
  controller.swing.attitude_kp: [50.0, 250.0, 500.0, 1000.0]  # N m/rad (shipped: 50)
  scenario.pushes.0.start: [4.01, 4.02, 4.05, 4.06, 4.09, 4.10, 4.13, 4.14, 4.17, 4.18, 4.21, 4.22, 4.25, 4.26, 4.29, 4.30]  # s
metric: survived
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
