# Study: push_walking_stepping (Fig. 11 with the stepping layer) with eq. 24's yaw held to the pelvis's
# (controller.attitude.yaw: pelvis, a departure from the shipped reading) or to the world's (shipped).
# Why (written before the runs): after Fig. 11's first push the base yaws beyond 0.5 rad about 0.4 s after the push in
# every run measured (docs/walking.md, "Every stance ankle within its sole"). Eq. 24 as shipped holds the HAT at world
# yaw zero, so the push's yaw impulse turns only the pelvis and legs: on push_walking_stepping the base turns 1.30 rad
# in 4.0-4.6 s and the torso yaw joint reaches its 1.0 rad limit. The paper calls eq. 24 a local feedback on the torso
# angles; read so in yaw (controller.attitude.yaw: pelvis) the HAT turns with the pelvis and the whole robot's yaw
# inertia takes the impulse: 0.40 rad (tests/test_attitude.py). Also run before this rule, on push_walking_stepping at
# the Fig. 11 search's first offset (0.0175 s), disclosed: the shipped gait fell at 5.01 s with it (5.52 s without), the
# ankle bound's winner at 7.64 s (7.66 s).
# Rule, fixed before the runs: over this study's candidates and torso_yaw_schedule_search_bound's (the same with the
# ankle_bound_schedule_search winner's fields), the one whose gait survives the whole five-push schedule (walks to 19 s)
# at the most of these 16 offsets (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by
# the pushes survived (a push counts when the run goes on 1 s past its end) summed over the offsets, then fewer fields
# changed from push_walking_stepping. The winner, if not the shipped config, is shipped in push_walking_stepping only if
# every held-out target (push_offsets_stepping with the winner, the shipped run's verdict) is at least as good and one
# better.
# Run:  repro sweep configs/studies/torso_yaw_schedule_search.yaml --workers 2
name: torso_yaw_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule with eq. 24's yaw held to the world or to the pelvis, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  controller.pelvis.kd: 100.0                  # push_walking_stepping before pelvis_hold_schedule_search (the gait this study was run on)
  scenario.stepping.unfreeze_distance: 0.0  # push_walking_stepping before unfreeze_schedule_search (the gait this study was run on)
  controller.damping.ankle_model: 0.0          # push_walking_stepping before speed_keeping_schedule_search (the gait this study was run on)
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
  controller.attitude.yaw: [world, pelvis]             # shipped: world
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
