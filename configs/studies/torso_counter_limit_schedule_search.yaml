# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) vs a bound on the torso counter-rotation's
# moment (scenario.stepping.torso_counter_limit, a departure; null: unbounded, shipped).
# Why (written before the committed runs): on push_offsets_stepping's 16 offsets 10 of the 13 schedules that fall do so
# 0.64-1.41 s after push 2. In the shipped gait's fall at the held-out offset 0.035 s (looked at before the rule, and
# disclosed; no candidate run there) the swing force sits at its 700 N bound for most of 0.5 s after push 2, and with
# torso_counter 1.0 its moment about the CoM (about 450 N m) shifts eq. 24's pitch reference by up to 0.5 rad; the
# torso joint's torque stays at its 300 N m effort, the torso pitches 0.5-0.6 rad forward onto its joint limit with
# both hips at theirs, and the robot falls 1.2 s after the push. Bounded, the reference asks no more of the torso than
# its joints give, and no more lean than the counter moment needs.
# Also run before the rule on these 16 tuning offsets, and disclosed: torso_counter 0, 0.5 and 1.0 (shipped): 0/20,
# 1/29 and 3/37 (schedules/pushes); and kept_speed_schedule_search (its own rule; not shipped).
# Rule: the torso_counter_limit whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16
# offsets (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a
# push counts when the run goes on 1 s past its end) summed over the offsets, then the larger bound (null: unbounded
# counts as the largest). The winner is shipped in push_walking_stepping only if every held-out target
# (push_offsets_stepping's 16 offsets with the winner: whole schedules survived, pushes survived; the shipped run's
# verdict from repro check) is at least as good as shipped (3/16, 34 pushes; 4 of 7) and one better.
# Run:  repro sweep configs/studies/torso_counter_limit_schedule_search.yaml --workers 2
name: torso_counter_limit_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs a bound on the torso counter-rotation's moment, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  controller.pelvis.kd: 100.0                  # push_walking_stepping before pelvis_hold_schedule_search (the gait this study was run on)
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  scenario.stepping.torso_counter_limit: [null, 50.0, 100.0, 150.0, 200.0, 300.0]  # N m (shipped: null, unbounded)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
