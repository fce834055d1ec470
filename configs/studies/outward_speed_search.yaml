# Study: the speed half of the search over the lateral placement's outward deviation removed whole
# (scenario.stepping.outward_deadbeat, a departure; outward_schedule_search.yaml says what it is and why) on Fig. 12's
# stepping gait, whose lateral band is the same kind (soles 0.10 m apart and no nearer). Rule, fixed before the
# committed runs: the departure is switched on in speed_walking_stepping if it passes more cells over this study and
# outward_push_search together than off (a cell passes when it walks the 12 s with its mean forward speed over the
# last 2 s within 0.1 m/s of the reference; `repro tally outward_speed_search outward_push_search`); a tie keeps it
# off. The cells are yaw_bound_speed_search's and yaw_bound_push_search's, none an evaluation study's. On, it is
# shipped only if every held-out target is at least as good as shipped (speed_reference_stepping unpushed 12/12 and
# pushed 9/12 within 0.1 m/s; push_phase_speed_walking_stepping 8/8; push_phase_speed_map_stepping 40 of 96 within
# 0.1 m/s; the shipped run's verdict 6 of 9 from repro check) and one better. No run of the departure on this gait
# was made before this rule.
# Run:  repro sweep configs/studies/outward_speed_search.yaml --workers 2
name: outward_speed_search
description: "Fig. 12 walking with the stepping layer: the speed walked, unpushed and after the -1500 N push, with and without the lateral deviation towards the swing side removed whole, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  scenario.stepping.outward_deadbeat: [false, true]   # shipped: false
  scenario.speed: [0.45, 0.55, 0.65, 0.75, 0.85, 0.95, 1.05, 1.15, 1.25, 1.35, 1.45]  # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
