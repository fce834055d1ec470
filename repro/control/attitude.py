"""Orientation PD terms: the torso attitude of eq. 24 and the pelvis (base) attitude hold.

Both compute a desired moment M = -K_P e - K_D (w - w_des) (world frame, N m) from the
rotation-vector error e of a body and map it to joint torques tau = +-J_w^T M through the joint
columns of an angular Jacobian. The kernels are ``attitude_moment``, ``torso_attitude_torques`` and
``pelvis_attitude_torques``; ``ankle_sole_bound`` holds each supporting ankle's roll and pitch torque to what its sole
can give, ``ankle_yaw_bound`` its yaw moment to what the sole's friction gives (departures).
"""
from __future__ import annotations

import math

import numpy as np

from repro.control.rotations import rotation_vector_error, rpy_matrix
from repro.control.torque import ankle_adjugate, point_jacobian, shank_rate
from repro.jit import njit


@njit
def attitude_moment(R, w, rpy_des, w_des, kp, kd, axes):
    """M = axes * (-K_P e - K_D (w - w_des)) in the world frame (N m, a 3-tuple), e the rotation vector of R
    against the roll-pitch-yaw ``rpy_des`` (``rotation_vector_error``).

    ``R`` the body's rotation (its rows; a 4 x 4 transform works), ``w``, ``w_des`` world-frame angular
    velocities (rad/s, the first three entries read); ``kp`` [N m/rad], ``kd`` [N m s/rad] scalars;
    ``axes`` masks world axes (roll x, pitch y, yaw z) that are not controlled.
    """
    e = rotation_vector_error(R, rpy_matrix(rpy_des[0], rpy_des[1], rpy_des[2]))
    return (axes[0] * (-kp * e[0] - kd * (w[0] - w_des[0])), axes[1] * (-kp * e[1] - kd * (w[1] - w_des[1])),
            axes[2] * (-kp * e[2] - kd * (w[2] - w_des[2])))


@njit
def torso_attitude_torques(tau, J_hat, torso, M):
    """tau_A of eq. 24 (N m), added to tau[torso]: J_w^T M, J_w the HAT's angular Jacobian (J_hat[:3], joint columns).

    Differs from the paper: eq. 24 writes the PD on the torso angles phi; we take phi as the
    HAT's world orientation and apply the PD moment M (``attitude_moment``) through the torso joints
    (a local feedback, exactly eq. 24 when the pelvis is level). The reaction -M acts on the pelvis.
    With ``controller.attitude.yaw: pelvis`` (``tick_torques``) the yaw reference and rate are the
    pelvis's plus the scenario's: in yaw the PD is then on the torso's yaw relative to the base.
    """
    for t in torso:
        tau[t] += J_hat[0, t] * M[0] + J_hat[1, t] * M[1] + J_hat[2, t] * M[2]


@njit
def foot_load(f_S, nc, f):
    """The f-th supporting foot's vertical load -sum f_zS over its nc corners (rows nc f .. nc f + nc of f_S),
    clipped at 0 (N)."""
    fz = 0.0
    for j in range(nc * f, nc * f + nc):
        fz += f_S[j, 2]
    return max(-fz, 0.0)


@njit
def sole_cop(f_S, points, nc, f, load):
    """(x, y, z) (m, world): the centre of pressure of the f-th supporting foot's distributed forces (rows nc f ..
    nc f + nc of f_S and ``points``), their normal loads -f_zSj over ``load`` (N, > 0) weighting the points."""
    cx = cy = cz = 0.0
    for j in range(nc * f, nc * f + nc):
        w = -f_S[j, 2]
        cx, cy, cz = cx + w * points[j, 0], cy + w * points[j, 1], cz + w * points[j, 2]
    return cx / load, cy / load, cz / load


