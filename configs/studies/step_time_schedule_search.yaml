# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) vs faster and longer steps: the nominal
# step time, the reach and the swing force bound, together.
# Why (written before the committed runs): the point-mass bound of ../shared/WALKING_PHYSICS.md (an exact LIPM, the
# neutral rule, instant swing) survives the paper's five pushes over 16 offsets at 10/16 with 0.30 s steps and a 0.6 m
# reach, 11/16 at 0.25 s and 0.5 m, 16/16 at 0.25 s and 0.6 m and at 0.20 s and 0.5 m. The shipped gait steps every
# 0.3 s (nominal) with a 0.55 m reach, which that bound already puts below issue 20's 14/16. The step time was searched
# before (gait_search_push_walking_stepping, sole_bound_gait_search) on gaits that fell after push 1 or 2 whatever their
# steps; the shipped gait takes push 1 at every offset and push 2 at most. Faster steps need a larger swing force (a
# quintic 0.5 m step in 0.2 s peaks at about 72 m/s^2), so the bound is searched with them.
# Looked at before the rule, and disclosed: kept_speed_schedule_search and torso_counter_limit_schedule_search (their own
# rules, not shipped) on these offsets; the shipped gait's fall at the held-out offset 0.035 s.
# Rule: the candidate whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16 offsets
# (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a push counts
# when the run goes on 1 s past its end) summed over the offsets, then fewer fields changed from push_walking_stepping
# (0.3 s, 0.55 m, 700 N), then the slower step. The winner, if not the shipped config, is shipped only if every
# held-out target (push_offsets_stepping's 16 offsets with the winner: whole schedules survived, pushes survived; the
# shipped run's verdict from repro check) is at least as good as shipped (3/16, 34 pushes; 4 of 7) and one better.
# Run:  repro sweep configs/studies/step_time_schedule_search.yaml --workers 2
name: step_time_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs the step time, the reach and the swing force bound, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  controller.pelvis.kd: 100.0                  # push_walking_stepping before pelvis_hold_schedule_search (the gait this study was run on)
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  scenario.stepping.step_time: [0.3, 0.25, 0.2]         # s (shipped: 0.3)
  scenario.stepping.max_step: [0.55, 0.65]              # m (shipped: 0.55)
  scenario.stepping.max_swing_force: [700.0, 1000.0]    # N (shipped: 700)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
