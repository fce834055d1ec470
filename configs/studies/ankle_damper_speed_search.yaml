# Study: the ankles' passive damper (sim.ankle_damping, a model departure: 20 N m s/rad in every walking config, set
# in session 2 on push_walking, where 10 and 20 did alike) on speed_walking_stepping (docs/walking.md, "The ankles'
# passive damper"). Why (written before the runs): in the pushed 0.4 m/s cell of speed_reference_stepping (an
# evaluation cell, looked at for this diagnosis) the sole that lands during the push (at 4.055 s) pitches from -0.19 to
# +1.35 rad within 0.1 s and leaves the ground for 40 ms (4.11-4.15 s) while the commanded vertical GAF is 860-1190 N;
# it comes down yawed 1.8 rad, and the gait falls at 6.0 s. A damper of 20 N m s/rad between a shank turning at
# 10 rad/s and its sole is 200 N m, four times what f_z x half the sole holds. Candidates: 20 (shipped), 10 and 5 N m
# s/rad (5 is the least that walked in session 2; 0 diverges without DART's velocity limit). Rule, fixed before the
# runs: the candidate with the most passes over this study's 12 cells and ankle_damper_push_search's 8 (a speed cell
# passes when it walks 12 s with its mean forward speed over the last 2 s within 0.1 m/s of the reference, a push cell
# when it walks 12 s); ties by the shipped value, then the larger damping. None of the cells is an evaluation study's.
# The winner, if not 20, is shipped only if every held-out target (push_phase_speed_walking_stepping,
# speed_reference_stepping unpushed and pushed, the shipped run's verdict) is at least as good and one better.
# Run:  repro sweep configs/studies/ankle_damper_speed_search.yaml --workers 2
name: ankle_damper_speed_search
description: "Fig. 12 walking with the stepping layer: the speed walked, unpushed and after the -1500 N push, vs the ankles' passive damper, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  sim.ankle_damping: [20.0, 10.0, 5.0]                          # N m s/rad (shipped: 20)
  scenario.speed: [0.45, 0.65, 0.85, 1.05, 1.25, 1.45]          # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]                      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
