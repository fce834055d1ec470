# Study: the pelvis hold within each supporting sole's room (controller.pelvis.sole_bound, a departure) on
# speed_walking_stepping (Fig. 12 with the stepping layer).
# Why (written before the runs): in every fall after Fig. 11's and Fig. 12's pushes the stance sole tips within 0.15 s
# of the push (docs/walking.md, thirteenth round). Decomposed per tick (push_walking_stepping, 3.85-4.45 s, Python loop;
# docs/walking.md, "The pelvis hold within the sole"), the pelvis hold makes nearly all of the stance ankle's pitch
# torque: -274 to -343 N m against 25-65 N m that f_z times the sole's room holds. controller.pelvis.sole_bound scales each
# foot's share of the hold's roll and pitch moment so that the centre of pressure it asks stays on that sole
# (repro.control.attitude.sole_room; a switch, nothing in it is tuned). Looked at before the rule, and disclosed (the
# shipped runs, held out): push_walking_stepping falls at 7.78 s with it against 5.345 s; push_walking at 10.31 s
# against 4.30 s; speed_walking_stepping walks the 12 s either way (flat 73.3 against 80.6 %, 1.008 against 1.043 m/s);
# speed_walking falls at 6.95 s with it and walks the 12 s without.
# Rule, fixed before the runs: the candidate with the most passes over this study's 12 cells and
# sole_bound_push_search's 8 (a speed cell passes when it walks 12 s with its mean forward speed over the last 2 s within
# 0.1 m/s of the reference, a push cell when it walks 12 s); ties by the larger mean share of stance-sole contact time
# lying flat over the 20 runs, then the shipped value (false). None of the cells is an evaluation study's. The winner, if
# true, is shipped in speed_walking_stepping only if every held-out target (push_phase_speed_walking_stepping,
# speed_reference_stepping unpushed and pushed, the shipped run's verdict) is at least as good and one better.
# Run:  repro sweep configs/studies/sole_bound_speed_search.yaml --workers 2
name: sole_bound_speed_search
description: "Fig. 12 walking with the stepping layer: the speed walked, unpushed and after the -1500 N push, with the pelvis hold unbounded or within the soles' room, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  controller.pelvis.sole_bound: [false, true]                   # shipped: false
  scenario.speed: [0.45, 0.65, 0.85, 1.05, 1.25, 1.45]          # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]                      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
