# Study (issue 20; docs/evaluation.md): push_offsets on push_walking_stepping (Fig. 11 with the stepping layer):
# Fig. 11's whole five-push schedule shifted by the same 16 offsets (0-0.525 s, 35 ms apart). Pass rule, fixed before
# the runs and the same as push_offsets's: a schedule is survived when the run walks to the end (status ok at 19 s);
# the count "survived k/16" is the result (issue 20: >= 14/16). Held out: the config's numbers were chosen on unpushed
# runs and single 800-1200 N pushes at 3.0-3.18 s (docs/walking.md, "The stepping layer"), none of these cells.
# Run:  repro sweep configs/studies/push_offsets_stepping.yaml --workers 1
name: push_offsets_stepping
description: "Fig. 11 walking: the five-push schedule survived to the end, shifted by 16 offsets over one stride (stepping layer)"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled                          # the same laws in numba (corner springs), ~1.6 x real time
grid:
  scenario.pushes.*.start+: [0.000, 0.035, 0.070, 0.105, 0.140, 0.175, 0.210, 0.245,
                             0.280, 0.315, 0.350, 0.385, 0.420, 0.455, 0.490, 0.525]  # s, added to every push's start
metric: survived                               # 1 when the run finished (19 s) without a fall
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
figure: figures/studies/push_offsets_stepping.png
