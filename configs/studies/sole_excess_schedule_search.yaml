# Study: push_walking_stepping (Fig. 11 with the stepping layer) with the pelvis hold within the soles' room, the
# moment the soles cannot take dropped or given to the pelvis by the torso joints (controller.pelvis.excess, a departure).
# Why (written before the runs): with controller.pelvis.sole_bound the stance sole no longer tips after Fig. 11's first
# push, but the pelvis does: its largest pitch in 4.0-4.6 s is 0.98 rad on push_walking_stepping and 1.05 rad on
# push_walking (0.30 and 0.72 unbounded), 1.39-1.43 rad after push 2, and on speed_walking_stepping's pushed 0.65 m/s
# search cell (sole_bound_speed_search, looked at) 0.83 rad, where the unbounded hold keeps 0.17. The bound drops the
# moment the soles cannot take. controller.pelvis.excess: torso gives it to the pelvis through the torso joints instead,
# the HAT taking the reaction (the hip strategy; a switch, nothing in it is tuned). Looked at before the rule, and
# disclosed (the shipped runs, held out): with it push_walking_stepping falls at 7.56 s (7.78 with the bound alone,
# 5.345 unbounded), its pelvis pitch 0.60 rad in 4.0-4.6 s and the HAT's 0.88; push_walking at 7.85 s (10.31, 4.30),
# pelvis 0.30 rad, HAT 0.45.
# Rule, fixed before the runs: of three candidates, push_walking_stepping as shipped (unbounded; its runs on these offsets are
# sole_bound_schedule_search's false cells), the bound alone (this study's none cells, the same runs as sole_bound_schedule_search's
# true cells) and the bound with the excess to the torso (this study's torso cells), the one whose gait survives the whole
# five-push schedule (walks to 19 s) at the most of these 16 offsets (none of push_offsets_stepping's, which is held out, as is the
# shipped run); ties by the pushes survived (a push counts when the run goes on 1 s past its end) summed over the
# offsets, then fewer knobs changed from push_walking_stepping. The winner, if not the shipped config, is shipped only if every
# held-out target (push_offsets_stepping, the shipped run's verdict) is at least as good and one better.
# Run:  repro sweep configs/studies/sole_excess_schedule_search.yaml --workers 2
name: sole_excess_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule with the pelvis hold within the soles' room, its excess dropped or given to the torso, at schedule offsets the evaluation does not use"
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
  controller.pelvis.sole_bound: true
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  controller.pelvis.excess: [none, torso]            # shipped: none (and the bound off)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
