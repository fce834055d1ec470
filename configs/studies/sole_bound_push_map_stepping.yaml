# Study: push_map_walking_stepping's push-recovery map (its grid and pass rule, in that file) with the pelvis hold within the soles'
# room (controller.pelvis.sole_bound: true), a held-out measurement of the departure; not a search, nothing is chosen
# from it (docs/walking.md, "The pelvis hold within the sole").
# Run:  repro sweep configs/studies/sole_bound_push_map_stepping.yaml --workers 2
name: sole_bound_push_map_stepping
description: "Fig. 11 walking with the stepping layer: survival of one 0.1 s push vs its direction, impulse (25-150 N s) and phase in the stride, with the pelvis hold within the soles' room (held out)"
base: configs/push_walking_stepping.yaml
set:
  controller.pelvis.kd: 100.0                  # push_walking_stepping before pelvis_hold_schedule_search (the gait this study was run on)
  scenario.stepping.unfreeze_distance: 0.0  # push_walking_stepping before unfreeze_schedule_search (the gait this study was run on)
  controller.attitude.yaw: world               # push_walking_stepping before speed_keeping_schedule_search (the gait this study was run on)
  controller.damping.ankle_model: 0.0          # (the same)
  controller.damping.ankle_feedforward: swing  # (the same)
  controller.ankle_bound.enabled: false        # (the same)
  controller.ankle_bound.damper: 0.0           # (the same)
  controller.yaw.kp: 1000.0                    # (the same)
  scenario.stepping.step_width: [0.10, 0.40]   # (the same)
  scenario.stepping.lateral_gain: 0.8          # (the same)
  scenario.stepping.speed_memory: 0.1          # (the same)
  scenario.stepping.speed_integral: 0.0        # (the same)
  scenario.stepping.max_swing_force: 500.0     # (the same)
  duration: 5.0                               # s: 2 s of walking, the push within the next stride, >= 2.4 s after it
  sim.loop: compiled
  controller.pelvis.sole_bound: true            # the departure under test (docs/walking.md, "The pelvis hold within the sole")
  scenario.pushes:                            # one push; its force and start are set by the grid
    - {start: 2.0, duration: 0.1, force: [0.0, 0.0, 0.0]}
  scenario.com_height: 0.6909                  # m, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.lift_time: 0.03            # s, push_walking_stepping before outward_schedule_search (the gait this study was run on)
  scenario.stepping.outward_deadbeat: false    # push_walking_stepping before outward_schedule_search (the gait this study was run on)
grid:
  scenario.pushes.0.force:                    # N, world frame: impulse / 0.1 s along the direction
    - [250.0, 0.0, 0.0]   #   0 deg,  25 N s
    - [500.0, 0.0, 0.0]   #   0 deg,  50 N s
    - [750.0, 0.0, 0.0]   #   0 deg,  75 N s
    - [1000.0, 0.0, 0.0]   #   0 deg, 100 N s
    - [1250.0, 0.0, 0.0]   #   0 deg, 125 N s
    - [1500.0, 0.0, 0.0]   #   0 deg, 150 N s
    - [176.8, 176.8, 0.0]   #  45 deg,  25 N s
    - [353.6, 353.6, 0.0]   #  45 deg,  50 N s
    - [530.3, 530.3, 0.0]   #  45 deg,  75 N s
    - [707.1, 707.1, 0.0]   #  45 deg, 100 N s
    - [883.9, 883.9, 0.0]   #  45 deg, 125 N s
    - [1060.7, 1060.7, 0.0]   #  45 deg, 150 N s
    - [0.0, 250.0, 0.0]   #  90 deg,  25 N s
    - [0.0, 500.0, 0.0]   #  90 deg,  50 N s
    - [0.0, 750.0, 0.0]   #  90 deg,  75 N s
    - [0.0, 1000.0, 0.0]   #  90 deg, 100 N s
    - [0.0, 1250.0, 0.0]   #  90 deg, 125 N s
    - [0.0, 1500.0, 0.0]   #  90 deg, 150 N s
    - [-176.8, 176.8, 0.0]   # 135 deg,  25 N s
    - [-353.6, 353.6, 0.0]   # 135 deg,  50 N s
    - [-530.3, 530.3, 0.0]   # 135 deg,  75 N s
    - [-707.1, 707.1, 0.0]   # 135 deg, 100 N s
    - [-883.9, 883.9, 0.0]   # 135 deg, 125 N s
    - [-1060.7, 1060.7, 0.0]   # 135 deg, 150 N s
    - [-250.0, 0.0, 0.0]   # 180 deg,  25 N s
    - [-500.0, 0.0, 0.0]   # 180 deg,  50 N s
    - [-750.0, 0.0, 0.0]   # 180 deg,  75 N s
    - [-1000.0, 0.0, 0.0]   # 180 deg, 100 N s
    - [-1250.0, 0.0, 0.0]   # 180 deg, 125 N s
    - [-1500.0, 0.0, 0.0]   # 180 deg, 150 N s
    - [-176.8, -176.8, 0.0]   # 225 deg,  25 N s
    - [-353.6, -353.6, 0.0]   # 225 deg,  50 N s
    - [-530.3, -530.3, 0.0]   # 225 deg,  75 N s
    - [-707.1, -707.1, 0.0]   # 225 deg, 100 N s
    - [-883.9, -883.9, 0.0]   # 225 deg, 125 N s
    - [-1060.7, -1060.7, 0.0]   # 225 deg, 150 N s
    - [0.0, -250.0, 0.0]   # 270 deg,  25 N s
    - [0.0, -500.0, 0.0]   # 270 deg,  50 N s
    - [0.0, -750.0, 0.0]   # 270 deg,  75 N s
    - [0.0, -1000.0, 0.0]   # 270 deg, 100 N s
    - [0.0, -1250.0, 0.0]   # 270 deg, 125 N s
    - [0.0, -1500.0, 0.0]   # 270 deg, 150 N s
    - [176.8, -176.8, 0.0]   # 315 deg,  25 N s
    - [353.6, -353.6, 0.0]   # 315 deg,  50 N s
    - [530.3, -530.3, 0.0]   # 315 deg,  75 N s
    - [707.1, -707.1, 0.0]   # 315 deg, 100 N s
    - [883.9, -883.9, 0.0]   # 315 deg, 125 N s
    - [1060.7, -1060.7, 0.0]   # 315 deg, 150 N s
  scenario.pushes.0.start: [2.00, 2.07, 2.14, 2.21, 2.28, 2.35, 2.42, 2.49]   # s: 8 phases over one stride
metric: survived
x: scenario.pushes.0.start
labels:
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
