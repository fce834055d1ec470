# Study (issue 24, docs/robustness.md): reach (paper's controller, compiled loop) survival vs ground friction, 2 N m actuator noise per seed.
# Run:  repro sweep configs/studies/robustness_reach_friction.yaml --workers 2   (make robustness runs them all)
name: robustness_reach_friction
description: reach (paper's controller, compiled loop) survival vs ground friction, 2 N m actuator noise per seed
base: configs/reach.yaml
set:
  duration: 4.0
  perturb.torque_noise: 2.0
grid:
  sim.contact.friction:
  - 1.0
  - 0.5
  - 0.3
seeds: 20
metric: survived
x: sim.contact.friction
figure: figures/studies/robustness_reach_friction.png
labels:
  sim.contact.friction: ground friction coefficient (sim.contact.friction) [1]
  survived: survival rate over 20 seeds