@njit
def sole_room(f_S, points, T, nc, f, load, M0, M1):
    """s in [0, 1] (1): the largest share of the roll and pitch moment (M0, M1) (N m, world) that the f-th supporting
    foot (rows nc f .. nc f + nc of f_S and ``points``, its sole's transform T) can take from the pelvis hold with the
    centre of pressure that moment asks still on its sole.

    A moment M applied to the pelvis through a leg whose foot stands still is taken by the ground under that foot:
    its normal force F_z = ``load`` (N) moves from the centre of pressure c of the foot's distributed forces f_S by
    d = (-M_y, M_x) / F_z (the ground's moment about the ankle, d x F_z e_z, equals M). Past the sole's edge the ground
    cannot supply it and the sole tips about that edge. s is the largest fraction of d that keeps c + s d within the
    sole's corners (the box of their coordinates in the sole's frame); 0 when the foot carries no load or c is off its
    sole already.
    """
    if load <= 0.0:
        return 0.0
    cx, cy, cz = sole_cop(f_S, points, nc, f, load)
    cx, cy, cz = cx - T[0, 3], cy - T[1, 3], cz - T[2, 3]
    dx, dy = -M1 / load, M0 / load
    s = 1.0
    for a in range(2):  # the sole frame's x (heel to toe) and y
        c = T[0, a] * cx + T[1, a] * cy + T[2, a] * cz
        d = T[0, a] * dx + T[1, a] * dy
        lo, hi = np.inf, -np.inf
        for j in range(nc * f, nc * f + nc):
            x = T[0, a] * (points[j, 0] - T[0, 3]) + T[1, a] * (points[j, 1] - T[1, 3]) + T[2, a] * (points[j, 2] - T[2, 3])
            lo, hi = min(lo, x), max(hi, x)
        room = hi - c if d > 0.0 else c - lo
        if d != 0.0:
            s = min(s, max(room, 0.0) / abs(d))
    return s


@njit
def sole_force_torque(J, T, points, f_S, j0, nc, i):
    """Joint i's torque (N m) that puts the forces f_S[j0:j0 + nc] on the ground at the sole's points: sum_j J_p^T f_j,
    J_p = J_v - [r]x J_w at r = p_j - o (J, T the sole's Jacobian and transform), without eq. 12's CoM term."""
    t = 0.0
    for j in range(j0, j0 + nc):
        jx, jy, jz = point_jacobian(J, i, points[j, 0] - T[0, 3], points[j, 1] - T[1, 3], points[j, 2] - T[2, 3])
        t += jx * f_S[j, 0] + jy * f_S[j, 1] + jz * f_S[j, 2]
    return t


@njit
def leg_moment(tau, J, T, points, f_S, nc, f, a, damper, w_base, dq):
    """(ok, M_x, M_y, M_z): the moment (N m, world) that the f-th supporting leg's ankle torques put on the pelvis
    beyond what its distributed forces f_S need, M = -J_a^-T (tau_a - tau_a,f_S - b q'_hold) (``ankle_sole_bound``);
    J, T its sole's Jacobian and transform, ``a`` its ankle joints (yaw, pitch, roll), ``damper`` b (N m s/rad) the
    passive ankle damper counted at the rates that hold the sole still (0: not counted). ok is False (and M zero) when
    the ankle's angular Jacobian is singular."""
    c00, c01, c02, c10, c11, c12, c20, c21, c22, det = ankle_adjugate(J, a[0], a[1], a[2])
    if abs(det) < 1e-9:
        return False, 0.0, 0.0, 0.0
    b0 = b1 = b2 = 0.0  # the passive damper's torque -b dq_hold at the rates that hold the sole still
    if damper > 0.0:
        w0, w1, w2 = shank_rate(w_base, J, a[0], a[1], a[2], dq)
        h0, h1, h2 = c00 * w0 + c01 * w1 + c02 * w2, c10 * w0 + c11 * w1 + c12 * w2, c20 * w0 + c21 * w1 + c22 * w2
        b0, b1, b2 = damper * h0 / det, damper * h1 / det, damper * h2 / det
    d0 = tau[a[0]] - sole_force_torque(J, T, points, f_S, nc * f, nc, a[0]) + b0  # tau_a - tau_a,f_S - b dq_hold
    d1 = tau[a[1]] - sole_force_torque(J, T, points, f_S, nc * f, nc, a[1]) + b1
    d2 = tau[a[2]] - sole_force_torque(J, T, points, f_S, nc * f, nc, a[2]) + b2
    # M = -J_a^-T d, J_a^-T = adj^T / det
    return (True, -(c00 * d0 + c10 * d1 + c20 * d2) / det, -(c01 * d0 + c11 * d1 + c21 * d2) / det,
            -(c02 * d0 + c12 * d1 + c22 * d2) / det)


