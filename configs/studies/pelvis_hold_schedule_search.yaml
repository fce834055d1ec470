# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) vs the pelvis hold: its damping, and its
# moment bounded by what the soles take with the excess dropped or given to the pelvis by the torso joints.
# Why (written before the committed runs): over the 0.6 s after push 2 the 7.5 kg pelvis (pitch inertia 0.021 kg m^2)
# pitches back to -0.74 to -1.12 rad and then forward to +0.93 to +1.57 rad in every tuning run of the shipped gait,
# survivors included, the hips at their -2.0 rad flexion limit and the torso joint at its -0.8 rad limit during the
# forward swing (step_time_schedule_search's cells; docs/walking.md). The pelvis hold (a departure, 1000 N m/rad,
# 100 N m s/rad) acts through the supporting legs, where the ankle bound cuts what a sole cannot take. More damping
# slows the swing; the sole bound with the excess given to the torso joints (pelvis.excess: torso) lets the HAT take
# the part the soles cannot. Both were searched before (sole_bound_schedule_search, sole_excess_schedule_search) on a
# gait that fell after push 1 or 2 whatever; the shipped gait takes push 1 at every tuning offset.
# Looked at before the rule, and disclosed: pelvis kp 1000/2500 x kd 100/250 on these 16 offsets (3/37, 4/38, 0/23,
# 1/32 schedules/pushes); and this session's other searches on them (kept_speed_, torso_counter_limit_, step_time_,
# landing_hold_schedule_search), none shipped.
# Rule (committed with pelvis_excess_schedule_search, before either's runs): the candidate whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16
# offsets (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a
# push counts when the run goes on 1 s past its end) summed over the offsets, then fewer fields changed from
# push_walking_stepping (kd 100, sole_bound false, excess none). The winner, if not the shipped config, is shipped only
# if every held-out target (push_offsets_stepping's 16 offsets with the winner: whole schedules survived, pushes
# survived; the shipped run's verdict from repro check) is at least as good as shipped (3/16, 34 pushes; 4 of 7) and
# one better. The candidates are this file's four and pelvis_excess_schedule_search's two (the sole bound with
# excess: torso, which the config check refuses without the bound), one union under this rule.
# Run:  repro sweep configs/studies/pelvis_hold_schedule_search.yaml --workers 2
name: pelvis_hold_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs the pelvis hold's damping, its sole bound and where its excess goes, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  controller.pelvis.kd: [100.0, 250.0]                                      # N m s/rad (shipped: 100)
  controller.pelvis.sole_bound: [false, true]                               # shipped: false (excess none)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
