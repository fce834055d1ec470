# Study (a): push-recovery map of the externally driven symmetric walking (Fig. 11, Sec. V-C):
# does the robot keep walking after one 0.1 s push on the base link, as a function of the
# push's horizontal force (f_x, f_y)? Fig. 11 shows pushes of 1500 N (front, back), 1000 N
# (left, right) and 500 N survived. The base config's push list is replaced by one push whose
# force components are the two grid axes (a number in a key indexes a list).
# Run:  repro sweep configs/studies/push_recovery_walking.yaml
#       repro plot-sweep runs/studies/push_recovery_walking --out figures/studies/push_recovery_walking.png
name: push_recovery_walking
description: "Fig. 11 walking: survival after one 0.1 s push on the base vs the push's horizontal force"
base: configs/push_walking.yaml
set:
  duration: 6.0                               # s: steady walking, the push at 2 s, then several steps
  scenario.pushes:                            # one push; its force is set by the grid below
    - {start: 2.0, duration: 0.1, force: [0.0, 0.0, 0.0]}   # s, s, N (paper: 0.1 s pushes)
grid:
  scenario.pushes.0.force.0: [-3000, -2000, -1500, -1000, 0, 1000, 1500, 2000, 3000]  # N, f_x (+: from behind)
  scenario.pushes.0.force.1: [-2000, -1000, -500, 0, 500, 1000, 2000]                 # N, f_y (+: towards the left)
metric: survived                               # 1 when the run finished without a fall
x: scenario.pushes.0.force.0
y: scenario.pushes.0.force.1
labels:
  scenario.pushes.0.force.0: "push $f_x$ [N]"
  scenario.pushes.0.force.1: "push $f_y$ [N]"
  survived: "survived (1) or fell (0)"
figure: figures/studies/push_recovery_walking.png
