# Study: the pushed half of the search over the stepping gait with the swing's moment compensation on (rule:
# configs/studies/stepping_gait_speed_search.yaml). Fig. 12's -1500 N, 0.1 s push at stepping_push_search's 16 start
# instants, none of push_phase_speed_walking_stepping's; a cell passes when it walks 12 s.
# Run:  repro sweep configs/studies/stepping_gait_push_search.yaml --workers 2
name: stepping_gait_push_search
description: "Fig. 12 walking with the stepping layer and the swing's moment compensation: survival after the -1500 N push vs the swing-sole attitude gain and the speed loop's gains, on push instants the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  controller.swing.compensate_moment: true
grid:
  controller.swing.attitude_kp: [500.0, 1000.0]   # N m/rad (shipped: 50)
  scenario.stepping.bias_gain: [0.0, 0.15, 0.3]   # 1 (shipped: 0.3)
  scenario.stepping.speed_gain: [0.5, 1.0]        # 1 (shipped: 1.0)
  scenario.pushes.0.start: [4.01, 4.02, 4.05, 4.06, 4.09, 4.10, 4.13, 4.14, 4.17, 4.18, 4.21, 4.22, 4.25, 4.26, 4.29, 4.30]  # s
metric: survived
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
