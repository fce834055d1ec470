# Study: push_walking (Fig. 11, SWC) with every supporting ankle within its sole's room (controller.ankle_bound, counting
# the passive damper: damper 20) and the ankles' damper fed forward on every sole (controller.damping.ankle_model 20,
# ankle_feedforward: all), the candidates of ankle_bound_schedule_search at the shipped yaw gain. Why (written before the
# runs): the same as in that file; on the SWC gait neither part has been run with the other. Nothing of it was run on
# push_walking before this rule.
# Rule, fixed before the runs: the candidate whose gait survives the whole five-push schedule (walks to 19 s) at the
# most of these 16 offsets (none of push_offsets's, which is held out, as is the shipped run); ties by the pushes
# survived (a push counts when the run goes on 1 s past its end) summed over the offsets, then fewer knobs changed from
# push_walking (the bound off, ankle_model 0). The winner, if not the shipped config, is shipped in push_walking only if
# every held-out target (push_offsets with the winner, the shipped run's verdict) is at least as good and one better.
# Run:  repro sweep configs/studies/ankle_bound_schedule_search_swc.yaml --workers 2
name: ankle_bound_schedule_search_swc
description: "Fig. 11 walking (SWC): the five-push schedule vs every stance ankle within its sole's room and the ankles' damper fed forward, at schedule offsets the evaluation does not use"
base: configs/push_walking.yaml
set:
  sim.loop: compiled
  controller.ankle_bound.damper: 20.0                  # N m s/rad, = sim.ankle_damping (used with the bound on)
  controller.damping.ankle_feedforward: all            # used with ankle_model > 0
grid:
  controller.ankle_bound.enabled: [false, true]        # shipped: false
  controller.damping.ankle_model: [0.0, 20.0]          # N m s/rad (shipped: 0)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
