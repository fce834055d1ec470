# Study: held out, lateral_step_speed_search's winner (lateral_gain 0.5, step_width as shipped: 36 passes, tied with
# step_width [0.10, 0.55] and chosen by fewer fields changed; the shipped config 33) at speed_reference_stepping's 12
# references, unpushed and pushed. Its rule, and the ship rule, are in lateral_step_speed_search.yaml.
# Run:  repro sweep configs/studies/lateral_step_speed_reference.yaml --workers 2
name: lateral_step_speed_reference
description: "Fig. 12 walking with the stepping layer, half the lateral DCM deviation removed per step: the speed walked at speed_reference_stepping's 12 references, unpushed and pushed (held out)"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.stepping.lateral_gain: 0.5
grid:
  scenario.speed: [0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5]   # m/s, desired forward CoM velocity
  scenario.pushes.0.force.0: [0.0, -1500.0]                                      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived                               # repro.evaluation judges mean_forward_com_speed_over_the_last_2_s_m_s (m/s)
x: scenario.speed
y: scenario.pushes.0.force.0
labels:
  scenario.speed: "speed reference [m/s]"
  scenario.pushes.0.force.0: "push $f_x$ [N]"
  survived: "survived (1) or fell (0)"
