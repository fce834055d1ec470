# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) vs a bound on the speed the speed memory
# keeps (scenario.stepping.max_kept_speed, a departure; null: off, shipped).
# Why (written before the committed runs): on push_offsets_stepping's 16 offsets 10 of the 13 schedules that fall do so
# 0.64-1.41 s after push 2 (1500 N from behind). With speed_memory 1.0 the kept speed is each step's mean speed, so
# after push 2 the placement keeps the 1.6-2.3 m/s the push gives. The shipped run at offset 0.035 s (looked at before
# the rule, and disclosed: a held-out offset, the shipped gait, no candidate run there) walks on at 1.7-1.9 m/s with
# the swing force at its 700 N bound, the torso pitched 0.5-0.6 rad forward at its joint limit and both hips at theirs,
# and falls 1.2 s after the push. Fig. 12's stepping gait walks up to about 1.4 m/s. Bounded, the kept speed after
# the push is one the gait walks, and the placement steps to slow it down to that.
# Also looked at before the rule, on these 16 tuning offsets, and disclosed: torso_counter 0, 0.5 and 1.0 (shipped):
# 0/20, 1/29 and 3/37 (schedules/pushes); the shipped value stays.
# Rule: the max_kept_speed whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16
# offsets (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a
# push counts when the run goes on 1 s past its end) summed over the offsets, then the larger bound (null: off counts
# as the largest). The winner is shipped in push_walking_stepping only if every held-out target (push_offsets_stepping's
# 16 offsets with the winner: whole schedules survived, pushes survived; the shipped run's verdict from repro check) is
# at least as good as shipped (3/16, 34 pushes; 4 of 7) and one better.
# Run:  repro sweep configs/studies/kept_speed_schedule_search.yaml --workers 2
name: kept_speed_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs a bound on the speed the speed memory keeps, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  controller.pelvis.kd: 100.0                  # push_walking_stepping before pelvis_hold_schedule_search (the gait this study was run on)
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  scenario.stepping.max_kept_speed: [null, 0.6, 0.8, 1.0, 1.2, 1.5]  # m/s (shipped: null, off)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
