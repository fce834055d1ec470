# Study: the speed half of the search over the lateral step bounds of Fig. 12's stepping gait (docs/walking.md,
# "The lateral step bounds on Fig. 12's gait"). push_walking_stepping steps up to 0.55 m to the side and removes half
# the lateral DCM deviation per step (step_width [0.10, 0.55], lateral_gain 0.5, chosen by
# speed_keeping_schedule_search for Fig. 11's lateral pushes); speed_walking_stepping keeps the values before that
# search (0.40 m, 0.8). Why (written before the committed runs): speed_walking_stepping falls after Fig. 12's push
# at 0.4, 0.5 and 0.6 m/s of speed_reference_stepping, where the push leaves it walking backwards at 1-1.6 m/s, the
# speed push_walking_stepping takes from push 1 at most offsets.
# Rule, fixed before the runs: the candidate with the most passes over this study (a cell passes when it walks the
# 12 s with its mean forward speed over the last 2 s within 0.1 m/s of the reference) and lateral_step_push_search
# (a cell passes when it walks the 12 s); ties by fewer fields changed from speed_walking_stepping, then the narrower
# band (0.40 m), then the larger gain (0.8). The speeds are the midpoints between speed_reference_stepping's; none of
# speed_reference_stepping's or push_phase_speed_walking_stepping's cells, which are held out, as is the shipped run.
# The winner, if not the shipped config, is shipped only if every held-out target is at least as good as shipped
# (speed_reference_stepping unpushed 12/12 and pushed 8/12 within 0.1 m/s, push_phase_speed_walking_stepping 8/8, the
# shipped run's verdict 6 of 9 from repro check) and one better.
# Looked at before the rule, and disclosed: push_walking_stepping with a speed reference and one -1500 N push (the
# same 22 speed cells: 11 + 4 passed); one field at a time of push_walking_stepping's on speed_walking_stepping,
# pushed at 0.45, 0.55, 0.65, 0.85 and 1.05 m/s (these cells): step_width [0.10, 0.55] or lateral_gain 0.5 survived
# all five, the shipped config four, the swing bound 700 N four, every other field (ankle feed-forward and bound,
# yaw relative to the pelvis, pelvis damping 250, swing attitude 50 without the moment, unfreeze 0.1, torso counter,
# bias 0.2) four or fewer.
# Run:  repro sweep configs/studies/lateral_step_speed_search.yaml --workers 2
name: lateral_step_speed_search
description: "Fig. 12 walking with the stepping layer: the speed walked, unpushed and after the -1500 N push, vs the lateral step bounds, at speeds the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  scenario.stepping.step_width.1: [0.40, 0.55]   # m, the widest step to the side (shipped: 0.40)
  scenario.stepping.lateral_gain: [0.8, 0.5]     # 1 (shipped: 0.8)
  scenario.speed: [0.45, 0.55, 0.65, 0.75, 0.85, 0.95, 1.05, 1.15, 1.25, 1.35, 1.45]  # m/s
  scenario.pushes.0.force.0: [0.0, -1500.0]      # N: unpushed, Fig. 12's push (4.0 s)
metric: survived                                 # the rule reads mean_forward_com_speed_over_the_last_2_s_m_s (m/s)
x: scenario.speed
labels:
  scenario.speed: "speed reference [m/s]"
  survived: "survived (1) or fell (0)"
