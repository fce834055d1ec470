# Study: the pelvis hold within each supporting sole's room (controller.pelvis.sole_bound, a departure) on
# push_walking_stepping (Fig. 11 with the stepping layer).
# Why (written before the runs): in every fall after Fig. 11's and Fig. 12's pushes the stance sole tips within 0.15 s
# of the push (docs/walking.md, thirteenth round). Decomposed per tick (push_walking_stepping, 3.85-4.45 s, Python loop;
# docs/walking.md, "The pelvis hold within the sole"), the pelvis hold makes nearly all of the stance ankle's pitch
# torque: -274 to -343 N m against 25-65 N m that f_z times the sole's room holds. controller.pelvis.sole_bound scales each
# foot's share of the hold's roll and pitch moment so that the centre of pressure it asks stays on that sole
# (repro.control.attitude.sole_room; a switch, nothing in it is tuned). Looked at before the rule, and disclosed (the
# shipped runs, held out): push_walking_stepping falls at 7.78 s with it against 5.345 s; push_walking at 10.31 s
# against 4.30 s; speed_walking_stepping walks the 12 s either way (flat 73.3 against 80.6 %, 1.008 against 1.043 m/s);
# speed_walking falls at 6.95 s with it and walks the 12 s without.
# Rule, fixed before the runs: the candidate whose gait survives the whole five-push schedule (walks to 19 s) at the
# most of these 16 offsets (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the
# pushes survived (a push counts when the run goes on 1 s past its end) summed over the offsets, then the shipped value
# (false). The winner, if true, is shipped in push_walking_stepping only if every held-out target (push_offsets_stepping,
# the shipped run's verdict) is at least as good and one better.
# Run:  repro sweep configs/studies/sole_bound_schedule_search.yaml --workers 2
name: sole_bound_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule with the pelvis hold unbounded or within the soles' room, at schedule offsets the evaluation does not use"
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
  controller.pelvis.sole_bound: [false, true]          # shipped: false
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