@njit
def ankle_sole_bound(tau, J_feet, support, f_S, nc, points, T_feet, ankles, damper, w_base, dq):
    """Each supporting ankle's roll and pitch torque within what its sole holds (``controller.ankle_bound``, a
    departure): tau (N m) changed in place; returns the roll and pitch moment (N m, world) left out, summed over the feet.

    A light sole standing still carries to the ground whatever moment its ankle joints put on it. The part the
    distributed forces f_S need is their moment through the corners' Jacobians (``sole_force_torque``: J_p =
    J_v - [r]x J_w on the ankle columns, eq. 12's CoM term left out). The rest of the ankle torques tau_a comes from
    every other term of the tick (the pelvis hold, eq. 12's damping and CoM term, the swing's compensation) and, with
    ``damper`` b > 0 (N m s/rad, ``controller.ankle_bound.damper``), from the passive damper at the ankle rates that
    hold the sole still, -b q'_hold (``shank_rate``; not at the measured rates, whose damping of a tipping sole it
    would undo). It is the moment M = -J_a^-T (tau_a - tau_a,f_S - b q'_hold) that the leg puts on the pelvis, J_a
    the sole's angular Jacobian on the ankle columns. The ground supplies it by moving the centre of pressure of f_S
    by d = (-M_y, M_x) / F_z (``sole_room``); past the sole's edge the sole would tip. The share 1 - s that does not
    fit is taken out of the whole leg, tau += J_w^T (1 - s) (M_x, M_y, 0): the leg no longer puts it on the pelvis,
    and the ankle's torque is that of a centre of pressure on the sole's edge. The yaw moment is kept.
    """
    e0 = e1 = 0.0
    for f in range(len(support)):
        load = foot_load(f_S, nc, f)  # an unloaded sole takes no moment (sole_room: s = 0)
        k = support[f]
        J = J_feet[k]
        ok, M0, M1, _ = leg_moment(tau, J, T_feet[k], points, f_S, nc, f, ankles[k], damper, w_base, dq)
        if not ok:
            continue
        s = sole_room(f_S, points, T_feet[k], nc, f, load, M0, M1)
        if s < 1.0:
            x0, x1 = (1.0 - s) * M0, (1.0 - s) * M1
            for i in range(tau.shape[0]):
                tau[i] = tau[i] + J[0, i] * x0 + J[1, i] * x1
            e0, e1 = e0 + x0, e1 + x1
    return e0, e1


@njit
def sole_yaw_room(f_S, points, nc, f, load, mu):
    """N m: the yaw moment the f-th supporting foot's sole can still take by friction (rows nc f .. nc f + nc of f_S
    and ``points``): sum_j rho_j sqrt((mu n_j)^2 - |t_j|^2), n_j = -f_zSj its corners' normal loads, t_j their
    horizontal forces (what f_S already asks of their friction), rho_j their horizontal distances from f_S's centre
    of pressure, ``mu`` the Coulomb coefficient the controller assumes. A couple about the centre of pressure turns
    each corner's friction force perpendicular to rho_j; past this sum a sole standing still starts to spin. 0 when
    the foot carries no load."""
    if load <= 0.0:
        return 0.0
    cx, cy, _ = sole_cop(f_S, points, nc, f, load)
    room = 0.0
    for j in range(nc * f, nc * f + nc):
        n = max(-f_S[j, 2], 0.0)
        free = (mu * n) ** 2 - (f_S[j, 0] ** 2 + f_S[j, 1] ** 2)
        if free > 0.0:
            room += math.sqrt((points[j, 0] - cx) ** 2 + (points[j, 1] - cy) ** 2) * math.sqrt(free)
    return room


