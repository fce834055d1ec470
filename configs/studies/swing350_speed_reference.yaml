# Study: held out, slow_push_search's winner (the swing force bound 350 N instead of 200 N: 32 passes of 40 against
# the shipped 23) on speed_reference_stepping's cells. Its rule, and the ship rule, are in slow_push_search.yaml.
# Run:  repro sweep configs/studies/swing350_speed_reference.yaml --workers 2
name: swing350_speed_reference
description: "Fig. 12 walking: mean forward speed over the last 2 s vs the speed reference, unpushed and after the -1500 N push (stepping layer), the swing bound 350 N (held out)"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.stepping.max_swing_force: 350.0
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
