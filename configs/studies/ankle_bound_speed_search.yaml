# Study: every supporting ankle within its sole's room (controller.ankle_bound, a departure; repro.control.attitude.
# ankle_sole_bound) on speed_walking_stepping (Fig. 12 with the stepping layer), alone and with the ankles' passive damper
# fed forward (controller.damping.ankle_model 20 = sim.ankle_damping, on the swing soles or on every sole).
# Why (written before the committed runs): the pelvis hold within the sole (controller.pelvis.sole_bound) bounds one term;
# the stance ankle also carries the damper, eq. 12's damping and CoM terms and the swing's compensation. With the damper
# fed forward on every sole the soles lie flat (docs/walking.md, "The ankles' passive damper") but the stance sole tips in
# the push with its ankle at the 250 N m effort; the bound, counting the damper at the rates that hold the sole still
# (controller.ankle_bound.damper 20), keeps it flat (tests/test_attitude.py). Looked at before the rule, and disclosed:
# this grid was run once on these cells while the bound was built (an exploration; the runs are deterministic, so this
# file's results are those numbers), and single probes at 0.85 m/s.
# Rule: the candidate with the most passes over this study's 12 cells and ankle_bound_push_search's 8 (a speed cell
# passes when it walks 12 s with its mean forward speed over the last 2 s within 0.1 m/s of the reference, a push cell
# when it walks 12 s); ties by the larger mean share of stance-sole contact time lying flat over the 20 runs, then the
# shipped values (bound off, ankle_model 0). With ankle_model 0 the feed-forward's scope does nothing: those cells are
# one candidate. None of the cells is an evaluation study's. The winner, if not the shipped config, is shipped in
# speed_walking_stepping only if every held-out target (push_phase_speed_walking_stepping, speed_reference_stepping
# unpushed and pushed, the shipped run's verdict) is at least as good and one better.
# Run:  repro sweep configs/studies/ankle_bound_speed_search.yaml --workers 2
name: ankle_bound_speed_search
description: "Fig. 12 walking with the stepping layer: the speed walked, unpushed and after the -1500 N push, with every stance ankle within its sole's room and the ankles' damper fed forward, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  controller.ankle_bound.damper: 20.0                           # N m s/rad, = sim.ankle_damping (used with the bound on)
grid:
  controller.ankle_bound.enabled: [false, true]                 # shipped: false
  controller.damping.ankle_model: [0.0, 20.0]                   # N m s/rad (shipped: 0)
  controller.damping.ankle_feedforward: [swing, all]
  scenario.speed: [0.45, 0.65, 0.85, 1.05, 1.25, 1.45]          # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]                      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
