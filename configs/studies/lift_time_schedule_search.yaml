# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) vs the swing sole's lift before it moves
# horizontally (scenario.stepping.lift_time, shipped 0.03 s).
# Why (written before the committed runs): in step_delay_schedule_search the 0.01 s lift took push 2 at 15 of its 16
# tuning offsets against the shipped 10 (push 2 ends 6 of the 11 held-out schedules that fall), but push 3 at fewer
# (8 with the shipped double support, against the shipped gait's 6), and whole schedules at 3 against
# 4; that grid had only 0.03 and 0.01 s. Between them the lift may keep push 2's gain and lose less of push 3.
# (Corrected after the runs: with the shipped inset that grid's 0.01 s lift took push 3 at 8 offsets, more than the
# shipped gait's 6, not fewer; it lost the schedules at pushes 4 and 5. The rule above is unchanged.)
# Looked at before the rule, and disclosed: step_delay_schedule_search's results on these offsets (the 0.01 s cells
# are this grid's 0.01 s cells, the same runs); torso_gain_, pelvis_stiffness_, sole_attitude_schedule_search.
# Rule: the lift_time whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16 offsets
# (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a push
# counts when the run goes on 1 s past its end) summed over the offsets, then the shipped value, then the longer lift.
# The winner, if not the shipped value, is shipped only if every held-out target (push_offsets_stepping's 16 offsets
# with the winner: whole schedules survived, pushes survived; the shipped run's verdict from repro check) is at least
# as good as shipped (5/16, 45 pushes; 4 of 7) and one better.
# Run:  repro sweep configs/studies/lift_time_schedule_search.yaml --workers 2
name: lift_time_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs the swing sole's lift time, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  scenario.stepping.lift_time: [0.03, 0.025, 0.02, 0.015, 0.01]   # s (shipped: 0.03)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
