# Study: the push half of the search over the stance soles' yaw bound on Fig. 12's stepping gait; its rule, and the
# ship rule, are in yaw_bound_speed_search.yaml (written before the runs). Fig. 12's -1500 N push at four instants
# (4.03, 4.11, 4.19, 4.27 s) at the 11 speeds between speed_reference_stepping's; a cell passes when it walks the
# 12 s with its mean forward speed over the last 2 s within 0.1 m/s of the reference.
# Run:  repro sweep configs/studies/yaw_bound_push_search.yaml --workers 2
name: yaw_bound_push_search
description: "Fig. 12 walking with the stepping layer: the speed walked after the -1500 N push at four instants, with and without the stance soles' yaw bound, at speeds and instants the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  controller.yaw.sole_bound: [false, true]       # shipped: false
  scenario.speed: [0.45, 0.55, 0.65, 0.75, 0.85, 0.95, 1.05, 1.15, 1.25, 1.35, 1.45]  # m/s
  scenario.pushes.0.start: [4.03, 4.11, 4.19, 4.27]  # s
metric: survived                                 # the rule reads mean_forward_com_speed_over_the_last_2_s_m_s (m/s)
x: scenario.pushes.0.start
y: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
