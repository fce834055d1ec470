# Study: push_walking_stepping (Fig. 11 with the stepping layer) with the pelvis hold within the soles' room
# (controller.pelvis.sole_bound: true) and a swing sole held flatter for its landing. Why (written before the runs): with
# the bound Fig. 11's first push is taken at every offset of sole_bound_schedule_search, and the later falls start
# with a sole landing on its edge or heel: on push_walking with the bound (the shipped run, held out, looked at in the
# Python loop) the swing sole lands rolled 0.56 rad 0.09 s after push 3 (10.09 s), and the compiled run falls at
# 10.31 s; unpushed on
# speed_walking_stepping every tilted row of stance contact lies in the first 0.15 s after a touchdown, heel down
# (docs/walking.md, "The pelvis hold within the sole"). The swing sole's attitude PD (controller.swing.attitude_kp,
# 50 N m/rad shipped) against the ankles' passive damper (20 N m s/rad) is a lag of 0.4 s, longer than a step; the
# candidates are a stiffer PD (250, 1000 N m/rad: the values of moment_speed_search) and the damper fed forward on the
# swing ankles (controller.damping.ankle_model 20 = sim.ankle_damping, ankle_feedforward: swing). Rule, fixed before the
# runs: the candidate whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16 offsets
# (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a push counts
# when the run goes on 1 s past its end) summed over the offsets, then fewer knobs changed from push_walking_stepping (the
# bound counts as one). The winner is shipped in push_walking_stepping only if every held-out target (push_offsets_stepping
# with the winner, the shipped run's verdict) is at least as good and one better.
# Run:  repro sweep configs/studies/sole_bound_landing_search.yaml --workers 2
name: sole_bound_landing_search
description: "Fig. 11 walking with the stepping layer, the pelvis hold within the soles' room: the five-push schedule vs the swing sole's attitude gain and the swing ankles' damper fed forward, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  controller.pelvis.kd: 100.0                  # push_walking_stepping before pelvis_hold_schedule_search (the gait this study was run on)
  scenario.stepping.unfreeze_distance: 0.0  # push_walking_stepping before unfreeze_schedule_search (the gait this study was run on)
  controller.attitude.yaw: world              # push_walking_stepping before speed_keeping_schedule_search (the gait this study was run on)
  controller.ankle_bound.enabled: false       # (the same)
  controller.ankle_bound.damper: 0.0          # (the same)
  controller.yaw.kp: 1000.0                   # (the same)
  scenario.stepping.step_width: [0.10, 0.40]  # (the same)
  scenario.stepping.lateral_gain: 0.8         # (the same)
  scenario.stepping.speed_memory: 0.1         # (the same)
  scenario.stepping.speed_integral: 0.0       # (the same)
  scenario.stepping.max_swing_force: 500.0    # (the same)
  sim.loop: compiled
  controller.pelvis.sole_bound: true
  controller.damping.ankle_feedforward: swing
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  controller.swing.attitude_kp: [50.0, 250.0, 1000.0]   # N m/rad (shipped: 50)
  controller.damping.ankle_model: [0.0, 20.0]           # N m s/rad (shipped: 0, off)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
