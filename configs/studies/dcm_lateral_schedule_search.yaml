# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) vs the DCM law's gain and the lateral gain
# around their shipped values (scenario.stepping.dcm_gain 2.0, lateral_gain 0.5), on the gait with the pelvis damping.
# Why (written before the committed runs): of the 11 held-out falls 6 come after push 2 and 4 after push 3. The DCM
# gain sets how fast the ZMP within a step removes a DCM error (after push 2 the DCM runs ahead of the plan); the
# lateral gain how much of a lateral DCM deviation one step removes (push 3 gives 1.33 m/s sideways). Both were last
# set before the speed-keeping search changed the gait (dcm_gain 3 and lateral_gain 0.3 were explored on it without
# gain, disclosed in docs/walking.md).
# Looked at before the rule, and disclosed: this session's searches on these offsets (kept_speed_, torso_counter_limit_,
# step_time_, landing_hold_, pelvis_hold_, pelvis_excess_, speed_loop_, pelvis_damping_, torso_counter_,
# inner_step_schedule_search); no candidate run.
# Rule: the candidate whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16 offsets
# (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a push counts
# when the run goes on 1 s past its end) summed over the offsets, then fewer fields changed from push_walking_stepping
# (2.0, 0.5), then the shipped dcm_gain's side (the smaller change in gain). The winner, if not the shipped config, is
# shipped only if every held-out target (push_offsets_stepping's 16 offsets with the winner: whole schedules survived,
# pushes survived; the shipped run's verdict from repro check) is at least as good as shipped (5/16, 45 pushes; 4 of 7)
# and one better.
# Run:  repro sweep configs/studies/dcm_lateral_schedule_search.yaml --workers 2
name: dcm_lateral_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs the DCM law's gain and the lateral gain, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  scenario.stepping.dcm_gain: [1.5, 2.0, 2.5]        # 1/s (shipped: 2.0)
  scenario.stepping.lateral_gain: [0.4, 0.5, 0.6]    # 1 (shipped: 0.5)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
