# Study: the ankles' passive damper fed forward (controller.damping.ankle_model, ankle_feedforward; a departure) on
# speed_walking_stepping (docs/walking.md, "The ankles' passive damper"). Why (written before the runs): the damper
# (sim.ankle_damping, 20 N m s/rad) drags the swing sole along with the swinging shank, so it lands 0.17-0.3 rad toe up,
# and on the stance ankle it moves the centre of pressure forward by b |w_shank| / f_z (1.5-2.9 cm over 1-3 s), which
# is most of the measured-vs-commanded ZMP error in single support. Fed forward at the full 20 N m s/rad it was run on
# the evaluation studies during the diagnosis (swing: push 6/8, speed unpushed 0/12, pushed 0/12; all: 0/8, 6/12,
# 2/12, against 8/8, 12/12, 8/12 shipped), so 20 is not a candidate here; this search asks whether a part of the
# damper fed forward (5 or 10 of its 20 N m s/rad) levels the soles and keeps the gait.
# Rule, fixed before the runs: the candidate (ankle_model, ankle_feedforward) with the most passes over this study's
# 8 cells (unpushed and pushed at 0.45, 0.75, 1.05, 1.35 m/s; a cell passes when it walks 12 s with its mean forward
# speed over the last 2 s within 0.1 m/s of the reference) and ankle_damping_push_search's 8 (a cell passes when it
# walks 12 s); ties by the larger mean share of flat soles over the passing cells, then the shipped value (0: off).
# None of these cells is an evaluation study's (speed_reference_stepping: 0.4-1.5 m/s in steps of 0.1, the push at
# 4.0 s; push_phase_speed_walking_stepping: 4.00-4.28 s in steps of 0.04). The winner, if not off, is shipped only if
# every held-out target (push_phase_speed_walking_stepping, speed_reference_stepping unpushed and pushed, the shipped
# run's flat soles and measured-vs-commanded ZMP) is at least as good and one better.
# Run:  repro sweep configs/studies/ankle_damping_speed_search.yaml --workers 2
name: ankle_damping_speed_search
description: "Fig. 12 walking with the stepping layer: the speed walked, unpushed and after the -1500 N push, vs the part of the ankles' passive damper fed forward, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  controller.damping.ankle_model: [0.0, 5.0, 10.0]               # N m s/rad (shipped: 0, off; sim.ankle_damping 20)
  controller.damping.ankle_feedforward: [swing, all]
  scenario.speed: [0.45, 0.75, 1.05, 1.35]                       # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]                      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
