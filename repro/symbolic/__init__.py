"""CasADi models and checks of the paper's equations (``repro verify``, docs/verification.md).

urdf.py        reads the URDF the simulation loads (tree, masses, collision boxes)
kinematics.py  CasADi r_C(q), sole corners r_S(q), J_S = d(r_S - r_C)/dq by AD
dart_probe.py  what DART says: states, J_S, finite differences, static and forward dynamics
checks.py      the checks, each taking what it compares as arguments
verify.py      gathers samples, runs every check, table and JSON
"""
