# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) vs a quick inner step: a step whose
# landing point the DCM puts more than inner_margin inside step_width's lower bound (it asks the swing sole to cross
# towards or past the stance sole) ends as soon as the DCM allows it not to, at min_step_time at the latest
# (scenario.stepping.inner_margin, a departure; null: off, shipped).
# Why (written before the committed runs): 4 of the 11 held-out schedules of the shipped gait fall after push 3 (1000 N
# towards -y, pelvis_hold_offsets_stepping). On the tuning offsets (pelvis_hold_schedule_search's kd 250 cells, looked
# at before the rule and disclosed) all four that fall after push 3 have the right sole in stance when it comes: the
# push drives the CoM over the stance sole, the left sole cannot cross to catch it (the band's lower bound, 0.10 m), and
# the right sole only steps out after the left one's whole step. Ended sooner, the inner step lets the outer sole step
# out sooner. Unpushed, 4 s of the shipped gait are the same bits at 0.05 m (not at 0).
# Looked at before the rule, and disclosed: this session's searches on these offsets (kept_speed_, torso_counter_limit_,
# step_time_, landing_hold_, pelvis_hold_, pelvis_excess_, speed_loop_, pelvis_damping_, torso_counter_schedule_search);
# no candidate run on them.
# Rule: the inner_margin whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16
# offsets (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a
# push counts when the run goes on 1 s past its end) summed over the offsets, then off, then the larger margin (the
# smaller change). The winner, if not off, is shipped only if every held-out target (push_offsets_stepping's 16 offsets
# with the winner: whole schedules survived, pushes survived; the shipped run's verdict from repro check) is at least
# as good as shipped (5/16, 45 pushes; 4 of 7) and one better.
# Run:  repro sweep configs/studies/inner_step_schedule_search.yaml --workers 2
name: inner_step_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs ending a step early when the DCM asks the swing sole to cross the stance sole, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  scenario.stepping.inner_margin: [null, 0.0, 0.03, 0.05, 0.08]   # m (shipped: null, off)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
