# Study: the swing ankles' damper fed forward together with the speed loop, on speed_walking_stepping (docs/walking.md,
# "The ankles' passive damper", "The speed loop"). Why (written before the runs): fed forward on the swing ankles
# (controller.damping.ankle_model, ankle_feedforward: swing) the damper no longer drags the swing sole, and the soles
# lie flat 93.8 % of their contact time (80.6 % shipped; issue 20 asks >= 95 %), but the gait crawls at 0.40 m/s asked
# for 1.05 m/s; the speed loop (scenario.stepping.speed_integral) corrects exactly such a shortfall of the gait's speed
# from its placement's aim. Probes before this rule, on cells of this search: at 20 N m s/rad with the loop at 0.2,
# unpushed at 1.05 m/s it walks 1.046 m/s with its soles flat 100 %; pushed at 4.02 s it walks on at 0.956 m/s, flat
# 96.1 %; at 10 N m s/rad, 1.050 m/s flat 94.5 % and a fall at 5.0 s. Disclosure: the held-out studies were run
# before for each part alone (the feed-forward at 20 on the swing ankles: Fig. 12's push 6/8, speed_reference_stepping
# 0/12 and 0/12; the loop at 0.2: 0/8, 9/12, 4/12), never for the two together. Candidates: ankle_model {0 (shipped),
# 10, 20} N m s/rad (on the swing ankles) x speed_integral {0 (shipped), 0.2}. Rule, fixed before the runs: the
# candidate with the most passes over this study's 12 cells and flat_swing_push_search's 8 (a speed cell passes when it
# walks 12 s with its mean forward speed over the last 2 s within 0.1 m/s of the reference, a push cell when it walks
# 12 s); ties by the higher mean share of soles lying flat (tilt < 0.1 rad) over the candidate's passing cells, then the
# shipped candidate. None of the cells is an evaluation study's. The winner, if not the shipped candidate, is shipped
# only if every held-out target (push_phase_speed_walking_stepping, speed_reference_stepping unpushed and pushed, the
# shipped run's verdict and its soles lying flat) is at least as good and one better.
# Run:  repro sweep configs/studies/flat_swing_speed_search.yaml --workers 2
name: flat_swing_speed_search
description: "Fig. 12 walking with the stepping layer: the speed walked, unpushed and after the -1500 N push, vs the swing ankles' damper fed forward and the speed loop, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  controller.damping.ankle_feedforward: swing
grid:
  controller.damping.ankle_model: [0.0, 10.0, 20.0]             # N m s/rad (shipped: 0, off)
  scenario.stepping.speed_integral: [0.0, 0.2]                  # 1 (shipped: 0, off)
  scenario.speed: [0.45, 0.65, 0.85, 1.05, 1.25, 1.45]          # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]                      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
