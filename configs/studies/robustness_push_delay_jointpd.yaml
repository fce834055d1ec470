# Study (issue 24, docs/robustness.md): stand_push, 20 N s pelvis push, joint-PD baseline (not the paper's controller), survival vs control delay and push direction.
# Run:  repro sweep configs/studies/robustness_push_delay_jointpd.yaml --workers 2   (make robustness runs them all)
name: robustness_push_delay_jointpd
description: stand_push, 20 N s pelvis push, joint-PD baseline (not the paper's controller), survival vs control delay and push direction
base: configs/stand_push.yaml
controller: repro.control.custom:JointPD
set:
  duration: 2.5
  scenario.support: both
  scenario.push_force: 200.0
  scenario.push_start: 1.0
  scenario.push_duration: 0.1
  perturb.torque_noise: 2.0
grid:
  scenario.push_direction:
  - 0.0
  - 90.0
  perturb.delay:
  - 0.0
  - 0.002
  - 0.005
seeds: 20
metric: survived
x: perturb.delay
y: scenario.push_direction
figure: figures/studies/robustness_push_delay_jointpd.png
labels:
  perturb.delay: control delay (perturb.delay) [s]
  scenario.push_direction: push direction [deg] (0 = towards +x)
  survived: survival rate over 20 seeds
