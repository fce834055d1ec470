"""Commanded joint torques from desired contact forces, eq. 12.

The kernels: ``add_point_force`` (J_p^T f for one body point relative to the CoM) and ``joint_torques``
(eq. 12 over the supporting corners).
"""
from __future__ import annotations

from repro.jit import njit


@njit
def add_point_force(tau, J, Jc, rx, ry, rz, fx, fy, fz):
    """tau += J_p^T f (N m) for the force f (N) at one body point, J_p = d(p - r_C)/dq with the base held fixed.

    J (6 x n) the body's Jacobian at its origin o ([angular; linear], joint columns), Jc (3 x n) the
    CoM's, r = p - o (m, world frame): J_p = J_v - [r]x J_w - J_C (the point relative to the CoM,
    Sec. III-B).
    """
    for i in range(tau.shape[0]):
        jx = J[3, i] - (-rz * J[1, i] + ry * J[2, i]) - Jc[0, i]
        jy = J[4, i] - (rz * J[0, i] - rx * J[2, i]) - Jc[1, i]
        jz = J[5, i] - (-ry * J[0, i] + rx * J[1, i]) - Jc[2, i]
        tau[i] += jx * fx + jy * fy + jz * fz


@njit
def joint_torques(tau, T_feet, J_feet, Jc, support, nc, points, f_S, dq, damping):
    """tau = J_S^T f_S - D dq (eq. 12 without tau_a), N m, into ``tau`` (one entry per actuated joint).

    J_S (3 alpha x n) is d(r_S - r_C)/dq, the contact points relative to the CoM with the base pose
    held fixed (``add_point_force`` per corner): the nc corners ``points`` (world, m) of each
    supporting foot support[f], whose transform and Jacobian are T_feet, J_feet; f_S (alpha x 3, N)
    the forces the robot applies to the ground (the sign convention of ``repro.control.gaf``);
    ``damping`` the diagonal of D (N m s/rad), ``dq`` the joint rates (rad/s).

    Differs from the paper: eq. 12 prints "+ D q'"; joint damping must remove energy, so the term
    is -D q' with D positive.
    """
    tau[:] = 0.0
    j = 0
    for k in support:
        T = T_feet[k]
        for _ in range(nc):
            add_point_force(tau, J_feet[k], Jc, points[j, 0] - T[0, 3], points[j, 1] - T[1, 3], points[j, 2] - T[2, 3],
                            f_S[j, 0], f_S[j, 1], f_S[j, 2])
            j += 1
    for i in range(tau.shape[0]):
        tau[i] = tau[i] - damping[i] * dq[i]
