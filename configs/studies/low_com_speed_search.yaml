# Study: the speed half of a search over the lower CoM with the short lift on Fig. 12's stepping gait. Why (written
# before the runs): on Fig. 11's stepping gait the CoM height 0.67 m with the 0.01 s lift took the push from behind
# at 125 of 128 offsets against 88 (rescreen_schedule_search, rescreen_offsets_stepping; docs/walking.md, "The near
# misses at 56 offsets"), and Fig. 12's stepping gait has the same CoM height (0.6909 m) and lift (0.03 s).
# Rule, fixed before the runs: the two are set together in speed_walking_stepping if they pass more cells over this
# study and low_com_push_search together than the shipped values (a cell passes when it walks the 12 s with its mean
# forward speed over the last 2 s within 0.1 m/s of the reference; `repro tally low_com_speed_search
# low_com_push_search`); a tie keeps the shipped values. The cells are yaw_bound_speed_search's and
# yaw_bound_push_search's, none an evaluation study's. Set, they are shipped only if every held-out target is at least
# as good as shipped (speed_reference_stepping unpushed 12/12 and pushed 9/12 within 0.1 m/s;
# push_phase_speed_walking_stepping 8/8; push_phase_speed_map_stepping 40 of 96 within 0.1 m/s; the shipped run's
# verdict 6 of 9 from repro check) and one better. No run of these values on this gait was made before this rule.
# Run:  repro sweep configs/studies/low_com_speed_search.yaml --workers 2
name: low_com_speed_search
description: "Fig. 12 walking with the stepping layer: the speed walked, unpushed and after the -1500 N push, with the CoM height 0.67 m and the 0.01 s lift or as shipped, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
candidates:
  shipped: {}
  low_com_short_lift: {scenario.com_height: 0.67, scenario.stepping.lift_time: 0.01}  # m, s (shipped: 0.6909, 0.03)
grid:
  scenario.speed: [0.45, 0.55, 0.65, 0.75, 0.85, 0.95, 1.05, 1.15, 1.25, 1.35, 1.45]  # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
