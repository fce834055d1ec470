# Study: the joint-PD baseline (repro.control.custom:JointPD, a stiff position-controlled robot,
# not the paper's controller) standing on both feet under one 0.1 s push on the pelvis, on the
# same grid as the both-feet half of distribution_push (the paper's controller), extended to
# 600 N. Comparison and reading: docs/controllers.md.
# Run:  repro sweep configs/studies/jointpd_push.yaml --workers 2
#       repro plot-sweep runs/studies/jointpd_push --out figures/studies/jointpd_push.png
name: jointpd_push
description: "joint-PD baseline (not the paper's controller): survival of a 0.1 s pelvis push standing on both feet vs force and direction"
base: configs/stand_push.yaml
controller: repro.control.custom:JointPD
set:
  duration: 4.5                   # s: 2.5 s standing, the push, 1.9 s after (as distribution_push)
  scenario.push_start: 2.5        # s
  scenario.push_duration: 0.1     # s (Fig. 11)
  scenario.support: both
grid:
  scenario.push_force: [50, 100, 150, 200, 250, 300, 350, 400, 500, 600]   # N
  scenario.push_direction: [0, 45, 90, 135, 180, 225, 270, 315]           # deg, 0 = towards +x, 90 = towards +y (left)
metric: survived
x: scenario.push_direction
y: scenario.push_force
figure: figures/studies/jointpd_push.png
labels:
  scenario.push_direction: "push direction [deg] (0 = towards +x)"
  scenario.push_force: "push force [N]"
  survived: "survived (1) or fell (0)"
