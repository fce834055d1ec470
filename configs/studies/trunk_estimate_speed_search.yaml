# Study: the stepping layer's DCM law and placement on the trunk's CoM (scenario.stepping.com_estimate: trunk, a
# departure: the CoM of the bodies outside the legs plus its low-passed offset from the CoM, trunk_offset_time 0.5 s;
# repro.control.stepping.TrunkCom) against the CoM (shipped) on speed_walking_stepping (docs/walking.md, "The trunk's
# CoM"). Why (written before the runs): the DCM law reads the swing leg's surge within a step as a DCM error and moves
# the ZMP toward the toe and back, while eq. 15 already has the ground supply the swing's force. Looked at before the
# rule, and disclosed: the shipped run (1 m/s, push at 4.0 s; an evaluation cell of push_phase_speed_walking_stepping):
# walks the 12 s either way, flat 91.2 % against 80.6 %, ZMP 5.66 against 5.58 cm RMS, 0.927 against 1.043 m/s; the
# 1.05 m/s unpushed cell of this study with trunk_offset_time 0.2, 0.5 and 2 s: flat 87.7 / 88.0 / 87.5 % against
# 77.3 %, so the time constant is not searched; push_walking_stepping's shipped run falls at 5.30 s against 5.345 s, so
# Fig. 11's gait is not searched. Rule, fixed before the runs: the candidate with the most passes over this study's 12
# cells and trunk_estimate_push_search's 8 (a speed cell passes when it walks 12 s with its mean forward speed over the
# last 2 s within 0.1 m/s of the reference, a push cell when it walks 12 s); ties by the larger mean share of stance-sole
# contact time lying flat over the 20 runs (issue 20's flat-sole target; the quantity the estimate is for), then the
# shipped value. None of the cells is an evaluation study's. The winner, if not com, is shipped only if every held-out
# target (push_phase_speed_walking_stepping, speed_reference_stepping unpushed and pushed, the shipped run's verdict) is
# at least as good and one better; the held-out flat share and ZMP error are reported beside them.
# Run:  repro sweep configs/studies/trunk_estimate_speed_search.yaml --workers 2
name: trunk_estimate_speed_search
description: "Fig. 12 walking with the stepping layer: the speed walked, unpushed and after the -1500 N push, with the DCM law on the CoM or on the trunk's CoM, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  scenario.stepping.com_estimate: [com, trunk]                  # shipped: com
  scenario.speed: [0.45, 0.65, 0.85, 1.05, 1.25, 1.45]          # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]                      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
