# Study: the other two candidates of pelvis_hold_schedule_search (its rule and reasons are in that file): the pelvis
# hold bounded by what the soles take (controller.pelvis.sole_bound) with the excess given to the pelvis by the torso
# joints, against the HAT (controller.pelvis.excess: torso), at the hold's damping 100 and 250 N m s/rad.
# Run:  repro sweep configs/studies/pelvis_excess_schedule_search.yaml --workers 2
name: pelvis_excess_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule with the pelvis hold within the soles' room and its excess given to the torso joints, vs the hold's damping, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  controller.pelvis.sole_bound: true
  controller.pelvis.excess: torso
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  controller.pelvis.kd: [100.0, 250.0]                                      # N m s/rad (shipped: 100)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
