# Study (issue 24, docs/robustness.md): push walking (Fig. 11's gait, compiled loop, first 3 s: start-up steps, before the first push) vs corner stiffness, 2 N m actuator noise per seed.
# Run:  repro sweep configs/studies/robustness_walking_stiffness.yaml --workers 2   (make robustness runs them all)
name: robustness_walking_stiffness
description: 'push walking (Fig. 11''s gait, compiled loop, first 3 s: start-up steps, before the first push) vs corner stiffness, 2 N m actuator noise per seed'
base: configs/push_walking.yaml
set:
  duration: 3.0
  sim.loop: compiled
  perturb.torque_noise: 2.0
grid:
  sim.contact.stiffness:
  - 10000.0
  - 100000.0
  - 1000000.0
seeds: 20
metric: survived
x: sim.contact.stiffness
figure: figures/studies/robustness_walking_stiffness.png
labels:
  sim.contact.stiffness: corner stiffness (sim.contact.stiffness) [N/m]
  survived: survival rate over 20 seeds
