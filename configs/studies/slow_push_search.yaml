# Study: the swing force bound of Fig. 12's stepping gait, for Fig. 12's push at slow speeds over many instants
# (docs/walking.md, "The swing bound at slow speeds, over the push's phase"). Why (written before the committed runs):
# push_phase_speed_map_stepping gives the shipped gait Fig. 12's push survived at 2, 2 and 4 of 8 instants at 0.4,
# 0.5 and 0.6 m/s (6-8 at 0.7-1.0 m/s); after it the gait walks backwards at 1-1.6 m/s with every step's swing force at
# its 200 N bound and runs away (the 0.6 m/s run of speed_reference_stepping). swing_bound_fig12_speed_search kept
# 200 N, but its slow pushed cells (one instant per speed) passed with every bound but 700 N, so they did not tell the
# bounds apart; the map shows the outcome hangs on the push's phase.
# Candidates: max_swing_force 200 (shipped) / 350 / 500 / 700 N. Cells: 0.45, 0.55 and 0.65 m/s pushed at 4.02, 4.06,
# ..., 4.30 s (here, 24) and Fig. 12's push at 1 m/s at lateral_step_push_search's 16 instants (slow_push_search_fig12);
# a cell passes when it walks the 12 s with its mean forward speed over the last 2 s within 0.1 m/s of the reference
# (at 1 m/s: when it walks the 12 s). None of speed_reference_stepping's, push_phase_speed_walking_stepping's or
# push_phase_speed_map_stepping's cells, which are held out, as is the shipped run.
# Rule, fixed before the runs: the candidate with the most passes of the 40 cells; ties by the smaller bound. The
# winner, if not the shipped config, is shipped only if every held-out target is at least as good as shipped
# (speed_reference_stepping unpushed 12/12 and pushed 9/12 within 0.1 m/s, push_phase_speed_walking_stepping 8/8,
# push_phase_speed_map_stepping 40 of 96 within 0.1 m/s, the shipped run's verdict 6 of 9 from repro check) and one
# better.
# Looked at before the rule: push_phase_speed_map_stepping (held out here) and swing_bound_fig12_*'s cells.
# Run:  repro sweep configs/studies/slow_push_search.yaml --workers 2
name: slow_push_search
description: "Fig. 12 walking with the stepping layer at 0.45-0.65 m/s: the speed walked after the -1500 N push at 8 instants vs the swing force bound, at speeds and instants the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  scenario.stepping.max_swing_force: [200.0, 350.0, 500.0, 700.0]  # N (shipped: 200)
  scenario.speed: [0.45, 0.55, 0.65]                              # m/s
  scenario.pushes.0.start: [4.02, 4.06, 4.10, 4.14, 4.18, 4.22, 4.26, 4.30]  # s
metric: survived                                 # the rule reads mean_forward_com_speed_over_the_last_2_s_m_s (m/s)
x: scenario.pushes.0.start
y: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
