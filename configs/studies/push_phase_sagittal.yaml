# Study: survival of the externally driven walking (Fig. 11) after one 0.1 s push from the front
# or the back, against the push's magnitude and the moment it starts within a step (the gait is
# neutrally stable and chaotic, so a single push time says little: docs/walking.md). Eight start
# times 40 ms apart cover one step (0.29 s) of the unpushed gait.
# Run:  repro sweep configs/studies/push_phase_sagittal.yaml --workers 2
#       repro plot-sweep runs/studies/push_phase_sagittal --out figures/studies/push_phase_sagittal.png
name: push_phase_sagittal
description: "Fig. 11 walking: survival after one 0.1 s push from the front (-x) or the back (+x) vs its force and start time"
base: configs/push_walking.yaml
set:
  duration: 8.0                               # s: the push at 4.00-4.28 s (the first push of Fig. 11; the start-up steps are over), then >= 3.6 s
  scenario.pushes:                            # one push; its force and start are set by the grid
    - {start: 4.0, duration: 0.1, force: [0.0, 0.0, 0.0]}   # s, s, N (paper: 0.1 s pushes)
grid:
  scenario.pushes.0.force.0: [-1500, -1000, -800, -600, -400, -200, 200, 400, 600, 800, 1000, 1500]  # N, f_x (-: from the front)
  scenario.pushes.0.start: [4.00, 4.04, 4.08, 4.12, 4.16, 4.20, 4.24, 4.28]                          # s
metric: survived                               # 1 when the run finished without a fall
x: scenario.pushes.0.force.0
y: scenario.pushes.0.start
labels:
  scenario.pushes.0.force.0: "push $f_x$ [N]"
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
figure: figures/studies/push_phase_sagittal.png
