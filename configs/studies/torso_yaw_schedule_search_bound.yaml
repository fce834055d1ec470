# Study: torso_yaw_schedule_search's candidates with ankle_bound_schedule_search's winner's fields (K_PY 300, every
# stance ankle within its sole's room counting the damper, the damper fed forward on every sole). Its rule is in
# torso_yaw_schedule_search.yaml.
# Run:  repro sweep configs/studies/torso_yaw_schedule_search_bound.yaml --workers 2
name: torso_yaw_schedule_search_bound
description: "Fig. 11 walking with the stepping layer, every stance ankle within its sole's room, the ankles' damper fed forward and K_PY 300: the five-push schedule with eq. 24's yaw held to the world or to the pelvis, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  controller.pelvis.kd: 100.0                  # push_walking_stepping before pelvis_hold_schedule_search (the gait this study was run on)
  scenario.stepping.unfreeze_distance: 0.0  # push_walking_stepping before unfreeze_schedule_search (the gait this study was run on)
  scenario.stepping.step_width: [0.10, 0.40]  # push_walking_stepping before speed_keeping_schedule_search (the gait this study was run on)
  scenario.stepping.lateral_gain: 0.8         # (the same)
  scenario.stepping.speed_memory: 0.1         # (the same)
  scenario.stepping.speed_integral: 0.0       # (the same)
  scenario.stepping.max_swing_force: 500.0    # (the same)
  sim.loop: compiled
  controller.yaw.kp: 300.0
  controller.ankle_bound.enabled: true
  controller.ankle_bound.damper: 20.0
  controller.damping.ankle_model: 20.0
  controller.damping.ankle_feedforward: all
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
