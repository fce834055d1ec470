# Study: the push half of low_com_speed_search (its file gives the rule): Fig. 12's -1500 N push at four instants.
# Run:  repro sweep configs/studies/low_com_push_search.yaml --workers 2
name: low_com_push_search
description: "Fig. 12 walking with the stepping layer: the speed walked after the -1500 N push at four instants, with the CoM height 0.67 m and the 0.01 s lift or as shipped, at speeds and instants the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
candidates:
  shipped: {}
  low_com_short_lift: {scenario.com_height: 0.67, scenario.stepping.lift_time: 0.01}  # m, s (shipped: 0.6909, 0.03)
grid:
  scenario.speed: [0.45, 0.55, 0.65, 0.75, 0.85, 0.95, 1.05, 1.15, 1.25, 1.35, 1.45]  # m/s
  scenario.pushes.0.start: [4.03, 4.11, 4.19, 4.27]  # s
metric: survived
x: scenario.pushes.0.start
y: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
