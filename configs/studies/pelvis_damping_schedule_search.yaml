# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) vs more damping in the pelvis hold
# (controller.pelvis.kd; shipped 250 N m s/rad since pelvis_hold_schedule_search, whose grid stopped at 250).
# Why (written before the committed runs): 250 against 100 N m s/rad took the held-out schedules from 3/16 to 5/16
# (pelvis_hold_offsets_stepping), and the grid did not bracket the damping: the pelvis still pitches to -0.73 to -1.16
# and +0.95 to +1.56 rad over the 0.6 s after push 2 (docs/walking.md, "The pelvis hold's damping").
# Looked at before the rule, and disclosed: this session's searches on these offsets (kept_speed_, torso_counter_limit_,
# step_time_, landing_hold_, pelvis_hold_, pelvis_excess_, speed_loop_schedule_search); no candidate run.
# Rule: the kd whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16 offsets (none
# of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a push counts when
# the run goes on 1 s past its end) summed over the offsets, then the shipped value, then the smaller. The winner, if not
# the shipped value, is shipped only if every held-out target (push_offsets_stepping's 16 offsets with the winner:
# whole schedules survived, pushes survived; the shipped run's verdict from repro check) is at least as good as shipped
# (5/16, 45 pushes; 4 of 7) and one better.
# Run:  repro sweep configs/studies/pelvis_damping_schedule_search.yaml --workers 2
name: pelvis_damping_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs the pelvis hold's damping, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  controller.pelvis.kd: [250.0, 400.0, 600.0, 1000.0]   # N m s/rad (shipped: 250)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
