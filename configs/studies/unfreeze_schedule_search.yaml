# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) vs re-planning a frozen landing point once a
# push has moved the placement's point far from it (scenario.stepping.unfreeze_distance, a departure; 0: off, shipped).
# Why (written before the committed runs): in the tuning runs that fall after push 1 the push comes late in a step. At
# offset 0.1225 s it comes at 0.6 of the step, where the landing point and time freeze (freeze_phase); the frozen point
# then lies 0.33 m ahead of the CoM the push drives backwards, the swing knee straightens, the sole never lands and the
# robot falls (docs/walking.md, "Keeping the speed a push gives"). A later freeze takes push 1 at every tuning offset but
# changes every step of the gait (freeze_schedule_search: held out, the shipped run then falls after push 2); this
# re-plans only after such a push and leaves the unpushed gait bit for bit as it is.
# Looked at before the rule, and disclosed: 0.1, 0.2 and 0.3 m at offset 0.1225 s alone (all three take push 1 there and
# fall 1.1-1.3 s after push 2); and a first form that re-planned when the frozen point lay beyond a reach from the CoM
# (0.25, 0.30, 0.35 m at the same offset: it re-planned too late, all fell at 4.75 s; removed).
# Rule: the unfreeze_distance whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16
# offsets (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a
# push counts when the run goes on 1 s past its end) summed over the offsets, then the larger distance (0: off counts as
# the largest). The winner is shipped in push_walking_stepping only if every held-out target (push_offsets_stepping's 16
# offsets with the winner: whole schedules survived; the shipped run's verdict from repro check) is at least as good as
# shipped (2/16; 4 of 7) and one better.
# Run:  repro sweep configs/studies/unfreeze_schedule_search.yaml --workers 2
name: unfreeze_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs re-planning a frozen landing point once the placement's point has moved this far from it, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  controller.pelvis.kd: 100.0                  # push_walking_stepping before pelvis_hold_schedule_search (the gait this study was run on)
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  scenario.stepping.unfreeze_distance: [0.0, 0.1, 0.2, 0.3]  # m (shipped: 0, off)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
