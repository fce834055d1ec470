# Study: push_walking_stepping (Fig. 11 with the stepping layer, as shipped) vs softer eq. 24 torso attitude gains
# (controller.attitude.kp; the paper's K_PA = 1000 N m/rad, which every shipped config keeps). torso_gain_schedule_search
# searched stiffer gains (1000-3000 N m/rad: the paper's won). Why (written before the committed runs): eq. 24's moment M
# acts on the HAT through the torso joints and its reaction -M on the 7.5 kg pelvis (repro.control.attitude.
# torso_attitude_torques). In the shipped run the torso pitch joint sits at its 300 N m effort for 22-28 % of the second
# after pushes 1 and 2, and after push 2 (7.06-7.12 s) the pelvis pitches back from -0.1 to -0.73 rad while that joint
# gives +300 N m; the soles cannot supply such a moment (their room is about f_z x 0.1 m), so the pelvis and legs take
# it. A softer K_PA asks less of them and lets the HAT lean instead.
# Looked at before the rule, and disclosed: joint-space torso holds on these 16 offsets (docs/walking.md, the step
# delay paragraph); no run with these gains.
# Rule: the (kp, kd) whose gait survives the whole five-push schedule (walks to 19 s) at the most of these 16 offsets
# (none of push_offsets_stepping's, which is held out, as is the shipped run); ties by the pushes survived (a push
# counts when the run goes on 1 s past its end) summed over the offsets, then the shipped value, then the larger kp.
# The winner, if not the shipped value, is shipped only if every held-out target (push_offsets_stepping's 16 offsets
# with the winner: whole schedules survived, pushes survived; the shipped run's verdict from repro check) is at least
# as good as shipped (5/16, 45 pushes; 4 of 7) and one better.
# Run:  repro sweep configs/studies/torso_gain_low_schedule_search.yaml --workers 2
name: torso_gain_low_schedule_search
description: "Fig. 11 walking with the stepping layer: the five-push schedule vs softer eq. 24 torso attitude gains, at schedule offsets the evaluation does not use"
base: configs/push_walking_stepping.yaml
set:
  sim.loop: compiled
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  controller.attitude.kp: [1000.0, 600.0, 300.0]    # N m/rad (paper and shipped: 1000)
  controller.attitude.kd: [10.0, 30.0]              # N m s/rad (paper and shipped: 10)
  scenario.pushes.*.start+: [0.0175, 0.0525, 0.0875, 0.1225, 0.1575, 0.1925, 0.2275, 0.2625,
                             0.2975, 0.3325, 0.3675, 0.4025, 0.4375, 0.4725, 0.5075, 0.5425]  # s, added to every push's start
metric: survived
x: scenario.pushes.*.start+
labels:
  scenario.pushes.*.start+: "schedule offset [s]"
  survived: "survived (1) or fell (0)"