@njit
def ankle_yaw_bound(tau, J_feet, support, f_S, nc, points, T_feet, ankles, mu, damper, w_base, dq):
    """Each supporting ankle's yaw moment within what its sole's friction holds (``controller.yaw.sole_bound``, a
    departure): tau (N m) changed in place; returns the yaw moment (N m, world) left out, summed over the feet.

    As ``ankle_sole_bound`` for roll and pitch (``leg_moment``, the passive damper ``damper`` counted as there): the
    part of the ankle torques tau_a that f_S needs is their moment through the corners' Jacobians; the rest is the
    moment M the leg puts on the pelvis, which a sole standing still must get from the ground. The ground's yaw
    moment is friction: at most ``sole_yaw_room`` beyond what f_S already uses. The part of M_z past it,
    x = M_z - sign(M_z) room, is taken out of the whole leg, tau += J_w^T (0, 0, x): the sole is not asked to spin.
    Roll and pitch are kept.
    """
    e2 = 0.0
    for f in range(len(support)):
        load = foot_load(f_S, nc, f)
        k = support[f]
        J = J_feet[k]
        ok, _, _, M2 = leg_moment(tau, J, T_feet[k], points, f_S, nc, f, ankles[k], damper, w_base, dq)
        if not ok:
            continue
        room = sole_yaw_room(f_S, points, nc, f, load, mu)
        if abs(M2) > room:
            x2 = M2 - room if M2 > 0.0 else M2 + room
            for i in range(tau.shape[0]):
                tau[i] = tau[i] + J[2, i] * x2
            e2 += x2
    return e2


@njit
def pelvis_attitude_torques(tau, J_feet, support, f_S, nc, M, bound, points, T_feet):
    """tau -= sum_f w_f J_w,f^T M (N m): the moment M applied to the pelvis through the supporting legs.

    With a foot fixed on the ground, a leg's joint rates q' turn the pelvis at w = -J_w q', J_w
    the foot's angular Jacobian with the base held fixed (J_feet[support[f], :3], joint columns); by
    virtual work the torques -J_w^T M apply M to the pelvis. The moment is shared between the
    supporting feet by their vertical loads (``foot_load`` of the contact forces f_S, nc corners per
    sole): w_f = load_f / sum, equal shares when no foot carries any.

    Differs from the paper: nothing in eqs. 12-13 or 24 holds the base orientation (Sec. III-E
    only says contact forces can make moments); without this term the pelvis drifts, measured
    up to about 1 rad in a squat (shared/DART_NOTES.md). Switch it off with
    ``controller.pelvis.enabled: false``.

    ``bound`` (``controller.pelvis.sole_bound``, a departure): each foot's share of the roll and pitch moment is
    scaled by ``sole_room`` (the support points ``points`` and the soles' transforms ``T_feet``), so that the hold
    asks no foot for a centre of pressure off its sole; the yaw moment is kept. Returns the roll and pitch moment
    (N m, world) the soles were not asked for, sum_f w_f (1 - s_f) M (zeros unbounded).
    """
    n = tau.shape[0]
    wsum = 0.0
    for f in range(len(support)):
        wsum += foot_load(f_S, nc, f)
    e0 = e1 = 0.0
    for f in range(len(support)):
        load = foot_load(f_S, nc, f)
        w = load / wsum if wsum > 0 else 1.0 / len(support)
        J = J_feet[support[f]]
        if bound:
            s = sole_room(f_S, points, T_feet[support[f]], nc, f, load, w * M[0], w * M[1])
            m0, m1, m2 = w * (s * M[0]), w * (s * M[1]), w * M[2]
            for i in range(n):
                tau[i] = tau[i] - (J[0, i] * m0 + J[1, i] * m1 + J[2, i] * m2)
            e0, e1 = e0 + (w * M[0] - m0), e1 + (w * M[1] - m1)
        else:
            for i in range(n):
                tau[i] = tau[i] - w * (J[0, i] * M[0] + J[1, i] * M[1] + J[2, i] * M[2])
    return e0, e1
