# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) vs the pelvis hold's stiffness
# (controller.pelvis.kp, shipped 1000 N m/rad; its damping kd was searched in pelvis_hold_ and
# pelvis_damping_schedule_search, the stiffness never).
# Why (written before the committed runs): in the shipped run the pelvis pitches over -0.43 to +0.60 rad within every
# step of the unpushed gait (2-4 s), and after push 2 to +1.2 rad with the hips at their -2.0 rad flexion limit: a
# pelvis pitched forward by 1.2 rad leaves the swing hip 0.8 rad of flexion, so the step lands short (docs/walking.md,
# "Keeping the speed a push gives").
# Looked at before the rule, and disclosed: torso_gain_schedule_search on these offsets (the shipped gains won); probes
# on the shipped run (offset 0, a held-out cell of push_offsets_stepping): kp 3000 keeps the pelvis within -0.13 to
# +0.33 rad over 2-4 s and falls at 8.40 s; the hold off falls at 7.29 s. No tuning cell run in this session; an
# earlier exploration on these offsets, disclosed in pelvis_hold_schedule_search.yaml, ran kp 2500 with kd 100 and 250
# on the gait before it (0 and 1 schedules, 23 and 32 pushes).
# Rule: the (kp, kd) whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16 offsets
# (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a push
# counts when the run goes on 1 s past its end) summed over the offsets, then the shipped value, then the smaller kp.
# The winner, if not the shipped value, is shipped only if every held-out target (push_offsets_stepping's 16 offsets
# with the winner: whole schedules survived, pushes survived; the shipped run's verdict from repro check) is at least
# as good as shipped (5/16, 45 pushes; 4 of 7) and one better.
# Run:  repro sweep configs/studies/pelvis_stiffness_schedule_search.yaml --workers 2
name: pelvis_stiffness_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs the pelvis hold's stiffness, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  controller.pelvis.kp: [1000.0, 2000.0, 3000.0]   # N m/rad (shipped: 1000)
  controller.pelvis.kd: [250.0, 500.0]             # N m s/rad (shipped: 250)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
