# Study (issue 20, item 5; docs/evaluation.md): push-recovery map of Fig. 11's walking with the stepping layer
# (push_walking_stepping), on push_map_walking's grid: one 0.1 s push on the base after 2 s of walking, 8 directions
# (0 deg = towards +x, i.e. from behind; 90 deg = towards +y, from the right) x 6 impulses of 25-150 N s
# (250-1500 N) x 8 start instants 70 ms apart spanning one stride (this gait's: 0.54 s, touchdowns every 0.27 s over
# 1-4 s). 384 cells. Pass rule, fixed before the runs and the same as push_map_walking's: a cell survives when the
# run walks to 5 s (>= 2.4 s after the push). Per direction, the 50 %-survival impulse is interpolated linearly
# between the two impulses whose survival rates over the 8 phases straddle 50 % (repro.evaluation.half_survival_impulse).
# Run:  repro sweep configs/studies/push_map_walking_stepping.yaml --workers 2   (~4 min on two cores)
name: push_map_walking_stepping
description: "Fig. 11 walking with the stepping layer: survival of one 0.1 s push vs its direction, impulse (25-150 N s) and phase in the stride"
base: configs/push_walking_stepping.yaml
set:
  duration: 5.0                               # s: 2 s of walking, the push within the next stride, >= 2.4 s after it
  sim.loop: compiled
  scenario.pushes:                            # one push; its force and start are set by the grid
    - {start: 2.0, duration: 0.1, force: [0.0, 0.0, 0.0]}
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
figure: figures/studies/push_map_walking.png  # the map of both walking controllers and the baseline (repro.evaluation)
