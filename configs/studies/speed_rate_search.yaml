# Study: the search that chose scenario.stepping.speed_rate (docs/walking.md, "The speed rate bound"). The rule was
# fixed before the runs: the rate whose gait survives Fig. 12's -1500 N, 0.1 s push at the most of these 16 start
# instants (walks to 12 s), ties by the survivors' mean |speed - 1 m/s| over the last 2 s, then the smaller rate.
# The instants are none of push_phase_speed_walking_stepping's (4.00-4.28 s, 40 ms apart), which is held out, as are
# speed_reference_stepping and push_offsets_stepping (run with --set scenario.stepping.speed_rate=0.5).
# Run:  repro sweep configs/studies/speed_rate_search.yaml --workers 2
#       repro plot-sweep runs/studies/speed_rate_search --out figures/studies/speed_rate_search.png
name: speed_rate_search
description: "Fig. 12 walking with the stepping layer: survival after the -1500 N push vs the speed rate bound (null: off) and the push's start, on instants the evaluation does not use"
base: configs/speed_walking_stepping.yaml
set:
  sim.loop: compiled
grid:
  scenario.stepping.speed_rate: [null, 0.25, 0.5, 1.0, 2.0]   # m/s^2 (null: off, as shipped)
  scenario.pushes.0.start: [4.01, 4.02, 4.05, 4.06, 4.09, 4.10, 4.13, 4.14, 4.17, 4.18, 4.21, 4.22, 4.25, 4.26, 4.29, 4.30]  # s
metric: survived
x: scenario.pushes.0.start
y: scenario.stepping.speed_rate
labels:
  scenario.stepping.speed_rate: "speed rate bound [m/s$^2$]"
  scenario.pushes.0.start: "push start [s]"
  survived: "survived (1) or fell (0)"
figure: figures/studies/speed_rate_search.png
