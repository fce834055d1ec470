# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) vs the shortest step (min_step_time, the
# floor under a step that a push ends sooner). Why (written before the committed runs): after push 3 (1000 N towards
# -y, the right sole in stance) the right sole steps out 0.28 s after the push's start, the DCM 0.08 m beyond where it
# lands, and every 0.1 s of delay grows the DCM's offset 1.46 times (omega 3.8 1/s; docs/walking.md, "How push 3 ends a
# schedule"); a step ended sooner after a push lands sooner. The nominal step time was searched (step_time_schedule_search:
# faster nominal steps did worse), and the floor on Fig. 12's gait (min_step_speed_search, min_step_push_search: 0.15 s
# kept against 0.2 and 0.25), but not a lower floor on Fig. 11's.
# Looked at before the rule: nothing with these values.
# Rule: the value whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16 offsets
# (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a push
# counts when the run goes on 1 s past its end) summed over the offsets, then the shipped value, then the longer step.
# The winner, if not the shipped value, is shipped only if every held-out target (push_offsets_stepping's 16 offsets
# with the winner: whole schedules survived, pushes survived; the shipped run's verdict from repro check) is at least
# as good as shipped (5/16, 45 pushes; 4 of 7) and one better.
# Run:  repro sweep configs/studies/min_step_schedule_search.yaml --workers 2
name: min_step_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs the shortest step, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  scenario.stepping.min_step_time: [0.15, 0.125, 0.1, 0.075]   # s (shipped: 0.15)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
