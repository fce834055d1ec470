# Figs. 6-7: balanced squat with torso swinging on model I (Sec. V-B).
name: squat
description: "Figs. 6-7: balanced squat with torso swinging, model I, corner-spring contact"
model: model_i
duration: 10.0            # s
sim:
  physics_step: 0.0005    # s
  control_period: 0.001   # s (paper: not stated)
  log_period: 0.005       # s
  loop: compiled          # repro.fast: the Python loop's laws in numba, 8x faster (docs/performance.md); python: the reference
  contact:
    model: corner_springs # the paper's unilateral spring-dampers at each sole corner
    stiffness: 1.0e5      # N/m per corner (paper: not stated)
    damping: 300.0        # N s/m per corner
    tangential_stiffness: 1.0e5  # N/m
    tangential_damping: 300.0    # N s/m
    friction: 1.0         # Coulomb coefficient
initial:
  knee: 1.1               # rad, both knees bent: the squat stays clear of the straight-knee singularity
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
  damping:                # eq. 12, paper Sec. V-A
    legs: 2.0             # N m s/rad
    torso: 8.0            # N m s/rad
  attitude:               # eq. 24, paper Sec. V-A
    kp: 1000.0            # N m/rad
    kd: 10.0              # N m s/rad
  pelvis:                 # departure: pelvis roll/pitch hold (nothing in the paper holds it)
    enabled: true
    kp: 1000.0            # N m/rad
    kd: 100.0             # N m s/rad
scenario:
  type: squat
  z_amplitude: 0.05       # m, CoM height reference amplitude (paper: not stated)
  z_frequency: 0.5        # Hz
  pitch_amplitude: 0.2    # rad, torso pitch reference amplitude
  pitch_frequency: 0.25   # Hz
  ramp: 1.0               # s, references fade in
