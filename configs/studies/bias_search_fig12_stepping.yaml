# Study: the stepping gait's learnt bias (scenario.stepping.bias_gain, max_bias) on speed_walking_stepping as shipped
# with the swing's moment compensation (docs/walking.md, "The swing's moment and the swing sole's attitude"). Why
# (written before the runs): of Fig. 12's held-out push instants the two that fall (4.08, 4.16 s) fall late, at 11.2
# and 11.7 s, having sped up to 1.15-1.18 m/s; the bias integrator winds up after the push. Rule, fixed before the runs:
# the candidate that survives Fig. 12's -1500 N, 0.1 s push (walks to 12 s) at the most of these 16 start instants
# (none of any other study's); ties by fewer knobs changed from speed_walking_stepping (bias_gain 0.3, max_bias
# 0.2 m), then the larger bias gain, then the larger bound. The winner, if not the shipped config, is checked on the
# held-out studies (push_phase_speed_walking_stepping, speed_reference_stepping unpushed and pushed, the shipped run)
# and shipped only if every target there is at least as good and one better.
# Run:  repro sweep configs/studies/bias_search_fig12_stepping.yaml --workers 2
name: bias_search_fig12_stepping
description: "Fig. 12 walking with the stepping layer: survival after the -1500 N push vs the learnt bias's gain and bound, on 16 new push instants"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  scenario.stepping.bias_gain: [0.3, 0.2, 0.1]    # 1 (shipped: 0.3)
  scenario.stepping.max_bias: [0.2, 0.1]          # m (shipped: 0.2)
  scenario.pushes.0.start: [4.005, 4.025, 4.045, 4.065, 4.085, 4.105, 4.125, 4.145, 4.165, 4.185, 4.205, 4.225, 4.245, 4.265, 4.285, 4.305]  # s
metric: survived
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
