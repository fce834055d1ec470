# Study: speed_walking (Fig. 12, SWC) with every supporting ankle within its sole's room (controller.ankle_bound,
# counting the passive damper: damper 20) and the ankles' damper fed forward on every sole (controller.damping.
# ankle_model 20, ankle_feedforward: all). Why (written before the runs): as in ankle_bound_speed_search; on speed_walking
# the feed-forward on every sole walked its 12 s with the soles flat 96.5 % against 87.6 % (docs/walking.md, "The ankles'
# passive damper"), slower. Nothing of the bound was run on speed_walking before this rule.
# Rule, fixed before the runs: the candidate with the most passes over this study's 12 cells and
# ankle_bound_push_search_swc's 8 (a speed cell passes when it walks 12 s with its mean forward speed over the last 2 s
# within 0.1 m/s of the reference, a push cell when it walks 12 s); ties by the larger mean share of stance-sole contact
# time lying flat over the 20 runs, then the shipped values (the bound off, ankle_model 0). None of the cells is an
# evaluation study's. The winner, if not the shipped config, is shipped in speed_walking only if every held-out target
# (push_phase_speed_walking, speed_reference unpushed and pushed, the shipped run's verdict) is at least as good and one
# better.
# Run:  repro sweep configs/studies/ankle_bound_speed_search_swc.yaml --workers 2
name: ankle_bound_speed_search_swc
description: "Fig. 12 walking (SWC): the speed walked, unpushed and after the -1500 N push, with every stance ankle within its sole's room and the ankles' damper fed forward, at speeds the evaluation does not use"
base: configs/speed_walking.yaml
set:
  sim.loop: compiled
  controller.ankle_bound.damper: 20.0                           # N m s/rad, = sim.ankle_damping (used with the bound on)
  controller.damping.ankle_feedforward: all                     # used with ankle_model > 0
grid:
  controller.ankle_bound.enabled: [false, true]                 # shipped: false
  controller.damping.ankle_model: [0.0, 20.0]                   # N m s/rad (shipped: 0)
  scenario.speed: [0.45, 0.65, 0.85, 1.05, 1.25, 1.45]          # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]                      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
