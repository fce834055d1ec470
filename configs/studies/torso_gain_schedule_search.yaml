# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) vs eq. 24's torso attitude gains
# (controller.attitude.kp, kd; the paper's K_PA, K_DA = 1000 N m/rad, 10 N m s/rad, which every shipped config keeps).
# Why (written before the committed runs): in the shipped run the pelvis pitches over -0.43 to +0.60 rad within every
# step of the unpushed gait (2-4 s) while the torso stays within 0.1 rad, the torso joint taking up the difference
# (-0.46 to +0.19 rad), and after push 2 the hips reach their -2.0 rad limit and the torso joint its -0.8 rad limit
# (docs/walking.md, "Keeping the speed a push gives"); a stiffer and better damped HAT attitude may keep the upper
# body, the 39 kg HAT and the 7.5 kg pelvis between it and the legs, from swinging with the legs.
# Looked at before the rule, and disclosed: one probe of K_PA 3000 on the shipped run (offset 0, a held-out cell of
# push_offsets_stepping): it walks the 19 s, soles flat 95.9 %; no tuning cell run.
# Rule: the (kp, kd) whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16 offsets
# (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a push
# counts when the run goes on 1 s past its end) summed over the offsets, then the shipped value, then the smaller kp.
# The winner, if not the shipped value, is shipped only if every held-out target (push_offsets_stepping's 16 offsets
# with the winner: whole schedules survived, pushes survived; the shipped run's verdict from repro check) is at least
# as good as shipped (5/16, 45 pushes; 4 of 7) and one better.
# Run:  repro sweep configs/studies/torso_gain_schedule_search.yaml --workers 2
name: torso_gain_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs eq. 24's torso attitude gains, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  controller.attitude.kp: [1000.0, 2000.0, 3000.0]   # N m/rad (paper and shipped: 1000)
  controller.attitude.kd: [10.0, 50.0]              # N m s/rad (paper and shipped: 10)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
