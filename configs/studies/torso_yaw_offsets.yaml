# Study: held out, torso_yaw_schedule_search_swc's winner (eq. 24's yaw held to the pelvis's; 0 schedules and 7 pushes on
# the search's offsets against the shipped 0 and 6) on push_offsets' 16 offsets. Its rule, and the ship rule, are in
# that file.
# Run:  repro sweep configs/studies/torso_yaw_offsets.yaml --workers 2
name: torso_yaw_offsets
description: "Fig. 11 walking (SWC) with eq. 24's yaw held to the pelvis: the five-push schedule over push_offsets' 16 offsets (held out)"
base: configs/push_walking.yaml
set:
  sim.loop: compiled
  controller.attitude.yaw: pelvis
grid:
  scenario.pushes.*.start+: [0.000, 0.035, 0.070, 0.105, 0.140, 0.175, 0.210, 0.245,
                             0.280, 0.315, 0.350, 0.385, 0.420, 0.455, 0.490, 0.525]  # s, added to every push's start
metric: survived                               # 1 when the run finished (19 s) without a fall
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
