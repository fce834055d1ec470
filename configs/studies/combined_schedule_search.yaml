# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) vs three knobs together whose single
# searches on these offsets each did better than the shipped gait at one push: the CoM height 0.67 m
# (com_height_schedule_search: push 2 at 14 of 16 offsets against 10, 47 pushes against 38), the 0.01 s lift
# (lift_time_schedule_search: push 2 at 15, push 3 at 8 against 6, 46 pushes) and the 0.02 s longest double support
# (step_delay_schedule_search: 5 schedules against 4, 41 pushes). Why (written before the committed runs): each moved
# push 2 and push 3 differently, and none was searched with the others; the two that reached a held-out check
# (0.67 m, 0.02 s) survived 4/16 and 5/16 there against the shipped 5/16.
# Disclosed: the candidates' single-knob results on these same offsets are what chose them (the three searches
# above), so this search's tuning numbers favour them; the held-out check decides.
# Rule: the candidate whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16 offsets
# (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a push
# counts when the run goes on 1 s past its end) summed over the offsets, then fewer fields changed from
# push_walking_stepping, then the higher CoM, the longer lift, the longer double support. The winner, if not the
# shipped config, is shipped only if every held-out target (push_offsets_stepping's 16 offsets with the winner: whole
# schedules survived, pushes survived; the shipped run's verdict from repro check) is at least as good as shipped
# (5/16, 45 pushes; 4 of 7) and one better.
# Run:  repro sweep configs/studies/combined_schedule_search.yaml --workers 2
name: combined_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs the CoM height, the lift and the longest double support together, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  scenario.com_height: [0.6909, 0.67]                       # m (shipped: 0.6909)
  scenario.stepping.lift_time: [0.03, 0.01]                 # s (shipped: 0.03)
  scenario.stepping.max_double_support: [0.05, 0.02]        # s (shipped: 0.05)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
