# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) vs the swing force bound
# (scenario.stepping.max_swing_force, on eq. 14's whole horizontal force). Why (written before the committed runs): in
# the runs that take push 3 and fall before push 4 (combined_schedule_search, docs/walking.md) each step's lateral swing
# force reaches 300-700 N; 700 N at a sole 0.6 m below the hip asks about 420 N m of the swing hip's roll joint (effort
# 250 N m), and the reaction rolls the pelvis to +-1 rad. The bound was last searched at 500/700 N jointly with five
# other fields (speed_keeping_schedule_search, on an earlier gait) and at 700/1000 N with the step time
# (step_time_schedule_search).
# Looked at before the rule: nothing with these values on this gait.
# Rule: the value whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16 offsets
# (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a push
# counts when the run goes on 1 s past its end) summed over the offsets, then the shipped value, then the larger bound.
# The winner, if not the shipped value, is shipped only if every held-out target (push_offsets_stepping's 16 offsets
# with the winner: whole schedules survived, pushes survived; the shipped run's verdict from repro check) is at least
# as good as shipped (5/16, 45 pushes; 4 of 7) and one better.
# Run:  repro sweep configs/studies/swing_bound_schedule_search.yaml --workers 2
name: swing_bound_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs the swing force bound, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  scenario.stepping.max_swing_force: [700.0, 600.0, 500.0, 400.0]   # N (shipped: 700)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
