# Study (issue 24, docs/robustness.md): squat (paper's controller, Python loop) vs sensor noise on what the controller
# reads: joint angles (std noise_q, drawn every control tick), with 1 mrad of base-orientation noise throughout.
# Run:  repro sweep configs/studies/robustness_squat_noise.yaml --workers 2   (make robustness runs them all)
name: robustness_squat_noise
description: squat (paper's controller, Python loop) vs joint-angle sensor noise (std noise_q, rad, each control tick), with base-orientation noise of 1 mrad
base: configs/squat.yaml
set:
  duration: 2.5
  sim.loop: python
  perturb.torque_noise: 2.0
  perturb.noise_orientation: 0.001
grid:
  perturb.noise_q:
  - 0.0
  - 0.001
  - 0.003
  - 0.01
seeds: 20
metric: survived
x: perturb.noise_q
figure: figures/studies/robustness_squat_noise.png
labels:
  perturb.noise_q: joint-angle noise std (perturb.noise_q) [rad]
  survived: survival rate over 20 seeds
