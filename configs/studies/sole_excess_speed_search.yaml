# Study: speed_walking_stepping (Fig. 12 with the stepping layer) with the pelvis hold within the soles' room, the
# moment the soles cannot take dropped or given to the pelvis by the torso joints (controller.pelvis.excess, a departure).
# Why (written before the runs): with controller.pelvis.sole_bound the stance sole no longer tips after Fig. 11's first
# push, but the pelvis does: its largest pitch in 4.0-4.6 s is 0.98 rad on push_walking_stepping and 1.05 rad on
# push_walking (0.30 and 0.72 unbounded), 1.39-1.43 rad after push 2, and on speed_walking_stepping's pushed 0.65 m/s
# search cell (sole_bound_speed_search, looked at) 0.83 rad, where the unbounded hold keeps 0.17. The bound drops the
# moment the soles cannot take. controller.pelvis.excess: torso gives it to the pelvis through the torso joints instead,
# the HAT taking the reaction (the hip strategy; a switch, nothing in it is tuned). Looked at before the rule, and
# disclosed (the shipped runs, held out): with it push_walking_stepping falls at 7.56 s (7.78 with the bound alone,
# 5.345 unbounded), its pelvis pitch 0.60 rad in 4.0-4.6 s and the HAT's 0.88; push_walking at 7.85 s (10.31, 4.30),
# pelvis 0.30 rad, HAT 0.45.
# Rule, fixed before the runs: of three candidates, speed_walking_stepping as shipped (unbounded; its runs on these cells are
# sole_bound_speed_search and sole_bound_push_search's false cells), the bound alone (this study's none cells) and the bound with the excess to the torso
# (this study's torso cells), the one with the most passes over this study's 12 cells and the matching push search's 8
# (a speed cell passes when it walks 12 s with its mean forward speed over the last 2 s within 0.1 m/s of the reference,
# a push cell when it walks 12 s); ties by the larger mean share of stance-sole contact time lying flat over the 20 runs,
# then fewer knobs changed. None of the cells is an evaluation study's. The winner, if not the shipped config, is shipped
# only if every held-out target (push_phase_speed_walking_stepping, speed_reference_stepping unpushed and pushed, the shipped run's verdict) is at least as good and one better.
# Run:  repro sweep configs/studies/sole_excess_speed_search.yaml --workers 2
name: sole_excess_speed_search
description: "Fig. 12 walking with the stepping layer: the speed walked, unpushed and after the -1500 N push, with the pelvis hold within the soles' room, its excess dropped or given to the torso, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  controller.pelvis.sole_bound: true
grid:
  controller.pelvis.excess: [none, torso]            # shipped: none (and the bound off)
  scenario.speed: [0.45, 0.65, 0.85, 1.05, 1.25, 1.45]          # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]                      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
