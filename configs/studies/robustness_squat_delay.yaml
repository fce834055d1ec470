# Study (issue 24, docs/robustness.md): squat (paper's controller, compiled loop) survival vs control delay, 2 N m actuator noise per seed.
# Run:  repro sweep configs/studies/robustness_squat_delay.yaml --workers 2   (make robustness runs them all)
name: robustness_squat_delay
description: squat (paper's controller, compiled loop) survival vs control delay, 2 N m actuator noise per seed
base: configs/squat.yaml
set:
  duration: 3.0
  perturb.torque_noise: 2.0
grid:
  perturb.delay:
  - 0.0
  - 0.001
  - 0.002
  - 0.003
  - 0.005
seeds: 20
metric: survived
x: perturb.delay
figure: figures/studies/robustness_squat_delay.png
labels:
  perturb.delay: control delay (perturb.delay) [s]
  survived: survival rate over 20 seeds
