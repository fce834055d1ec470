# Study: contact force distribution by eq. 10's pseudo-inverse (the paper) vs the QP with
# unilateral and friction constraints (repro.control.qp, issue 10), standing on both feet and on
# the left foot, one 0.1 s push on the pelvis (Fig. 11's push) of 50-400 N in 8 directions.
# Per cell: survived (no fall within 2 s of the push), and from the trace the fraction of logged
# ticks with commanded pulling corners, with commanded forces outside the contact's Coulomb cone,
# and with a QP fallback. Results and the measured numbers: docs/qp.md.
# Run:  repro sweep configs/studies/distribution_push.yaml --workers 2
#       python -m repro.plots.distribution_push runs/studies/distribution_push
name: distribution_push
description: "largest survived 0.1 s pelvis push per direction, pinv (eq. 10) vs QP, both feet and one foot"
base: configs/stand_push.yaml
set:
  duration: 4.5                   # s: 2.5 s standing (one foot: shift 1.5 s, lift 0.5 s), push, 1.9 s after
  scenario.push_start: 2.5        # s
  scenario.push_duration: 0.1     # s (Fig. 11)
grid:
  controller.distribution: [pinv, qp]
  scenario.support: [both, left]
  scenario.push_force: [50, 100, 150, 200, 250, 300, 350, 400]        # N
  scenario.push_direction: [0, 45, 90, 135, 180, 225, 270, 315]      # deg, 0 = towards +x, 90 = towards +y (left)
metric: survived
x: scenario.push_direction
y: scenario.push_force
figure: figures/studies/distribution_push.png
