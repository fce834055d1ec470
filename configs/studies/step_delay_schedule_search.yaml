# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) vs what delays a capture step and the
# ankle's share of the DCM law: scenario.stepping.max_double_support (shipped 0.05 s), lift_time (0.03 s) and
# zmp_inset (0.02 m), none of them searched on this gait.
# Why (written before the committed runs): most schedules end at push 3 (1000 N towards -y for 0.1 s, 1.3 m/s); it
# moves the DCM about 0.35 m outward of a right stance sole (omega 3.8 1/s), where the left sole may not follow, so the
# right sole must step out after the left one's step, and every 0.1 s of delay grows the DCM's offset by e^(0.38) =
# 1.46x (docs/walking.md, "A quick inner step", "The pelvis hold's stiffness"). A step starts after up to
# max_double_support of double support and moves horizontally lift_time after lift-off; the inset keeps the desired
# ZMP 2 cm inside the stance sole's edges.
# Looked at before the rule, and disclosed: torso_gain_ and pelvis_stiffness_schedule_search on these offsets; no
# candidate of this grid run.
# Rule: the candidate whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16 offsets
# (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a push
# counts when the run goes on 1 s past its end) summed over the offsets, then the shipped values, then fewer fields
# changed. The winner, if not the shipped config, is shipped only if every held-out target (push_offsets_stepping's 16
# offsets with the winner: whole schedules survived, pushes survived; the shipped run's verdict from repro check) is at
# least as good as shipped (5/16, 45 pushes; 4 of 7) and one better.
# Run:  repro sweep configs/studies/step_delay_schedule_search.yaml --workers 2
name: step_delay_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs the double support's and the lift's delays and the ZMP's inset, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  scenario.stepping.max_double_support: [0.05, 0.02]   # s (shipped: 0.05)
  scenario.stepping.lift_time: [0.03, 0.01]            # s (shipped: 0.03)
  scenario.stepping.zmp_inset: [0.02, 0.0]             # m (shipped: 0.02)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
