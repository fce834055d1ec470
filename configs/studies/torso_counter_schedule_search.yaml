# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) vs a stronger torso counter-rotation
# (scenario.stepping.torso_counter; shipped 1.0, the schema allows up to 2).
# Why (written before the committed runs): the swing force's reaction spins the 7.5 kg pelvis after push 2 (docs/
# walking.md, "Faster and longer steps"); the counter-rotation turns the HAT against the swing force's moment about the
# CoM, so that less of it reaches the stance leg. On these offsets, before the pelvis hold's damping was raised,
# torso_counter 0, 0.5 and 1.0 survived 0/20, 1/29 and 3/37 (schedules/pushes; an exploration disclosed in
# kept_speed_schedule_search.yaml): more was better up to the largest value tried.
# Looked at before the rule, and disclosed: this session's searches on these offsets (kept_speed_, torso_counter_limit_,
# step_time_, landing_hold_, pelvis_hold_, pelvis_excess_, speed_loop_, pelvis_damping_schedule_search); no candidate run.
# Rule: the torso_counter whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16
# offsets (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a
# push counts when the run goes on 1 s past its end) summed over the offsets, then the shipped value, then the smaller.
# The winner, if not the shipped value, is shipped only if every held-out target (push_offsets_stepping's 16 offsets
# with the winner: whole schedules survived, pushes survived; the shipped run's verdict from repro check) is at least as
# good as shipped (5/16, 45 pushes; 4 of 7) and one better.
# Run:  repro sweep configs/studies/torso_counter_schedule_search.yaml --workers 2
name: torso_counter_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs the torso counter-rotation's gain, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  scenario.stepping.torso_counter: [1.0, 1.5, 2.0]   # 1 (shipped: 1.0)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
