# Study (b): CoM height tracking error of the balanced squat (Figs. 6-7) against the CoM height
# gains of eq. 23, (K_PC, K_DC) = (controller.com.kp_z, controller.com.kd_z). The paper uses
# (5000 N/m, 500 N s/m) for every simulation (Sec. V-A); the grid spans factors 1/4 .. 2 of each.
# Run:  repro sweep configs/studies/squat_com_gains.yaml
#       repro plot-sweep runs/studies/squat_com_gains --out figures/studies/squat_com_gains.png
name: squat_com_gains
description: "CoM height RMS tracking error of the squat vs the CoM height gains (K_PC, K_DC) of eq. 23"
base: configs/squat.yaml
set:
  duration: 6.0                               # s: three periods of the 0.5 Hz CoM reference
grid:
  controller.com.kp_z: [1250, 2500, 5000, 10000]  # N/m, K_PC
  controller.com.kd_z: [125, 250, 500, 1000]      # N s/m, K_DC
metric: rms_com_err_z                          # m, RMS of com_z - com_z_des over the run
x: controller.com.kp_z
y: controller.com.kd_z
figure: figures/studies/squat_com_gains.png
labels:
  controller.com.kp_z: "$K_{PC}$, z (controller.com.kp_z) [N/m]"
  controller.com.kd_z: "$K_{DC}$, z (controller.com.kd_z) [N s/m]"
  rms_com_err_z: "RMS of $z_C - \\bar z_C$ [m]"
mark:                                          # the paper's gains (Sec. V-A)
  controller.com.kp_z: 5000.0
  controller.com.kd_z: 500.0
