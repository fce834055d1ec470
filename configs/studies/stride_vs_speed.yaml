# Study (c): switching stride vs walking speed in speed-controlled symmetric walking (Fig. 12,
# Sec. V-C; footnote 5: "we can make the switching stride vary, e.g. acc. the walking speed").
# For each switching stride dbar_xy (eq. 22) and desired forward CoM velocity (eq. 23), the
# mean forward speed reached; cells where the robot fell are hatched. No pushes.
# Run:  repro sweep configs/studies/stride_vs_speed.yaml
#       repro plot-sweep runs/studies/stride_vs_speed --out figures/studies/stride_vs_speed.png
name: stride_vs_speed
description: "Figs. 11-12 walking: mean forward speed vs switching stride and desired speed, no pushes"
base: configs/speed_walking.yaml                # K_DC = 50 N s/m on the forward velocity
set:
  duration: 8.0                               # s
  scenario.pushes: []                         # the gait itself, undisturbed
grid:
  scenario.stride: [0.10, 0.125, 0.15, 0.175, 0.20]  # m, switching stride dbar_xy (paper: 0.15 m)
  scenario.speed: [0.25, 0.5, 0.75, 1.0]             # m/s, desired CoM velocity (paper: 0.5 and 1 m/s)
metric: mean_speed_x                           # m/s, CoM x displacement over the run / its duration
x: scenario.stride
y: scenario.speed
labels:
  scenario.stride: "switching stride $\\bar d_{xy}$ [m]"
  scenario.speed: "desired speed $\\bar{\\dot x}_C$ [m/s]"
  mean_speed_x: "mean forward speed [m/s]"
figure: figures/studies/stride_vs_speed.png
