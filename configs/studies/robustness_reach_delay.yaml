# Study (issue 24, docs/robustness.md): reach (paper's controller, compiled loop) survival vs control delay, 2 N m actuator noise per seed.
# Run:  repro sweep configs/studies/robustness_reach_delay.yaml --workers 2   (make robustness runs them all)
name: robustness_reach_delay
description: reach (paper's controller, compiled loop) survival vs control delay, 2 N m actuator noise per seed
base: configs/reach.yaml
set:
  duration: 4.0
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
figure: figures/studies/robustness_reach_delay.png
labels:
  perturb.delay: control delay (perturb.delay) [s]
  survived: survival rate over 20 seeds
