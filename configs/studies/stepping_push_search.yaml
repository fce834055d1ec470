# Study: the pushed half of the search over the stepping gait's yaw gain, swing force bound and speed rate bound
# (rule: configs/studies/stepping_speed_search.yaml). Fig. 12's -1500 N, 0.1 s push at the 16 start instants of
# speed_rate_search, none of push_phase_speed_walking_stepping's; a cell passes when it walks 12 s.
# Run:  repro sweep configs/studies/stepping_push_search.yaml --workers 2
name: stepping_push_search
description: "Fig. 12 walking with the stepping layer: survival after the -1500 N push vs the yaw gain, the swing force bound and the speed rate bound, on push instants the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  controller.yaw.kp: [1000.0, 300.0, 100.0]               # N m/rad (paper: 1000)
  scenario.stepping.max_swing_force: [200.0, 350.0]       # N (shipped: 200)
  scenario.stepping.speed_rate: [null, 0.5]               # m/s^2 (shipped: null)
  scenario.pushes.0.start: [4.01, 4.02, 4.05, 4.06, 4.09, 4.10, 4.13, 4.14, 4.17, 4.18, 4.21, 4.22, 4.25, 4.26, 4.29, 4.30]  # s
metric: survived
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
