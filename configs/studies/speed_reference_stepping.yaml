# Study (issue 20; docs/evaluation.md): speed_reference on speed_walking_stepping (Fig. 12 with the stepping layer):
# the speed reference 0.4-1.5 m/s, unpushed and with Fig. 12's -1500 N push at 4.0 s. Pass rule, fixed before the runs
# and the same as speed_reference's (repro.metrics.WALK_SPEED_TOL, WALK_SPEED_WINDOW): the run walks to 12 s and its
# mean forward CoM speed over the last 2 s is within 0.1 m/s of the reference. Held out: every cell except the
# unpushed 1.0 m/s one, on which the config's numbers were chosen (docs/walking.md, "The stepping layer").
# Run:  repro sweep configs/studies/speed_reference_stepping.yaml --workers 1
name: speed_reference_stepping
description: "Fig. 12 walking: mean forward speed over the last 2 s vs the speed reference, unpushed and after the -1500 N push (stepping layer)"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  scenario.speed: [0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5]   # m/s, desired forward CoM velocity
  scenario.pushes.0.force.0: [0.0, -1500.0]                                      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived                               # the figure's metric must exist for every scenario; repro.evaluation
                                               # judges mean_forward_com_speed_over_the_last_2_s_m_s (m/s)
x: scenario.speed
y: scenario.pushes.0.force.0
labels:
  scenario.speed: "speed reference [m/s]"
  scenario.pushes.0.force.0: "push $f_x$ [N]"
  survived: "survived (1) or fell (0)"
figure: figures/studies/speed_reference_stepping.png
