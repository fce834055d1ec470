# Study: re-planning a frozen landing point after a push (scenario.stepping.unfreeze_distance, a departure; 0: off, as
# shipped) on speed_walking_stepping (Fig. 12). Why (written before the runs): on Fig. 11's stepping gait it ended the
# falls where a push late in a step left the frozen landing point out of the leg's reach (unfreeze_schedule_search, held
# out 3/16 schedules against 2/16; docs/walking.md); Fig. 12's push (-1500 N) is the same push, and
# speed_reference_stepping's pushed cells at 0.4-0.6 m/s fall. No run of this config with it was made before this rule.
# Candidates: 0 (shipped), 0.1, 0.2 and 0.3 m. Rule, fixed before the runs: the candidate with the most passes over this
# study's 12 cells and unfreeze_push_search's 8 (a speed cell passes when it walks 12 s with its mean forward speed over
# the last 2 s within 0.1 m/s of the reference, a push cell when it walks 12 s); ties by the shipped value, then the
# larger distance. None of the cells is an evaluation study's. The winner, if not 0, is shipped only if every held-out
# target (push_phase_speed_walking_stepping, speed_reference_stepping unpushed and pushed, the shipped run's verdict) is
# at least as good and one better.
# Run:  repro sweep configs/studies/unfreeze_speed_search.yaml --workers 2
name: unfreeze_speed_search
description: "Fig. 12 walking with the stepping layer: the speed walked, unpushed and after the -1500 N push, vs re-planning a frozen landing point after a push, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  scenario.stepping.unfreeze_distance: [0.0, 0.1, 0.2, 0.3]    # m (shipped: 0, off)
  scenario.speed: [0.45, 0.65, 0.85, 1.05, 1.25, 1.45]          # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]                      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
