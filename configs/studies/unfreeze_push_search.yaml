# Study: the push half of unfreeze_speed_search (its rule, fixed before the runs, is in that file): Fig. 12's -1500 N
# push at 8 instants no evaluation study uses, vs re-planning a frozen landing point after a push.
# Run:  repro sweep configs/studies/unfreeze_push_search.yaml --workers 2
name: unfreeze_push_search
description: "Fig. 12 walking with the stepping layer: survival after the -1500 N push vs re-planning a frozen landing point after a push, on push instants the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  scenario.stepping.unfreeze_distance: [0.0, 0.1, 0.2, 0.3]    # m (shipped: 0, off)
  scenario.pushes.0.start: [4.02, 4.06, 4.10, 4.14, 4.18, 4.22, 4.26, 4.30]  # s
metric: survived
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
