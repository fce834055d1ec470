# Study (issue 24, docs/robustness.md): squat (paper's controller, Python loop) vs an unmodelled HAT payload, 2 N m actuator noise per seed.
# Run:  repro sweep configs/studies/robustness_squat_payload.yaml --workers 2   (make robustness runs them all)
name: robustness_squat_payload
description: squat (paper's controller, Python loop) vs an unmodelled HAT payload, 2 N m actuator noise per seed
base: configs/squat.yaml
set:
  duration: 2.5
  sim.loop: python
  perturb.torque_noise: 2.0
grid:
  perturb.payload:
  - 0.0
  - 10.0
  - 20.0
seeds: 20
metric: survived
x: perturb.payload
figure: figures/studies/robustness_squat_payload.png
labels:
  perturb.payload: unmodelled HAT payload (perturb.payload) [kg]
  survived: survival rate over 20 seeds
