# Study: the stepping gait's speed rate bound below fast_above (scenario.stepping.speed_rate) at the slower speeds, on
# speed_walking_stepping (docs/walking.md, "The speed rate bound"). Why (written before the runs): after Fig. 12's push
# the gait asked for 0.4-0.6 m/s falls (speed_reference_stepping, 5.9-6.1 s); at 0.5 m/s it walks backwards at about
# -1 m/s for a second while its stance soles spin in yaw (0.1 to 0.96 rad in 0.18 s), since each step may ask for at most
# 0.5 m/s^2 x 0.3 s = 0.15 m/s more than the last step walked. The bound (0.5 m/s^2) was chosen at 1 m/s only
# (speed_rate_search). Rule, fixed before the runs: the rate with the most passes over these 24 cells (unpushed and
# pushed; a cell passes when it walks 12 s with its mean forward speed over the last 2 s within 0.1 m/s of the
# reference); ties by the shipped value (0.5 m/s^2), then the smaller rate. None of the speeds is an evaluation
# study's (speed_reference_stepping: 0.4-1.5 m/s in steps of 0.1). The winner, if not the shipped value, is shipped only
# if every held-out target (push_phase_speed_walking_stepping, speed_reference_stepping unpushed and pushed, the shipped
# run) is at least as good and one better.
# Run:  repro sweep configs/studies/speed_rate_slow_search.yaml --workers 2
name: speed_rate_slow_search
description: "Fig. 12 walking with the stepping layer below 1 m/s: the speed walked, unpushed and after the -1500 N push, vs the speed rate bound, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  scenario.stepping.speed_rate: [0.5, 1.0, 2.0]                  # m/s^2 (shipped: 0.5)
  scenario.speed: [0.45, 0.55, 0.65, 0.75]                       # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]                      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
