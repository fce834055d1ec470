# Sec. V-C (text): "We have also achieved ... continuous hopping in the simulation" (not shown), model I.
name: hopping
description: "Sec. V-C (text claim): continuous hopping in place on both feet, model I, corner-spring contact"
model: model_i
duration: 12.0            # s
sim:
  physics_step: 0.0005    # s
  control_period: 0.001   # s
  log_period: 0.005       # s
  loop: compiled          # repro.fast: the same laws in numba, the flight branch included (the one tick of repro/control/controller.py)
  contact:
    model: corner_springs # the paper's unilateral spring-dampers at each sole corner
    stiffness: 1.0e5      # N/m per corner
    damping: 300.0        # N s/m per corner
    tangential_stiffness: 1.0e5  # N/m
    tangential_damping: 300.0    # N s/m
    friction: 1.0         # Coulomb coefficient
initial:
  knee: 1.1               # rad, as configs/squat.yaml
controller:
  com:                    # eq. 23
    kp_xy: 100.0          # N/m (paper)
    kd_xy: 50.0           # N s/m (paper)
    kp_z: 20000.0         # N/m; departure: the paper's 5000 N/m takes off only 0.147 m above the spring's rest (docs/hopping.md)
    kd_z: 500.0           # N s/m (paper): the energy rule's gain
  gaf:
    fz_min: 0.0           # N; departure: the squat's lower bound forbids take-off, hopping needs the GAF to reach zero
    zmp_margin: 0.0       # m
  distribution: pinv      # eq. 10 as printed
  damping:
    legs: 2.0             # N m s/rad (paper)
    torso: 8.0            # N m s/rad (paper)
  attitude:
    kp: 1000.0            # N m/rad (paper)
    kd: 10.0              # N m s/rad (paper)
  pelvis:                 # departure: pelvis roll/pitch hold (as every model-I config)
    enabled: true
    kp: 1000.0            # N m/rad
    kd: 100.0             # N m s/rad
scenario:
  type: hopping
  rest_drop: 0.03         # m, z0 below the initial CoM height
  flight_time: 0.1        # s, target flight time (sets the hop energy E*)
  energy_band: 0.2        # 1
  takeoff_force: 0.0      # N
  flight_torso: joints    # flight: legs and torso joints held, eq. 24 off (attitude: eq. 24 on, docs/hopping.md)
  flight_kp: 300.0        # N m/rad
  flight_kd: 10.0         # N m s/rad
  flight_ankle_kp: 20.0   # N m/rad
  flight_ankle_kd: 0.3    # N m s/rad
  start_time: 0.5         # s
