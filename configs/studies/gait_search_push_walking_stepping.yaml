# Study: push_walking_stepping (Fig. 11 with the stepping layer) with what speed_walking_stepping gained this round, one
# at a time and together: 0.25 s steps, the learnt bias bounded at 0.1 m, a 250 N m/rad swing-sole attitude
# (docs/walking.md, "The swing's moment and the swing sole's attitude"). Rule, fixed before the runs: the candidate
# whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16 offsets
# (yaw_gain_search_push_walking's, none of push_offsets_stepping's, which is held out, as is the shipped run); ties by
# the pushes survived (the run goes on 1 s past a push's end) summed over the offsets, then fewer knobs changed from
# push_walking_stepping (0.3 s, 0.2 m, 50 N m/rad). The winner, if not the shipped config, is shipped only if every
# held-out target is at least as good and one better.
# Run:  repro sweep configs/studies/gait_search_push_walking_stepping.yaml --workers 2
name: gait_search_push_walking_stepping
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs the step time, the bias bound and the swing-sole attitude gain, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  controller.pelvis.kd: 100.0                  # push_walking_stepping before pelvis_hold_schedule_search (the gait this study was run on)
  scenario.stepping.unfreeze_distance: 0.0  # push_walking_stepping before unfreeze_schedule_search (the gait this study was run on)
  controller.attitude.yaw: world               # push_walking_stepping before speed_keeping_schedule_search (the gait this study was run on)
  controller.damping.ankle_model: 0.0          # (the same)
  controller.damping.ankle_feedforward: swing  # (the same)
  controller.ankle_bound.enabled: false        # (the same)
  controller.ankle_bound.damper: 0.0           # (the same)
  controller.yaw.kp: 1000.0                    # (the same)
  scenario.stepping.step_width: [0.10, 0.40]   # (the same)
  scenario.stepping.lateral_gain: 0.8          # (the same)
  scenario.stepping.speed_memory: 0.1          # (the same)
  scenario.stepping.speed_integral: 0.0        # (the same)
  scenario.stepping.max_swing_force: 500.0     # (the same)
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  scenario.stepping.step_time: [0.3, 0.25]            # s (shipped: 0.3)
  scenario.stepping.max_bias: [0.2, 0.1]              # m (shipped: 0.2)
  controller.swing.attitude_kp: [50.0, 250.0]         # N m/rad (shipped: 50)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
