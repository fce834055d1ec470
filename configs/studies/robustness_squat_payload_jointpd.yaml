# Study (issue 24, docs/robustness.md): joint-PD baseline (not the paper's controller) in the squat scenario vs an unmodelled HAT payload, 2 N m actuator noise per seed.
# Run:  repro sweep configs/studies/robustness_squat_payload_jointpd.yaml --workers 2   (make robustness runs them all)
name: robustness_squat_payload_jointpd
description: joint-PD baseline (not the paper's controller) in the squat scenario vs an unmodelled HAT payload, 2 N m actuator noise per seed
base: configs/squat.yaml
controller: repro.control.custom:JointPD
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
figure: figures/studies/robustness_squat_payload_jointpd.png
labels:
  perturb.payload: unmodelled HAT payload (perturb.payload) [kg]
  survived: survival rate over 20 seeds
