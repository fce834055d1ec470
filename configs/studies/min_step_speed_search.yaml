# Study: the stepping gait's shortest step (scenario.stepping.min_step_time, 0.15 s shipped, never searched on this
# config) on speed_walking_stepping (docs/walking.md, "The stepping layer"). Why (written before the runs): in the
# pushed 0.4 m/s cell of speed_reference_stepping (an evaluation cell, looked at for diagnosis) the push at 4.0 s cuts
# the step short and the swing sole lands at 4.055 s, 55 ms into the 0.1 s push; that sole then pitches -0.19 ->
# +1.35 rad within 0.1 s, leaves the ground for 40 ms and comes down yawed 1.8 rad (the gait falls at 6.0 s). A
# longer shortest step lands later, after more of the push, with a larger capture step. Candidates: 0.15 (shipped),
# 0.2 and 0.25 s. Rule, fixed before the runs: the candidate with the most passes over this study's 12 cells and
# min_step_push_search's 8 (a speed cell passes when it walks 12 s with its mean forward speed over the last 2 s within
# 0.1 m/s of the reference, a push cell when it walks 12 s); ties by the shipped value, then the shorter time. None of
# the cells is an evaluation study's. The winner, if not 0.15 s, is shipped only if every held-out target
# (push_phase_speed_walking_stepping, speed_reference_stepping unpushed and pushed, the shipped run's verdict) is at
# least as good and one better.
# Run:  repro sweep configs/studies/min_step_speed_search.yaml --workers 2
name: min_step_speed_search
description: "Fig. 12 walking with the stepping layer: the speed walked, unpushed and after the -1500 N push, vs the shortest step, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  scenario.stepping.min_step_time: [0.15, 0.2, 0.25]            # s (shipped: 0.15)
  scenario.speed: [0.45, 0.65, 0.85, 1.05, 1.25, 1.45]          # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]                      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
