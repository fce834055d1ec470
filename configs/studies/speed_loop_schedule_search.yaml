# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) vs the speed loop's strength: its gain,
# its bound on one step's error and its bound on the correction (scenario.stepping.speed_integral, max_speed_error,
# max_speed_correction).
# Why (written before the committed runs): on pelvis_hold_offsets_stepping's 16 offsets (the shipped gait) what
# separates the falls after push 2 is the speed the gait enters it with: the six that fall walked -0.27 to +0.00 m/s over
# the second before it and push 2 took them to 1.75-1.96 m/s; the nine that take it walked -0.25 to -0.40 m/s and
# reached 1.55-1.74 m/s (docs/walking.md). Push 1 gives -1.6 m/s, but the shipped run walks -0.76 m/s 0.3-0.6 s after
# it and -0.24 to -0.39 m/s from 1 s on: each step's mean speed falls short of the kept speed, and with speed_memory 1.0
# the kept speed follows it down. The speed loop (speed_integral 0.4, one step's error bounded at 0.1 m/s, the
# correction at 0.5 m/s) exists to make the gait walk the kept speed; stronger, it could keep more of push 1's speed
# until push 2, as the paper's opposite pairs of pushes ask (../shared/WALKING_PHYSICS.md).
# Looked at before the rule, and disclosed: this session's other searches on these offsets (kept_speed_,
# torso_counter_limit_, step_time_, landing_hold_, pelvis_hold_ and pelvis_excess_schedule_search, the last shipped) and
# the speed over time of the shipped run (offset 0, held out) quoted above; no candidate run.
# Rule: the candidate whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16 offsets
# (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a push counts
# when the run goes on 1 s past its end) summed over the offsets, then fewer fields changed from push_walking_stepping
# (0.4, 0.1 m/s, 0.5 m/s). The winner, if not the shipped config, is shipped only if every held-out target
# (push_offsets_stepping's 16 offsets with the winner: whole schedules survived, pushes survived; the shipped run's
# verdict from repro check) is at least as good as shipped (5/16, 45 pushes; 4 of 7) and one better.
# Run:  repro sweep configs/studies/speed_loop_schedule_search.yaml --workers 2
name: speed_loop_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs the speed loop's gain and bounds, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  scenario.stepping.speed_integral: [0.4, 0.8]          # 1 (shipped: 0.4)
  scenario.stepping.max_speed_error: [0.1, 0.3]         # m/s (shipped: 0.1)
  scenario.stepping.max_speed_correction: [0.5, 1.0]    # m/s (shipped: 0.5)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
