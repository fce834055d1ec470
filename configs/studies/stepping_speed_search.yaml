# Study: the unpushed half of the search over the stepping gait's yaw gain, swing force bound and speed rate bound
# (docs/walking.md, "The yaw gain, the swing bound and the speed rate"). The rule was fixed before the runs: the
# candidate with the most passes over this study (a cell passes when it walks 12 s with its mean forward speed over
# the last 2 s within 0.1 m/s of the reference) and stepping_push_search (a cell passes when it walks 12 s); ties by
# fewer knobs changed from speed_walking_stepping (yaw kp 1000, 200 N, no speed rate), then the larger yaw gain, then
# the smaller swing force. The speeds are none of speed_reference_stepping's, which is held out, as is
# push_phase_speed_walking_stepping.
# Run:  repro sweep configs/studies/stepping_speed_search.yaml --workers 2
name: stepping_speed_search
description: "Fig. 12 walking with the stepping layer, unpushed: the speed walked vs the yaw gain, the swing force bound and the speed rate bound, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.pushes.0.force: [0.0, 0.0, 0.0]   # unpushed
grid:
  controller.yaw.kp: [1000.0, 300.0, 100.0]               # N m/rad (paper: 1000)
  scenario.stepping.max_swing_force: [200.0, 350.0]       # N (shipped: 200)
  scenario.stepping.speed_rate: [null, 0.5]               # m/s^2 (shipped: null)
  scenario.speed: [1.05, 1.15, 1.25, 1.35, 1.45]          # m/s
metric: survived                          # the figure's metric must exist for every scenario; the rule above reads
                                          # mean_forward_com_speed_over_the_last_2_s_m_s (m/s)
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
