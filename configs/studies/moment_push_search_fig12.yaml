# Study: Fig. 12's push alone, for the swing's moment compensation and the swing-sole attitude gain on
# speed_walking_stepping (docs/walking.md, "The swing's moment and the swing sole's attitude"). Written after
# moment_speed_search/moment_push_search (whose rule counted the speed cells too and kept the shipped config at a tie),
# on 16 new start instants that no study uses. Rule, fixed before the runs: the candidate that survives Fig. 12's
# -1500 N, 0.1 s push (walks to 12 s) at the most of these 16 instants; ties by fewer knobs changed from
# speed_walking_stepping (compensate_moment false, attitude_kp 50), then the smaller attitude gain. The winner, if not
# the shipped config, is checked on the held-out studies (push_phase_speed_walking_stepping, speed_reference_stepping
# unpushed and pushed, the shipped run) and shipped only if every target there is at least as good and one better.
# Run:  repro sweep configs/studies/moment_push_search_fig12.yaml --workers 2
name: moment_push_search_fig12
description: "Fig. 12 walking with the stepping layer: survival after the -1500 N push vs the swing's moment compensation and the swing-sole attitude gain, on 16 new push instants"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  controller.swing.compensate_moment: [false, true]     # shipped: false
  controller.swing.attitude_kp: [50.0, 250.0, 500.0]    # N m/rad (shipped: 50)
  scenario.pushes.0.start: [4.015, 4.03, 4.035, 4.055, 4.07, 4.075, 4.095, 4.11, 4.115, 4.135, 4.15, 4.155, 4.19, 4.23, 4.27, 4.31]  # s
metric: survived
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
