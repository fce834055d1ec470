# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) vs holding the swing sole at its clearance
# while it lags its path (scenario.stepping.landing_hold, a departure; 0: off, shipped; landing_hold_time 0.1 s).
# Why (written before the committed runs): in the tuning run at offset 0.0875 s (step_time_schedule_search's shipped
# cell) every step after push 2 touches down 0.30-0.32 m short of the landing point the placement planned (planned
# 1.84, 2.11, 2.24 m; landed 1.54, 1.81, 1.92 m): the swing force sits at its 700 N bound, the sole lags its path, and
# the clearance, which follows the step's clock, brings it down before it gets there. Held up while it lags, the sole
# lands nearer the planned point, a little later. Unpushed the sole follows its path within the hold and the gait is
# the same bits (4 s of push_walking_stepping unpushed, 0.1 m against off).
# Looked at before the rule, and disclosed: 0.05 and 0.1 m at offset 0.0875 s (both fall); a first form that held the
# sole while it lay farther than the distance from the landing point (it held every step; removed); and the earlier
# searches of this session on these offsets (kept_speed_, torso_counter_limit_, step_time_schedule_search).
# Rule: the landing_hold whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16
# offsets (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a
# push counts when the run goes on 1 s past its end) summed over the offsets, then the smaller distance (0: off counts
# as the largest: the least change). The winner is shipped in push_walking_stepping only if every held-out target
# (push_offsets_stepping's 16 offsets with the winner: whole schedules survived, pushes survived; the shipped run's
# verdict from repro check) is at least as good as shipped (3/16, 34 pushes; 4 of 7) and one better.
# Run:  repro sweep configs/studies/landing_hold_schedule_search.yaml --workers 2
name: landing_hold_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs holding a lagging swing sole at its clearance, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  controller.pelvis.kd: 100.0                  # push_walking_stepping before pelvis_hold_schedule_search (the gait this study was run on)
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  scenario.stepping.landing_hold: [0.0, 0.05, 0.1, 0.15, 0.2]  # m (shipped: 0, off)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
