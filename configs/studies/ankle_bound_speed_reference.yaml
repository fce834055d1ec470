# Study: held out, ankle_bound_speed_search_swc's winner (as ankle_bound_phase_speed_walking) at speed_reference's 12
# references, unpushed and pushed. Its rule, and the ship rule, are in ankle_bound_speed_search_swc.yaml.
# Run:  repro sweep configs/studies/ankle_bound_speed_reference.yaml --workers 2
name: ankle_bound_speed_reference
description: "Fig. 12 walking (SWC) with every stance ankle within its sole's room and the ankles' damper fed forward: the speed walked at speed_reference's 12 references, unpushed and pushed (held out)"
base: configs/speed_walking.yaml
set:
  sim.loop: compiled
  controller.ankle_bound.enabled: true
  controller.ankle_bound.damper: 20.0
  controller.damping.ankle_model: 20.0
  controller.damping.ankle_feedforward: all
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
