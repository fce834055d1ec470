# Study: held out, the swing sole turned with the pelvis on speed_walking_stepping at speed_reference_stepping's 12
# references, unpushed and pushed. Its rule, and the ship rule, are in sole_heading_speed_search.yaml (written before
# the runs); run only if that rule switches it on.
# Run:  repro sweep configs/studies/sole_heading_speed_reference.yaml --workers 2
name: sole_heading_speed_reference
description: "Fig. 12 walking: mean forward speed over the last 2 s vs the speed reference, unpushed and after the -1500 N push (stepping layer), the swing sole turned with the pelvis (held out)"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.stepping.sole_heading: pelvis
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
