# Study: the speed half of the search over the swing force bound of Fig. 12's stepping gait (docs/walking.md, "The
# swing bound on Fig. 12's gait, again"). Why (written before the committed runs): after lateral_step_speed_search
# speed_walking_stepping still falls after Fig. 12's push at 0.5, 0.6 and 1.2 m/s of speed_reference_stepping. At
# 0.6 m/s (that study's run) the push leaves it walking -1.1 m/s; it then steps every 0.15-0.2 s with eq. 14's
# horizontal swing force at its 200 N bound in every step, and walks ever faster backwards (-1.1 -> -2.3 m/s in 1.5 s)
# until a knee straightens. push_walking_stepping, which takes the same backward speed from Fig. 11's push 1 at 15 of
# 16 offsets, bounds the swing at 700 N. The bound was searched at 200/350 N before (stepping_speed_search,
# stepping_push_search: 200 N won by Fig. 12's push at 1 m/s, 12 against 7 of 16), on a gait without the swing's
# moment compensation, the 250 N m/rad swing attitude and the lateral gain 0.5 it has now. The fast gait's bound
# above 1 m/s (fast_max_swing_force, 350 N) is not changed.
# Rule, fixed before the runs: the candidate with the most passes over this study (a cell passes when it walks the 12 s
# with its mean forward speed over the last 2 s within 0.1 m/s of the reference) and swing_bound_fig12_push_search (a
# cell passes when it walks the 12 s); ties by the smaller bound. The cells are lateral_step_speed_search's and
# lateral_step_push_search's, none of speed_reference_stepping's or push_phase_speed_walking_stepping's, which are
# held out, as is the shipped run. The winner, if not the shipped config, is shipped only if every held-out target is
# at least as good as shipped (speed_reference_stepping unpushed 12/12 and pushed 9/12 within 0.1 m/s,
# push_phase_speed_walking_stepping 8/8, the shipped run's verdict 6 of 9 from repro check) and one better.
# Looked at before the rule, and disclosed: the 700 N bound on the gait before lateral_step_speed_search, pushed at
# 0.45, 0.55, 0.65, 0.85 and 1.05 m/s (survived four of the five; lateral_step_speed_search's file).
# Run:  repro sweep configs/studies/swing_bound_fig12_speed_search.yaml --workers 2
name: swing_bound_fig12_speed_search
description: "Fig. 12 walking with the stepping layer: the speed walked, unpushed and after the -1500 N push, vs the swing force bound, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  scenario.stepping.max_swing_force: [200.0, 350.0, 500.0, 700.0]  # N (shipped: 200)
  scenario.speed: [0.45, 0.55, 0.65, 0.75, 0.85, 0.95, 1.05, 1.15, 1.25, 1.35, 1.45]  # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived                                 # the rule reads mean_forward_com_speed_over_the_last_2_s_m_s (m/s)
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
