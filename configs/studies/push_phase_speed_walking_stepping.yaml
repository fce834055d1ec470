# Study (issue 20; docs/evaluation.md): push_phase_speed_walking on speed_walking_stepping (Fig. 12 with the stepping
# layer): Fig. 12's -1500 N, 0.1 s push started at 8 instants 4.00-4.28 s, 40 ms apart. Pass rule, fixed before the
# runs and the same as push_phase_speed_walking's: the push survived (status ok at 12 s) at >= 7 of the 8 instants.
# Held out: the config's numbers were chosen on the unpushed run at 1 m/s only (docs/walking.md, "The stepping layer").
# Run:  repro sweep configs/studies/push_phase_speed_walking_stepping.yaml --workers 1
name: push_phase_speed_walking_stepping
description: "Fig. 12 walking: survival after the -1500 N, 0.1 s push vs its start time (stepping layer)"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled                          # the same laws in numba (corner springs), ~1.6 x real time
grid:
  scenario.pushes.0.start: [4.00, 4.04, 4.08, 4.12, 4.16, 4.20, 4.24, 4.28]   # s (paper: 4.0 s)
metric: survived                               # 1 when the run finished without a fall
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
figure: figures/studies/push_phase_speed_walking_stepping.png
