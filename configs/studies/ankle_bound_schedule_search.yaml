# Study: push_walking_stepping (Fig. 11 with the stepping layer) with every supporting ankle within its sole's room
# (controller.ankle_bound, counting the passive damper: damper 20), the ankles' damper fed forward on every sole
# (controller.damping.ankle_model 20, ankle_feedforward: all) and eq. 19's yaw gain K_PY (paper 1000 N m/rad, shipped).
# Why (written before the committed runs): after push 1 the stance sole tips (0.81 rad, tests/test_attitude.py) and then
# spins: in the falls looked at the base yaws 1 rad within 0.3 s while eq. 19 asks for up to 1065 N m (K_PY 1000 on a
# 1 rad heading error), far beyond a sole's friction couple; speed_walking_stepping ships K_PY 100 for that reason, and
# push_walking_stepping's gain was never searched. Looked at before the rule, and disclosed: this grid was run once on
# these offsets while the bound was built (an exploration; the runs are deterministic, so this file's results are those
# numbers), with probes at the first offset.
# Rule: the candidate whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16 offsets
# (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a push counts
# when the run goes on 1 s past its end) summed over the offsets, then fewer knobs changed from push_walking_stepping
# (K_PY 1000, the bound off, ankle_model 0). The winner, if not the shipped config, is shipped in push_walking_stepping
# only if every held-out target (push_offsets_stepping with the winner, the shipped run's verdict) is at least as good
# and one better.
# Run:  repro sweep configs/studies/ankle_bound_schedule_search.yaml --workers 2
name: ankle_bound_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs every stance ankle within its sole's room, the ankles' damper fed forward and eq. 19's yaw gain, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  controller.pelvis.kd: 100.0                  # push_walking_stepping before pelvis_hold_schedule_search (the gait this study was run on)
  scenario.stepping.unfreeze_distance: 0.0  # push_walking_stepping before unfreeze_schedule_search (the gait this study was run on)
  controller.attitude.yaw: world              # push_walking_stepping before speed_keeping_schedule_search (the gait this study was run on)
  scenario.stepping.step_width: [0.10, 0.40]  # (the same)
  scenario.stepping.lateral_gain: 0.8         # (the same)
  scenario.stepping.speed_memory: 0.1         # (the same)
  scenario.stepping.speed_integral: 0.0       # (the same)
  scenario.stepping.max_swing_force: 500.0    # (the same)
  sim.loop: compiled
  controller.ankle_bound.damper: 20.0                  # N m s/rad, = sim.ankle_damping (used with the bound on)
  controller.damping.ankle_feedforward: all            # used with ankle_model > 0
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  controller.yaw.kp: [1000.0, 300.0, 100.0]            # N m/rad (shipped: 1000, the paper's)
  controller.ankle_bound.enabled: [false, true]        # shipped: false
  controller.damping.ankle_model: [0.0, 20.0]          # N m s/rad (shipped: 0)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
