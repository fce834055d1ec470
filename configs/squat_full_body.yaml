# Fig. 8: the balanced squat on the full-body model II (Sec. V-B), DART's constraint contact.
name: squat_full_body
description: "Fig. 8: balanced squat on the full-body model II (two 7-DOF arms), DART constraint contact with Coulomb friction"
model: model_ii
duration: 10.0            # s
sim:
  physics_step: 0.001     # s (DART's constraint contact is stable at 1 ms; docs/model_ii.md)
  control_period: 0.001   # s (paper: not stated)
  log_period: 0.005       # s
  loop: compiled          # repro.fast: the same laws in numba (docs/performance.md); python: the loop of another --controller
  contact:
    model: dart           # DART's collision detection and LCP contact, the paper's "advanced" contact [23]
    friction: 1.0         # Coulomb coefficient of the soles and the ground
initial:
  knee: 1.1               # rad, both knees bent, as in configs/squat.yaml
controller:
  com:                    # eq. 23, paper Sec. V-A
    kp_xy: 100.0          # N/m
    kd_xy: 50.0           # N s/m
    kp_z: 5000.0          # N/m
    kd_z: 500.0           # N s/m
  gaf:
    fz_min: 150.0         # N, lower bound of the vertical ground reaction (no take-off)
    zmp_margin: 0.0       # m, truncate to the support polygon as printed
  distribution: pinv      # eq. 10 minimum-norm inverse, as printed
  damping:                # eq. 12, paper Sec. V-A (arms: not stated in the paper)
    legs: 2.0             # N m s/rad
    torso: 8.0            # N m s/rad
    arms: 0.2             # N m s/rad: explicit damping is stable for max eig(dt M^-1 D) < 2 (docs/model_ii.md); 2.0 is not at 1 ms
  attitude:               # eq. 24, paper Sec. V-A
    kp: 1000.0            # N m/rad
    kd: 10.0              # N m s/rad
  pelvis:                 # departure: pelvis roll/pitch hold (nothing in the paper holds it)
    enabled: true
    kp: 1000.0            # N m/rad
    kd: 100.0             # N m s/rad
scenario:
  type: squat
  z_amplitude: 0.05       # m, CoM height reference amplitude (as configs/squat.yaml)
  z_frequency: 0.5        # Hz
  pitch_amplitude: 0.2    # rad, torso pitch reference amplitude
  pitch_frequency: 0.25   # Hz
  ramp: 1.0               # s, references fade in
