# Study: the pushed half of the search over the swing's feed-forward with the moment compensation and a stiff
# swing-sole attitude (rule: configs/studies/swing_ff_speed_search.yaml). Fig. 12's -1500 N, 0.1 s push at
# stepping_push_search's 16 start instants, none of push_phase_speed_walking_stepping's; a cell passes when it walks 12 s.
# Run:  repro sweep configs/studies/swing_ff_push_search.yaml --workers 2
name: swing_ff_push_search
description: "Fig. 12 walking with the stepping layer, the swing's moment compensation and the swing's feed-forward: survival after the -1500 N push vs the swing mass and the swing-sole attitude gain, on push instants the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  controller.swing.compensate_moment: true
grid:
  controller.swing.attitude_kp: [500.0, 1000.0]   # N m/rad (shipped: 50)
  scenario.stepping.swing_mass: [1.5, 3.0, 6.0]   # kg (shipped: 0, off)
  scenario.pushes.0.start: [4.01, 4.02, 4.05, 4.06, 4.09, 4.10, 4.13, 4.14, 4.17, 4.18, 4.21, 4.22, 4.25, 4.26, 4.29, 4.30]  # s
metric: survived
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
