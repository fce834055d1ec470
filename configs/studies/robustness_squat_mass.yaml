# Study (issue 24, docs/robustness.md): squat (paper's controller, Python loop) vs the controller's total-mass error, 5 % per-link mass error drawn per seed.
# Run:  repro sweep configs/studies/robustness_squat_mass.yaml --workers 2   (make robustness runs them all)
name: robustness_squat_mass
description: squat (paper's controller, Python loop) vs the controller's total-mass error, 5 % per-link mass error drawn per seed
base: configs/squat.yaml
set:
  duration: 2.5
  sim.loop: python
  perturb.torque_noise: 2.0
  perturb.link_mass_std: 0.05
grid:
  perturb.mass_scale:
  - 0.8
  - 1.0
  - 1.2
seeds: 20
metric: survived
x: perturb.mass_scale
figure: figures/studies/robustness_squat_mass.png
labels:
  perturb.mass_scale: controller's mass estimate / true mass (perturb.mass_scale) [1]
  survived: survival rate over 20 seeds
