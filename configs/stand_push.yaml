# Standing on both feet, one 0.1 s push on the pelvis (Fig. 11's push without the gait); the
# test bed of configs/studies/distribution_push.yaml (eqs. 10-11 vs the QP, docs/qp.md).
name: stand_push
description: "push recovery standing (Fig. 11's 0.1 s push on the base, no gait), model I, corner-spring contact"
model: model_i
duration: 3.0             # s: 1 s quiet standing, the push, 1.9 s to recover
sim:
  physics_step: 0.0005    # s
  control_period: 0.001   # s
  log_period: 0.005       # s
  loop: compiled          # repro.fast: the same laws in numba (docs/performance.md); python: the loop of another --controller
  contact:
    model: corner_springs
    stiffness: 1.0e5      # N/m per corner
    damping: 300.0        # N s/m per corner
    tangential_stiffness: 1.0e5  # N/m
    tangential_damping: 300.0    # N s/m
    friction: 1.0         # Coulomb coefficient
initial:
  knee: 0.6               # rad, as in the squat
controller:
  com:                    # eq. 23, paper Sec. V-A
    kp_xy: 100.0          # N/m
    kd_xy: 50.0           # N s/m
    kp_z: 5000.0          # N/m
    kd_z: 500.0           # N s/m
  gaf:
    fz_min: 150.0         # N
    zmp_margin: 0.0       # m
  distribution: pinv      # eq. 10 (paper); the study also runs qp
  qp:                     # used when distribution = qp (repro.control.qp, a departure)
    mu: 0.8               # 1, friction coefficient of the QP's cone (the contact model has 1.0)
    cone_faces: 8         # faces of the inscribed pyramid
    fz_min: 2.0           # N per corner
    w_moment: 1.0e6       # 1/m^2, soft CoP / yaw rows
    w_force: 1.0e4        # 1, soft GAF rows
  damping:                # eq. 12, paper Sec. V-A
    legs: 2.0             # N m s/rad
    torso: 8.0            # N m s/rad
  attitude:               # eq. 24, paper Sec. V-A
    kp: 1000.0            # N m/rad
    kd: 10.0              # N m s/rad
  pelvis:                 # departure: pelvis roll/pitch hold
    enabled: true
    kp: 1000.0            # N m/rad
    kd: 100.0             # N m s/rad
scenario:
  type: stand_push
  support: both
  push_force: 200.0       # N
  push_direction: 0.0     # deg, 0 = towards +x (a push from behind)
  push_start: 1.0         # s
  push_duration: 0.1      # s (Fig. 11)
