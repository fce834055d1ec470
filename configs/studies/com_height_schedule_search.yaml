# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) vs the CoM height reference
# (scenario.com_height, shipped 0.6909 m, speed_walking's crouched height; never searched on the stepping gait).
# Why (written before the committed runs): on this gait's 16 tuning offsets (torso_gain_schedule_search's shipped
# candidate) every one of the 8 falls that follow a push within 1.1 s has a knee at its extension limit (0.02 rad)
# within 0.6 s of the push, against 10 of the 38 pushes survived (docs/walking.md, "The joint limits after a push").
# A lower CoM leaves the knees more flexion before they straighten, so a longer step before the leg is singular, at
# the cost of a faster LIPM (omega 3.77 1/s at 0.69 m, 3.95 1/s at 0.63 m) and larger knee torques.
# Looked at before the rule, and disclosed: this session's torso_gain_, pelvis_stiffness_, step_delay_,
# sole_attitude_ and lift_time_schedule_search on these offsets; no candidate of this grid run.
# Rule: the com_height whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16
# offsets (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a
# push counts when the run goes on 1 s past its end) summed over the offsets, then the shipped value, then the higher.
# The winner, if not the shipped value, is shipped only if every held-out target (push_offsets_stepping's 16 offsets
# with the winner: whole schedules survived, pushes survived; the shipped run's verdict from repro check) is at least
# as good as shipped (5/16, 45 pushes; 4 of 7) and one better.
# Run:  repro sweep configs/studies/com_height_schedule_search.yaml --workers 2
name: com_height_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs the CoM height reference, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  scenario.com_height: [0.6909, 0.67, 0.65, 0.63]   # m (shipped: 0.6909)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
