# Study: push_walking_stepping (Fig. 11 with the stepping layer) with the pelvis hold within the soles' room
# (controller.pelvis.sole_bound) and a faster, longer, stronger step. Why (written before the runs): with the bound the
# gait survives push 1 at 16 of sole_bound_schedule_search's offsets where it survived 7 unbounded, and every run then
# falls 0.4-1.5 s after push 2 (1500 N from behind), running forward at about 1.9 m/s with steps that land short: in
# the shipped run with the bound a swing sole covers 0.31 m of the 0.5-0.6 m its step needs and lands behind the stance
# sole (7.2-7.5 s). The schedule's point-mass bound (docs/walking.md, "What the schedule asks of model I") asks steps
# of 0.44-0.58 m every 0.2-0.25 s; a rest-to-rest quintic of 0.6 m in 0.25 s peaks at 55 m/s^2, about 720 N on a 13 kg
# leg, beyond the 500 N swing bound. The grid's values are round numbers at and beyond those scales, not searched
# before. Rule, fixed before the runs: the candidate whose gait survives the whole five-push schedule (walks to 19 s)
# at the most of these 16 offsets (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by
# the pushes survived (a push counts when the run goes on 1 s past its end) summed over the offsets, then fewer knobs
# changed from push_walking_stepping (false, 0.3 s, 500 N, 0.55 m). The winner, if not the shipped config, is shipped
# only if every held-out target (push_offsets_stepping, the shipped run's verdict) is at least as good and one better.
# Run:  repro sweep configs/studies/sole_bound_gait_search.yaml --workers 2
name: sole_bound_gait_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs the pelvis hold's sole bound, the step time, the swing force bound and the reach, at schedule offsets the evaluation does not use"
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
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  controller.pelvis.sole_bound: [false, true]          # shipped: false
  scenario.stepping.step_time: [0.3, 0.25]             # s (shipped: 0.3)
  scenario.stepping.max_swing_force: [500.0, 1000.0]   # N (shipped: 500)
  scenario.stepping.max_step: [0.55, 0.75]             # m (shipped: 0.55)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
