# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) vs the swing sole's attitude gain
# (controller.swing.attitude_kp, shipped 50 N m/rad; moment_search_push_walking_stepping tried 50/250/500 on the gait
# before speed_keeping_schedule_search, where no candidate survived a schedule; speed_walking_stepping ships 250).
# Why (written before the committed runs): in a tuning run that falls after push 3 (torso_gain_schedule_search's shipped
# candidate at the 0.2275 s offset) the right sole's capture step lands 0.28 s after the push rolled -0.31 rad, stays
# rolled -0.28 to -0.18 rad over the next 0.1 s, and slides 0.24 m back inwards while in contact, as the pelvis rolls
# from -0.7 to +2.4 rad (docs/walking.md, "The delays before a capture step").
# Looked at before the rule, and disclosed: torso_gain_, pelvis_stiffness_, step_delay_schedule_search on these offsets;
# no candidate of this grid run on this gait.
# Rule: the attitude_kp whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16 offsets
# (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a push
# counts when the run goes on 1 s past its end) summed over the offsets, then the shipped value, then the smaller. The
# winner, if not the shipped value, is shipped only if every held-out target (push_offsets_stepping's 16 offsets with
# the winner: whole schedules survived, pushes survived; the shipped run's verdict from repro check) is at least as good
# as shipped (5/16, 45 pushes; 4 of 7) and one better.
# Run:  repro sweep configs/studies/sole_attitude_schedule_search.yaml --workers 2
name: sole_attitude_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs the swing sole's attitude gain, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  controller.swing.attitude_kp: [50.0, 150.0, 250.0, 500.0]   # N m/rad (shipped: 50)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
