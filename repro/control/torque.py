"""Commanded joint torques from desired contact forces, eq. 12.

The kernels: ``add_point_force`` (J_p^T f for one body point relative to the CoM), ``joint_torques``
(eq. 12 over the supporting corners) and ``ankle_damping_feedforward`` (a departure: the ankles' passive
damper fed forward).
"""
from __future__ import annotations

from repro.jit import njit


@njit
def point_jacobian(J, i, rx, ry, rz):
    """Column i of J_v - [r]x J_w (m/rad), the Jacobian of the body point at r = p - o (m, world) from the body's J
    (6 x n, [angular; linear] at its origin o): (x, y, z)."""
    return (J[3, i] - (-rz * J[1, i] + ry * J[2, i]), J[4, i] - (rz * J[0, i] - rx * J[2, i]),
            J[5, i] - (-ry * J[0, i] + rx * J[1, i]))


@njit
def add_point_force(tau, J, Jc, rx, ry, rz, fx, fy, fz):
    """tau += J_p^T f (N m) for the force f (N) at one body point, J_p = d(p - r_C)/dq with the base held fixed.

    J (6 x n) the body's Jacobian at its origin o ([angular; linear], joint columns), Jc (3 x n) the
    CoM's, r = p - o (m, world frame): J_p = J_v - [r]x J_w - J_C (the point relative to the CoM,
    Sec. III-B).
    """
    for i in range(tau.shape[0]):
        jx, jy, jz = point_jacobian(J, i, rx, ry, rz)
        jx, jy, jz = jx - Jc[0, i], jy - Jc[1, i], jz - Jc[2, i]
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


@njit
def ankle_adjugate(J, a0, a1, a2):
    """The adjugate (c00, c01, ..., c22, row by row) and the determinant of J_a, the angular rows of J (6 x n,
    [angular; linear]) on the ankle columns a0, a1, a2: J_a^-1 = adj / det."""
    m00, m01, m02 = J[0, a0], J[0, a1], J[0, a2]
    m10, m11, m12 = J[1, a0], J[1, a1], J[1, a2]
    m20, m21, m22 = J[2, a0], J[2, a1], J[2, a2]
    c00, c01, c02 = m11 * m22 - m12 * m21, m02 * m21 - m01 * m22, m01 * m12 - m02 * m11
    c10, c11, c12 = m12 * m20 - m10 * m22, m00 * m22 - m02 * m20, m02 * m10 - m00 * m12
    c20, c21, c22 = m10 * m21 - m11 * m20, m01 * m20 - m00 * m21, m00 * m11 - m01 * m10
    return c00, c01, c02, c10, c11, c12, c20, c21, c22, m00 * c00 + m01 * c10 + m02 * c20


@njit
def shank_rate(w_base, J, a0, a1, a2, dq):
    """w_s (rad/s, world): the shank's rate, w_base plus J_w dq over the joints other than the ankles' a0, a1, a2, J
    (6 x n) the sole's Jacobian ([angular; linear], joint columns). The ankle rates that hold the sole still in the
    world solve J_a dq_hold = -w_s (J_a the angular rows on the ankle columns): dq_hold = -adj(J_a) w_s / det J_a."""
    w0, w1, w2 = w_base[0], w_base[1], w_base[2]
    for t in range(dq.shape[0]):
        if t != a0 and t != a1 and t != a2:
            w0 += J[0, t] * dq[t]
            w1 += J[1, t] * dq[t]
            w2 += J[2, t] * dq[t]
    return w0, w1, w2


@njit
def ankle_damping_feedforward(tau, w_base, J, ankles, dq, b):
    """tau[ankles] += b dq_hold (N m): the torque the ankle's passive damper (``sim.ankle_damping``, b in
    N m s/rad) takes from the joints at the rates dq_hold that hold the sole still in the world.

    J (6 x n) is the sole's Jacobian ([angular; linear], joint columns), ``ankles`` its three ankle joints,
    w_base (rad/s) the base's world angular velocity and dq (rad/s) the joint rates. The shank (the body
    before the ankle) turns at w_s = w_base + sum over the other joints of J_w dq; dq_hold solves
    J_a dq_hold = -w_s, J_a the ankle columns' angular rows (3 x 3). With it the damper's torque
    b (dq_hold - dq) = -b J_a^-1 w_sole acts on the sole's world rate instead of its rate relative to the
    shank: a swing sole is no longer dragged along by the swinging shank, and a stance sole's centre of
    pressure is not moved by b |w_s| / f_z. The term reads the shank's rates, not the sole's own, so it does not
    undo the implicit damping of the sole's fast modes. Nothing for a singular J_a.

    Differs from the paper: its model has no ankle damper (a model departure, docs/walking.md).
    """
    a0, a1, a2 = ankles[0], ankles[1], ankles[2]
    w0, w1, w2 = shank_rate(w_base, J, a0, a1, a2, dq)
    c00, c01, c02, c10, c11, c12, c20, c21, c22, det = ankle_adjugate(J, a0, a1, a2)
    if abs(det) < 1e-9:
        return
    s = -b / det
    tau[a0] += s * (c00 * w0 + c01 * w1 + c02 * w2)
    tau[a1] += s * (c10 * w0 + c11 * w1 + c12 * w2)
    tau[a2] += s * (c20 * w0 + c21 * w1 + c22 * w2)
