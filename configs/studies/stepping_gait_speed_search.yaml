# Study: the unpushed half of a search over the stepping gait with the swing's moment compensation on
# (controller.swing.compensate_moment), its swing-sole attitude gain, and the speed loop's gains (bias_gain,
# speed_gain) (docs/walking.md, "The swing's moment and the swing sole's attitude"). Why: with the compensation the
# gait overshoots its speed ramp (0.5 -> 1.05 m/s: 1.33 m/s at 4.7 s) and falls forward; shipped, it oscillates
# 0.8-1.27 m/s with a period of about 4 s (the learnt bias acts as an integrator). Rule, fixed before the runs: the
# candidate with the most passes over this study (a cell passes when it walks 12 s with its mean forward speed over
# the last 2 s within 0.1 m/s of the reference) and stepping_gait_push_search (a cell passes when it walks 12 s);
# it is shipped only if it has more than the shipped config's 13 passes on the same cells (moment_speed_search and
# moment_push_search, compensate_moment false, attitude_kp 50) and then holds the ship rule on the held-out studies
# (push_phase_speed_walking_stepping, speed_reference_stepping, the shipped run: every target at least as good, one
# better); ties by the smaller attitude gain, then the larger bias gain, then the larger speed gain (nearer the
# shipped). The cells are stepping_speed_search's and stepping_push_search's.
# Run:  repro sweep configs/studies/stepping_gait_speed_search.yaml --workers 2
name: stepping_gait_speed_search
description: "Fig. 12 walking with the stepping layer and the swing's moment compensation, unpushed: the speed walked vs the swing-sole attitude gain and the speed loop's gains, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.pushes.0.force: [0.0, 0.0, 0.0]   # unpushed
  controller.swing.compensate_moment: true
grid:
  controller.swing.attitude_kp: [500.0, 1000.0]   # N m/rad (shipped: 50)
  scenario.stepping.bias_gain: [0.0, 0.15, 0.3]   # 1 (shipped: 0.3)
  scenario.stepping.speed_gain: [0.5, 1.0]        # 1 (shipped: 1.0)
  scenario.speed: [1.05, 1.15, 1.25, 1.35, 1.45]  # m/s
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
