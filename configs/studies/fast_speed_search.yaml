# Study: the unpushed half of fast_push_search (the fast gait's step time and swing bound on speed_walking_stepping at
# 1.15-1.45 m/s); the rule, the candidates and the held-out check are in configs/studies/fast_push_search.yaml.
# Run:  repro sweep configs/studies/fast_speed_search.yaml --workers 2
name: fast_speed_search
description: "Fig. 12 walking with the stepping layer at 1.15-1.45 m/s, unpushed: the speed walked vs the fast gait's step time and swing bound, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.pushes.0.force: [0.0, 0.0, 0.0]   # unpushed
grid:
  scenario.stepping.fast_step_time: [0.3, 0.25, 0.2]             # s (shipped: 0.25)
  scenario.stepping.fast_max_swing_force: [350.0, 500.0, 700.0]  # N (shipped: 350)
  scenario.speed: [1.15, 1.25, 1.35, 1.45]                       # m/s
metric: survived                                 # the rule reads mean_forward_com_speed_over_the_last_2_s_m_s (m/s)
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
