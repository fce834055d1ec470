# Study: the unpushed half of the search over the floating forces' moment compensation and the swing-sole attitude
# gain of the stepping gait (docs/walking.md, "The swing's moment and the swing sole's attitude"). The rule was fixed
# before the runs: the candidate with the most passes over this study (a cell passes when it walks 12 s with its
# mean forward speed over the last 2 s within 0.1 m/s of the reference) and moment_push_search (a cell passes when
# it walks 12 s); ties by fewer knobs changed from speed_walking_stepping (compensate_moment false, attitude_kp 50),
# then the smaller attitude gain. The cells are stepping_speed_search's and stepping_push_search's, none of
# speed_reference_stepping's or push_phase_speed_walking_stepping's, which are held out, as is the shipped run.
# Before the rule was written two of these cells had been run (1.05 and 1.25 m/s, attitude_kp 50-2000 with and
# without the compensation), and the shipped speed_walking (SWC) once with the compensation.
# Run:  repro sweep configs/studies/moment_speed_search.yaml --workers 2
name: moment_speed_search
description: "Fig. 12 walking with the stepping layer, unpushed: the speed walked vs the swing's moment compensation and the swing-sole attitude gain, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.pushes.0.force: [0.0, 0.0, 0.0]   # unpushed
grid:
  controller.swing.compensate_moment: [false, true]        # shipped: false (eq. 15 as printed: the force only)
  controller.swing.attitude_kp: [50.0, 250.0, 500.0, 1000.0]  # N m/rad (shipped: 50)
  scenario.speed: [1.05, 1.15, 1.25, 1.35, 1.45]          # m/s
metric: survived                          # the figure's metric must exist for every scenario; the rule above reads
                                          # mean_forward_com_speed_over_the_last_2_s_m_s (m/s)
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
