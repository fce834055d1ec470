# Study: speed_walking_stepping with eq. 24's yaw held to the pelvis's (controller.attitude.yaw: pelvis, a departure from the
# shipped reading) or to the world's (shipped).
# Why (written before the runs): after Fig. 11's first push the base yaws beyond 0.5 rad about 0.4 s after the push in
# every run measured (docs/walking.md, "Every stance ankle within its sole"). Eq. 24 as shipped holds the HAT at world
# yaw zero, so the push's yaw impulse turns only the pelvis and legs: on push_walking_stepping the base turns 1.30 rad
# in 4.0-4.6 s and the torso yaw joint reaches its 1.0 rad limit. The paper calls eq. 24 a local feedback on the torso
# angles; read so in yaw (controller.attitude.yaw: pelvis) the HAT turns with the pelvis and the whole robot's yaw
# inertia takes the impulse: 0.40 rad (tests/test_attitude.py). Also run before this rule, on push_walking_stepping at
# the Fig. 11 search's first offset (0.0175 s), disclosed: the shipped gait fell at 5.01 s with it (5.52 s without), the
# ankle bound's winner at 7.64 s (7.66 s).
# Nothing of it was run on speed_walking_stepping before this rule.
# Rule, fixed before the runs: the candidate with the most passes over this study's 12 cells and
# torso_yaw_push_search's 8 (a speed cell passes when it walks 12 s with its mean forward speed over the last 2 s within
# 0.1 m/s of the reference, a push cell when it walks 12 s); ties by the larger mean share of stance-sole contact time
# lying flat over the 20 runs, then the shipped value (world). None of the cells is an evaluation study's. The winner,
# if pelvis, is shipped in speed_walking_stepping only if every held-out target (push_phase_speed_walking_stepping, speed_reference_stepping unpushed and pushed, the shipped run's verdict) is at least as good
# and one better.
# Run:  repro sweep configs/studies/torso_yaw_speed_search.yaml --workers 2
name: torso_yaw_speed_search
description: "Fig. 12 walking with the stepping layer: the speed walked, unpushed and after the -1500 N push, with eq. 24's yaw held to the world or to the pelvis, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  controller.attitude.yaw: [world, pelvis]                      # shipped: world
  scenario.speed: [0.45, 0.65, 0.85, 1.05, 1.25, 1.45]          # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]                      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
