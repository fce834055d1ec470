# Study: the fast gait's step time and swing bound (scenario.stepping.fast_step_time, fast_max_swing_force; used above
# fast_above = 1 m/s) on speed_walking_stepping, for Fig. 12's push at the fast speeds (docs/walking.md, "The fast
# gait"). Why (written before the committed runs): push_phase_speed_map_stepping gives the fast gait Fig. 12's push at
# 1.1-1.5 m/s survived at 0-2 of 8 instants (at 0.7-1.0 m/s 6-8 of 8); its values (0.25 s, 350 N) were chosen by
# unpushed fast speeds and Fig. 12's push at 1 m/s, below fast_above (swing_bound_speed_search, swing_bound_push_search).
# Candidates: fast_step_time 0.3 (the slow gait's) / 0.25 (shipped) / 0.2 s x fast_max_swing_force 350 (shipped) / 500 /
# 700 N. Cells: 1.15, 1.25, 1.35, 1.45 m/s, each pushed at 4.02, 4.10, 4.18 and 4.26 s (here) and unpushed
# (fast_speed_search); a pass walks the 12 s with its mean forward speed over the last 2 s within 0.1 m/s of the
# reference; none of
# speed_reference_stepping's, push_phase_speed_walking_stepping's or push_phase_speed_map_stepping's, which are held
# out, as is the shipped run.
# Rule, fixed before the runs: the candidate with the most passes of these 20 cells; ties by the shipped values, then
# the slower step, then the smaller bound. The winner, if not the shipped config, is shipped only if every held-out
# target is at least as good as shipped (speed_reference_stepping unpushed 12/12 and pushed 9/12 within 0.1 m/s,
# push_phase_speed_walking_stepping 8/8, push_phase_speed_map_stepping 40 of 96 within 0.1 m/s, the shipped run's
# verdict 6 of 9 from repro check) and one better.
# Looked at before the rule: push_phase_speed_map_stepping (held out here), nothing with these values.
# Run:  repro sweep configs/studies/fast_push_search.yaml --workers 2
name: fast_push_search
description: "Fig. 12 walking with the stepping layer at 1.15-1.45 m/s: the speed walked after the -1500 N push at four instants, vs the fast gait's step time and swing bound, at speeds and instants the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  scenario.stepping.fast_step_time: [0.3, 0.25, 0.2]             # s (shipped: 0.25)
  scenario.stepping.fast_max_swing_force: [350.0, 500.0, 700.0]  # N (shipped: 350)
  scenario.speed: [1.15, 1.25, 1.35, 1.45]                       # m/s
  scenario.pushes.0.start: [4.02, 4.10, 4.18, 4.26]              # s
metric: survived                                 # the rule reads mean_forward_com_speed_over_the_last_2_s_m_s (m/s)
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
