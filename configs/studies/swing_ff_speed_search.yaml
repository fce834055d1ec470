# Study: the unpushed half of a search over the swing's feed-forward (scenario.stepping.swing_mass: the planned
# acceleration times a mass, as a shift of eq. 14's target) with the swing's moment compensation on and a stiff
# swing-sole attitude, on speed_walking_stepping (docs/walking.md, "The swing's moment and the swing sole's attitude").
# Why (written before the runs): the swing sole overshoots its landing point by 2-3.5 cm (eq. 14's PD lags the quintic
# and overshoots as it decelerates), which the learnt bias has to make up; the feed-forward cut that error to under
# 1 cm before but its larger swing forces spun the stance sole, and the moment compensation and the stiff sole now
# carry such forces better. Rule, fixed before the runs: the candidate with the most passes over this study (a cell
# passes when it walks 12 s with its mean forward speed over the last 2 s within 0.1 m/s of the reference) and
# swing_ff_push_search (a cell passes when it walks 12 s); it goes on to the held-out studies only with more than the
# shipped config's 13 passes on the same cells (moment_speed_search and moment_push_search, compensate_moment false,
# attitude_kp 50, swing_mass 0), and is shipped only if it then holds the ship rule there
# (push_phase_speed_walking_stepping, speed_reference_stepping, the shipped run: every target at least as good, one
# better); ties by the smaller swing mass, then the smaller attitude gain. The cells are stepping_speed_search's and
# stepping_push_search's.
# Run:  repro sweep configs/studies/swing_ff_speed_search.yaml --workers 2
name: swing_ff_speed_search
description: "Fig. 12 walking with the stepping layer, the swing's moment compensation and the swing's feed-forward, unpushed: the speed walked vs the swing mass and the swing-sole attitude gain, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.pushes.0.force: [0.0, 0.0, 0.0]   # unpushed
  controller.swing.compensate_moment: true
grid:
  controller.swing.attitude_kp: [500.0, 1000.0]   # N m/rad (shipped: 50)
  scenario.stepping.swing_mass: [1.5, 3.0, 6.0]   # kg (shipped: 0, off)
  scenario.speed: [1.05, 1.15, 1.25, 1.35, 1.45]  # m/s
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
