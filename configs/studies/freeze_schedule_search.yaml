# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped since speed_keeping_schedule_search) vs the
# phase of the step from which its landing point and time are frozen (scenario.stepping.freeze_phase, shipped 0.6).
# Why (written before the committed runs): in the falls after push 1 on the tuning offsets the push comes late in a
# step; the landing point, frozen ahead of the stance sole, is then out of the leg's reach from the CoM the push drives
# backwards (offset 0.1225: the swing knee straight at its limit, the sole 2-3 cm above the ground for 0.45 s, the
# landing point 0.33 m ahead of the CoM), so the step never lands and the robot falls backwards over the stance heel.
# Looked at before the rule, and disclosed: this grid was run once on these offsets while looking at that fall (an
# exploration; the runs are deterministic, so this file's results are those numbers).
# Rule: the freeze_phase whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16
# offsets (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a
# push counts when the run goes on 1 s past its end) summed over the offsets, then the value nearer the shipped 0.6.
# The winner is shipped in push_walking_stepping only if every held-out target (push_offsets_stepping's 16 offsets with
# the winner: whole schedules survived; the shipped run's verdict from repro check) is at least as good as shipped
# (2/16; 4 of 7) and one better.
# Run:  repro sweep configs/studies/freeze_schedule_search.yaml --workers 2
name: freeze_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs the step phase from which the landing point and time are frozen, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  controller.pelvis.kd: 100.0                  # push_walking_stepping before pelvis_hold_schedule_search (the gait this study was run on)
  scenario.stepping.unfreeze_distance: 0.0  # push_walking_stepping before unfreeze_schedule_search (the gait this study was run on)
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  scenario.stepping.freeze_phase: [0.6, 0.7, 0.75, 0.8, 0.85, 0.9, 1.0]  # 1 (shipped: 0.6; 1.0: never frozen)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
