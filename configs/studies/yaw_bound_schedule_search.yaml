# Study: the stance soles' yaw bound (controller.yaw.sole_bound, a departure; yaw_bound_speed_search.yaml says what it
# is) on Fig. 11's stepping gait, at the 16 tuning offsets of the five-push schedule. Why (written before the
# committed runs): of push_offsets_stepping's 11 falls (held out) 4 are preceded by a sole in contact turning more
# than 1 rad within 0.1 s; the others start with the torso pitching (0.4-0.8 rad) or the CoM moving sideways at 1-2.5
# m/s, so the bound may matter less here than on Fig. 12.
# Rule, fixed before the runs: the bound is switched on in push_walking_stepping if it survives more schedules here
# than off, ties by more pushes survived (a push is survived when the run walks 1.1 s past its start); a tie on both
# keeps it off. On, it is shipped only if the held-out yaw_bound_offsets_stepping (push_offsets_stepping's 16 offsets)
# gives at least 5/16 schedules and 45 pushes and the shipped run's verdict (repro check) at least 4 of 7, and one of
# them better.
# Run twice, disclosed: the first run's kernel did not count the passive ankle damper, which push_walking_stepping
# feeds forward on every sole (controller.damping.ankle_feedforward: all); the bound read the feed-forward's yaw as a
# moment off the sole and cut it, and every run fell at 1.275 s, before the first push (as the roll/pitch bound does
# when it does not count the damper, tests/test_attitude.py). The bound now counts controller.ankle_bound.damper as
# ankle_bound does (load_config demands it); this file's rule is unchanged, and its results are the second run's.
# Run:  repro sweep configs/studies/yaw_bound_schedule_search.yaml --workers 2
name: yaw_bound_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule with and without the stance soles' yaw bound, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  controller.yaw.sole_bound: [false, true]       # shipped: false
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
