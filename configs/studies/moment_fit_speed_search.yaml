# Study: the unpushed half of a search over the swing's moment compensation with the balance first
# (controller.swing.compensate_moment true, moment_priority balance: the GAF truncated as printed, the moment supplied
# as far as the sole allows) and the swing-sole attitude gain, on speed_walking_stepping (docs/walking.md, "The swing's
# moment and the swing sole's attitude"). Why: with the moment first the truncation turns the part of the moment the
# sole cannot carry into CoM acceleration, and the gait runs to 1.2-1.3 m/s whatever it is asked. (A hypothesis, written
# before the runs; after them: it runs fast with the balance first too, docs/walking.md.) Rule, fixed before
# the runs: the candidate with the most passes over this study (a cell passes when it walks 12 s with its mean forward
# speed over the last 2 s within 0.1 m/s of the reference) and moment_fit_push_search (a cell passes when it walks
# 12 s); it goes on to the held-out studies only if it has more than the shipped config's 13 passes on the same cells
# (moment_speed_search and moment_push_search, compensate_moment false, attitude_kp 50), and is shipped only if it
# then holds the ship rule there (push_phase_speed_walking_stepping, speed_reference_stepping, the shipped run: every
# target at least as good, one better); ties by the smaller attitude gain. The cells are stepping_speed_search's and
# stepping_push_search's.
# Run:  repro sweep configs/studies/moment_fit_speed_search.yaml --workers 2
name: moment_fit_speed_search
description: "Fig. 12 walking with the stepping layer, unpushed: the speed walked with the swing's moment compensated as far as the sole allows, vs the swing-sole attitude gain, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.pushes.0.force: [0.0, 0.0, 0.0]   # unpushed
  controller.swing.compensate_moment: true
  controller.swing.moment_priority: balance
grid:
  controller.swing.attitude_kp: [50.0, 500.0, 1000.0]   # N m/rad (shipped: 50)
  scenario.speed: [1.05, 1.15, 1.25, 1.35, 1.45]        # m/s
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
