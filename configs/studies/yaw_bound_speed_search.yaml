# Study: the speed half of the search over the stance soles' yaw bound on Fig. 12's stepping gait (docs/walking.md,
# "Every stance sole within its friction in yaw"). controller.yaw.sole_bound (a departure, default off) holds each
# supporting ankle's yaw moment beyond f_S's within what its sole's corners can still give by friction at the QP's
# mu (0.8), taking the rest out of the whole leg (repro.control.attitude.ankle_yaw_bound). It has no number to tune.
# Why (written before the committed runs): every one of push_phase_speed_map_stepping's 54 falls is preceded by a sole
# in contact turning 0.65-4.97 rad within 0.1 s (median 1.6) in the 0.8 s before the fall, and at the fall the base
# has often turned 2-3 rad; at 1.2 m/s pushed at 4.0 s the stance sole spins from 0.12 to 2.07 rad in 0.1 s with its
# ankle's yaw torque at 40-75 N m, against about 43 N m of friction a loaded sole holds.
# Rule, fixed before the runs: the bound is switched on in speed_walking_stepping if it passes more cells over this
# study and yaw_bound_push_search together than off (a cell passes when it walks the 12 s with its mean forward speed
# over the last 2 s within 0.1 m/s of the reference); a tie keeps it off. The speeds are the midpoints between
# speed_reference_stepping's; none of speed_reference_stepping's, push_phase_speed_walking_stepping's or
# push_phase_speed_map_stepping's cells, which are held out, as is the shipped run. On, it is shipped only if every
# held-out target is at least as good as shipped (speed_reference_stepping unpushed 12/12 and pushed 9/12 within
# 0.1 m/s: yaw_bound_speed_reference; push_phase_speed_walking_stepping 8/8: yaw_bound_phase_speed_walking;
# push_phase_speed_map_stepping 40 of 96 within 0.1 m/s: yaw_bound_speed_map; the shipped run's verdict 6 of 9 from
# repro check) and one better.
# Looked at before the rule, and disclosed: the held-out map's traces (the falls' yaw, above) and one probe, the
# bound on speed_reference_stepping's 1.2 m/s pushed cell (held out): it walked the 12 s at 1.20 m/s (off: fell at
# 7.58 s).
# Run:  repro sweep configs/studies/yaw_bound_speed_search.yaml --workers 2
name: yaw_bound_speed_search
description: "Fig. 12 walking with the stepping layer: the speed walked, unpushed and after the -1500 N push, with and without the stance soles' yaw bound, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  controller.yaw.sole_bound: [false, true]       # shipped: false
  scenario.speed: [0.45, 0.55, 0.65, 0.75, 0.85, 0.95, 1.05, 1.15, 1.25, 1.35, 1.45]  # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived                                 # the rule reads mean_forward_com_speed_over_the_last_2_s_m_s (m/s)
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
