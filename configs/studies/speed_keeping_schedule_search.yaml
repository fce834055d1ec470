# Study: push_walking_stepping (Fig. 11 with the stepping layer) asked to keep the speed each push gives it and to step
# wide enough for the lateral pushes, on top of session 24's two departures (every stance ankle within its sole's room
# counting the damper, the damper fed forward on every sole, eq. 24's yaw relative to the pelvis).
# Why (written before the committed runs): with those departures 10 of 16 tuning runs take push 1 and all fall 0.5-0.8 s
# after push 2, entering it at 0.00-0.26 m/s instead of push 1's -1.5 m/s (docs/walking.md, "Eq. 24's yaw relative to the
# pelvis"); the speed memory (0.1 shipped) lets the kept speed decay and the robot walks slower than the LIPM for a given
# DCM offset, which the speed loop (speed_integral) corrects; the lateral pushes (1000 N, 1.33 m/s) ask for a sole
# spacing beyond the shipped 0.40 m bound, and lateral_gain 0.8 brakes the sideways speed within about one step.
# Looked at before the rule, and disclosed: about 140 combinations of these knobs (and of max_speed_correction, which
# never acted, and a 0.70 m width bound, identical to 0.55) were run on these 16 offsets while the idea was explored
# (an exploration; the runs are deterministic, so this file's results are those numbers); the best of them survived
# the whole schedule at 2 of 16.
# Rule: the candidate whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16 offsets
# (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a push counts
# when the run goes on 1 s past its end) summed over the offsets, then fewer knobs changed from push_walking_stepping
# (speed_memory 0.1, speed_integral 0, max_swing_force 500 N, K_PY 1000 -- here 300 or 100 --, step_width [0.10, 0.40],
# lateral_gain 0.8). The winner is shipped in push_walking_stepping only if every held-out target (push_offsets_stepping's
# 16 offsets with the winner: whole schedules survived; the shipped run's verdict from repro check) is at least as good
# as shipped (0/16; 2 of 7) and one better.
# Run:  repro sweep configs/studies/speed_keeping_schedule_search.yaml --workers 2
name: speed_keeping_schedule_search
description: "Fig. 11 walking with the stepping layer (ankles within their soles, the damper fed forward, eq. 24's yaw to the pelvis): the five-push schedule vs the speed memory, the speed loop, the swing bound, K_PY, the sole spacing bound and the lateral gain, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  controller.pelvis.kd: 100.0                  # push_walking_stepping before pelvis_hold_schedule_search (the gait this study was run on)
  scenario.stepping.unfreeze_distance: 0.0  # push_walking_stepping before unfreeze_schedule_search (the gait this study was run on)
  sim.loop: compiled
  controller.ankle_bound.enabled: true
  controller.ankle_bound.damper: 20.0                  # N m s/rad, = sim.ankle_damping
  controller.damping.ankle_model: 20.0                 # N m s/rad
  controller.damping.ankle_feedforward: all
  controller.attitude.yaw: pelvis
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  scenario.stepping.speed_memory: [0.1, 1.0]           # 1 (shipped: 0.1)
  scenario.stepping.speed_integral: [0.0, 0.4]         # 1 (shipped: 0)
  scenario.stepping.max_swing_force: [500.0, 700.0]    # N (shipped: 500)
  controller.yaw.kp: [300.0, 100.0]                    # N m/rad (shipped: 1000, the paper's)
  scenario.stepping.step_width: [[0.10, 0.40], [0.10, 0.55]]  # m (shipped: [0.10, 0.40])
  scenario.stepping.lateral_gain: [0.8, 0.5]           # 1 (shipped: 0.8)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
