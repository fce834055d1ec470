# Study: the stepping layer's DCM law and placement on the trunk's CoM (scenario.stepping.com_estimate: trunk; docs/walking.md,
# "The trunk's CoM") on push_walking_stepping (Fig. 11 with the stepping layer). Why (written before the runs): on
# speed_walking_stepping it makes the stance soles flatter (trunk_estimate_speed_search); the Fig. 11 falls start with a
# stance sole tipping or spinning. Looked at before the rule, and disclosed: the shipped run (offset 0, held out) falls
# at 5.30 s with it against 5.345 s. Rule, fixed before the runs: the candidate whose gait survives the whole five-push
# schedule (walks to 19 s) at the most of these 16 offsets (gait_search_push_walking_stepping's, none of
# push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (the run goes on 1 s
# past a push's end) summed over the offsets, then the shipped value. The winner, if not com, is shipped only if every
# held-out target (push_offsets_stepping, the shipped run's verdict) is at least as good and one better.
# Run:  repro sweep configs/studies/trunk_estimate_schedule_search.yaml --workers 2
name: trunk_estimate_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule with the DCM law on the CoM or on the trunk's CoM, at schedule offsets the evaluation does not use"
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
  scenario.stepping.com_estimate: [com, trunk]        # shipped: com
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
