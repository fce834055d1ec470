# Study: the pushed half of the search over the pelvis hold's excess on speed_walking_stepping (rule:
# configs/studies/sole_excess_speed_search.yaml). Fig. 12's -1500 N, 0.1 s push on the 1 m/s reference at 8 start
# instants 4.02-4.30 s, none of push_phase_speed_walking_stepping's; a cell passes when it walks 12 s.
# Run:  repro sweep configs/studies/sole_excess_push_search.yaml --workers 2
name: sole_excess_push_search
description: "Fig. 12 walking with the stepping layer: survival after the -1500 N push with the pelvis hold within the soles' room, its excess dropped or given to the torso, on push instants the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  controller.pelvis.sole_bound: true
grid:
  controller.pelvis.excess: [none, torso]            # shipped: none (and the bound off)
  scenario.pushes.0.start: [4.02, 4.06, 4.10, 4.14, 4.18, 4.22, 4.26, 4.30]  # s
metric: survived
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
