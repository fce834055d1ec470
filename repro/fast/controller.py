"""The paper's controller in numba: ``Controller.compute`` without dartpy or allocation.

``repro.control.controller.Controller`` is the reference; ``tick`` computes its layers, in its
order, from the kinematic state given as arrays (``CompiledController.sense`` lists them):
eq. 23 CoM PD (NaN axes off; plus M r_C,des'' with ``controller.com.feedforward``), eq. 13 with
its fz_min bound, eq. 14 at the floating points of one foot (``swing_gains``: scalars or per
axis), eq. 15 (``controller.swing.compensate``) and the bound again, the support polygon (convex
hull of the supporting corners), the ZMP truncated to it (footnote 2, shrunk by
``controller.gaf.zmp_margin``) and the balance layer's ZMP before eq. 15, eqs. 10-11, the
eq. 19 heading and eq. 20 swing moments as eq. 21's couple, eq. 12 plus J_F^T f_F and the
swing-sole attitude through the ankle (``ft.flat``, ``controller.swing.attitude_kp/kd``),
eq. 24 and the pelvis hold.

``tick`` is the whole tick with eq. 10's distribution (pinv); ``tick_forces`` and ``tick_torques``
are its two parts, before and after ``distribute``, between which ``controller.distribution: qp``
runs the QP in Python (daqp). Floating points on at most one foot (the squat, stand_push, reach, walking,
hopping, running); the flight branch (no support, or no vertical push) as ``Controller.compute``'s.
Not bit-identical to numpy: (A_z A_z^T)^-1 is the closed-form inverse
(LAPACK's LU in Python), the products' sums run in a fixed order (BLAS's may differ or use FMA),
math's acos/atan2 for numpy's; tests/test_compiled_controller.py holds every output to the
Python controller at rounding level. Division by zero gives inf or NaN, as numpy's
(``error_model="numpy"``). A tick costs about 1 us called from compiled code (the Python one 250 us).
"""
from __future__ import annotations

import math

import dartpy
import numba
import numpy as np
from numpy.linalg import LinAlgError

from repro.schema import ControllerCfg
from repro.control.controller import Command, joint_damping, swing_gains
from repro.control.qp import QpWorkspace, distribute
from repro.model.robot import N_BASE, SIDES, Robot
from repro.sim.ground import GROUND_Z



def layout(**sizes: int) -> tuple[int, ...]:
    """The start of each named field of a flat vector, in the order given, then the vector's length.

    ``layout(com=3, yaw=1)`` is (0, 3, 4). The compiled functions read the starts as module
    constants, so one field's size is written once and no offset is counted by hand.
    """
    starts, o = [], 0
    for n in sizes.values():
        starts.append(o)
        o += n
    return (*starts, o)


# refs: the References of one tick as a vector (m, m/s, m/s^2, rad, rad/s, rad)
R_COM, R_VEL, R_ACC, R_RPY, R_RATE, R_YAW, N_REFS = layout(com=3, vel=3, acc=3, rpy=3, rate=3, yaw=1)
# par: the controller config as a vector (flags 0.0 / 1.0), filled by CompiledController.__init__
(P_KP, P_KD, P_MASS, P_FZ_MIN, P_MARGIN, P_ATT_KP, P_ATT_KD, P_PELVIS, P_PEL_KP, P_PEL_KD, P_PEL_AXES,
 P_HEADING, P_YAW_KP, P_YAW_KD, P_FEEDFORWARD, P_SW_KP, P_SW_KD, P_SW_ATT_KP, P_SW_ATT_KD, P_COMPENSATE,
 P_YAW_SWING, N_PAR) = layout(kp=3, kd=3, mass=1, fz_min=1, margin=1, att_kp=1, att_kd=1, pelvis=1, pel_kp=1,
                              pel_kd=1, pel_axes=3, heading=1, yaw_kp=1, yaw_kd=1, feedforward=1, sw_kp=3, sw_kd=3,
                              sw_att_kp=1, sw_att_kd=1, compensate=1, yaw_swing=1)
# floating: the floating body of one tick as ints (its foot, 0 left / 1 right, or -1: none; its
# point count k; the flat flag); flo (3 x c x 3): its points in the foot frame, targets, target rates
FL_FOOT, FL_K, FL_FLAT = 0, 1, 2
GRAVITY_Z = -9.81  # m/s^2, repro.control.gaf.GRAVITY[2]
MAX_POINTS = 8  # two soles of 4 corners
WORLD = dartpy.dynamics.Frame.World()


@numba.njit(cache=True, error_model="numpy")
def _rpy_matrix(r, p, y):
    """``matrix_from_rpy``: R = Rz(yaw) Ry(pitch) Rx(roll), rows as tuples."""
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return ((cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr),
            (sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr),
            (-sp, cp * sr, cp * cr))


@numba.njit(cache=True, error_model="numpy")
def _dot3(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@numba.njit(cache=True, error_model="numpy")
def _attitude_moment(R, w, rpy_des, w_des, kp, kd, axes):
    """``attitude_moment``: axes * (-kp e - kd (w - w_des)), N m, e the ``rotation_error`` of R against rpy_des."""
    D = _rpy_matrix(rpy_des[0], rpy_des[1], rpy_des[2])
    R0, R1, R2 = R[0], R[1], R[2]  # E = R D^T: E_ij = R_i . D_j
    c = min(max((_dot3(R0, D[0]) + _dot3(R1, D[1]) + _dot3(R2, D[2]) - 1.0) / 2.0, -1.0), 1.0)
    angle = math.acos(c)
    s = 0.5 if angle < 1e-9 else angle / (2.0 * math.sin(angle))
    e = ((_dot3(R2, D[1]) - _dot3(R1, D[2])) * s, (_dot3(R0, D[2]) - _dot3(R2, D[0])) * s,
         (_dot3(R1, D[0]) - _dot3(R0, D[1])) * s)
    return (axes[0] * (-kp * e[0] - kd * (w[0] - w_des[0])), axes[1] * (-kp * e[1] - kd * (w[1] - w_des[1])),
            axes[2] * (-kp * e[2] - kd * (w[2] - w_des[2])))


@numba.njit(cache=True, error_model="numpy")
def _point(T, c):
    """``points_world`` of one point c (body frame) of the body at T (4 x 4): R c + o, m."""
    return (c[0] * T[0, 0] + c[1] * T[0, 1] + c[2] * T[0, 2] + T[0, 3], c[0] * T[1, 0] + c[1] * T[1, 1] + c[2] * T[1, 2]
            + T[1, 3], c[0] * T[2, 0] + c[1] * T[2, 1] + c[2] * T[2, 2] + T[2, 3])


@numba.njit(cache=True, error_model="numpy")
def _add_points_jt(tau, J, Jc, rx, ry, rz, fx, fy, fz):
    """tau += J_p^T f for one body point at r = p - o from the origin of the body (T, J): J_p = J_v - [r]x J_w - J_C."""
    for i in range(tau.shape[0]):
        jx = J[3, i] - (-rz * J[1, i] + ry * J[2, i]) - Jc[0, i]
        jy = J[4, i] - (rz * J[0, i] - rx * J[2, i]) - Jc[1, i]
        jz = J[5, i] - (-ry * J[0, i] + rx * J[1, i]) - Jc[2, i]
        tau[i] += jx * fx + jy * fy + jz * fz


@numba.njit(cache=True, error_model="numpy")
def _turn(hull, k, px, py):
    """The cross product of support.py's ``half``: > 0 when hull[k-2], hull[k-1], p turn left."""
    return ((hull[k - 1, 0] - hull[k - 2, 0]) * (py - hull[k - 2, 1])
            - (hull[k - 1, 1] - hull[k - 2, 1]) * (px - hull[k - 2, 0]))


@numba.njit(cache=True, error_model="numpy")
def _convex_hull(points, alpha, pts, hull):
    """``convex_hull`` of points[:alpha] (x, y) into hull (counter-clockwise); returns its vertex count.

    pts (alpha x 2) receives the distinct points sorted by (x, y); hull needs 2 alpha rows.
    """
    m = 0
    for j in range(alpha):  # insertion sort, exact duplicates dropped (the set of support.py)
        x, y = points[j, 0], points[j, 1]
        dup = False
        for i in range(m):
            dup = dup or (pts[i, 0] == x and pts[i, 1] == y)
        if dup:
            continue
        i = m
        while i > 0 and (x < pts[i - 1, 0] or (x == pts[i - 1, 0] and y < pts[i - 1, 1])):
            pts[i, 0], pts[i, 1] = pts[i - 1, 0], pts[i - 1, 1]
            i -= 1
        pts[i, 0], pts[i, 1] = x, y
        m += 1
    if m <= 2:
        hull[:m] = pts[:m]
        return m
    k = 0  # Andrew's monotone chain, the upper half continuing in place: lower[:-1] + upper[:-1]
    for i in range(m):
        while k >= 2 and _turn(hull, k, pts[i, 0], pts[i, 1]) <= 0:
            k -= 1
        hull[k, 0], hull[k, 1] = pts[i, 0], pts[i, 1]
        k += 1
    lower = k
    for i in range(m - 2, -1, -1):
        while k > lower and _turn(hull, k, pts[i, 0], pts[i, 1]) <= 0:
            k -= 1
        hull[k, 0], hull[k, 1] = pts[i, 0], pts[i, 1]
        k += 1
    return k - 1


@numba.njit(cache=True, error_model="numpy")
def _shrink(hull, k, margin):
    """``shrink_polygon`` in place: scaled towards the vertex mean so its edges move in by about margin (m)."""
    if margin <= 0 or k < 3:
        return
    cx, cy = 0.0, 0.0
    for i in range(k):
        cx += hull[i, 0]
        cy += hull[i, 1]
    cx, cy = cx / k, cy / k
    r = math.inf
    for i in range(k):
        r = min(r, math.sqrt((hull[i, 0] - cx) ** 2 + (hull[i, 1] - cy) ** 2))
    s = max(0.0, 1.0 - margin / max(r, 1e-9))
    for i in range(k):
        hull[i, 0], hull[i, 1] = cx + (hull[i, 0] - cx) * s, cy + (hull[i, 1] - cy) * s


@numba.njit(cache=True, error_model="numpy")
def _project(px, py, hull, k):
    """``project_to_polygon``: the point itself when ``inside_polygon``, else the nearest point of the edges."""
    inside = k >= 3
    for i in range(k):
        b = (i + 1) % k
        inside = inside and ((hull[b, 0] - hull[i, 0]) * (py - hull[i, 1])
                             - (hull[b, 1] - hull[i, 1]) * (px - hull[i, 0])) >= 0.0
    if inside:
        return px, py
    best, zx, zy = math.inf, math.nan, math.nan
    for i in range(k):  # first minimum wins, as np.argmin
        b = (i + 1) % k
        ax, ay = hull[i, 0], hull[i, 1]
        abx, aby = hull[b, 0] - ax, hull[b, 1] - ay
        t = min(max(((px - ax) * abx + (py - ay) * aby) / max(abx * abx + aby * aby, 1e-300), 0.0), 1.0)
        cx, cy = ax + t * abx, ay + t * aby
        d = (cx - px) ** 2 + (cy - py) ** 2
        if d < best:
            best, zx, zy = d, cx, cy
    return zx, zy


@numba.njit(cache=True, error_model="numpy")
def _load(f_S, nc, f):
    """The f-th supporting foot's vertical load -sum f_zS over its corners, clipped at 0 (N)."""
    fz = 0.0
    for j in range(nc * f, nc * f + nc):
        fz += f_S[j, 2]
    return max(-fz, 0.0)


@numba.njit(cache=True, error_model="numpy")
def tick(r_C, v_C, Jc, T_feet, J_feet, V_feet, R_pel, w_pel, R_hat, w_hat, J_hat, dq, support, floating, refs, flo,
         tau_a, corners, par, damping, torso, ankles, tau, f_P, zmp_des, zmp_raw, zmp_balance, f_S, f_F, points, work):
    """One control tick of ``Controller.compute`` with eq. 10's distribution (pinv); writes the outputs, returns
    (alpha, tau_z): ``tick_forces`` then ``tick_torques``.

    Inputs (world frame, DART's conventions, n actuated joints, Jacobians' joint columns only):
    r_C, v_C (3) CoM and its velocity; Jc (3 x n) CoM Jacobian; T_feet (2 x 4 x 4), J_feet
    (2 x 6 x n, [angular; linear] at the body origin) and V_feet (2 x 6, [w; v of the origin]) of
    the left and right foot; R_pel, w_pel and R_hat, w_hat, J_hat (6 x n) of the pelvis and the
    HAT; dq (n) joint rates; support: indices of the supporting feet (0 left, 1 right) in
    refs.support's order (empty: flight); floating (FL_*) and flo: the floating foot, if any; tau_a (n) eq. 12's
    tau_a (``References.joint_torque``, zeros when None); refs (N_REFS) and
    par (N_PAR) laid out by the R_* and P_* offsets; corners (2 x c x 3) the soles' corners in the
    foot frame; damping (n) the diagonal of D; torso the torso joints' indices; ankles (2 x 3)
    each foot's ankle joints.
    Outputs: tau (n), f_P (3) after truncation, zmp_des, zmp_raw, zmp_balance (2), f_S and points
    (their first alpha = c len(support) rows of MAX_POINTS x 3), f_F (its first k rows of c x 3);
    work (3 MAX_POINTS x 2) is scratch.
    """
    alpha, tau_z = tick_forces(r_C, v_C, T_feet, V_feet, R_pel, w_pel, support, floating, refs, flo, corners, par,
                               f_P, zmp_des, zmp_raw, zmp_balance, f_S, f_F, points, work)
    tick_torques(Jc, T_feet, J_feet, V_feet, R_pel, w_pel, R_hat, w_hat, J_hat, dq, support, floating, refs, flo,
                 tau_a, corners.shape[1], par, damping, torso, ankles, tau, f_S, f_F, points)
    return alpha, tau_z


@numba.njit(cache=True, error_model="numpy")
def tick_forces(r_C, v_C, T_feet, V_feet, R_pel, w_pel, support, floating, refs, flo, corners, par, f_P, zmp_des,
                zmp_raw, zmp_balance, f_S, f_F, points, work):
    """``Controller.compute`` up to ``distribute``: eqs. 23, 13, 14-15, the truncation, eqs. 10-11 and the yaw
    forces of eqs. 19-21 in f_S; returns (alpha, tau_z). Arguments as ``tick``'s."""
    nc = corners.shape[1]
    mass = par[P_MASS]
    for a in range(3):  # eq. 23, NaN axes not controlled (not damped); eq. 13
        e = 0.0 if math.isnan(refs[R_COM + a]) else r_C[a] - refs[R_COM + a]
        de = 0.0 if math.isnan(refs[R_VEL + a]) else v_C[a] - refs[R_VEL + a]
        f_u = -par[P_KP + a] * e - par[P_KD + a] * de
        if par[P_FEEDFORWARD] != 0.0:  # np.nan_to_num: NaN -> 0 (references are finite otherwise)
            f_u = f_u + mass * (0.0 if math.isnan(refs[R_ACC + a]) else refs[R_ACC + a])
        f_P[a] = mass * (GRAVITY_Z if a == 2 else 0.0) - f_u
    f_P[2] = min(f_P[2], -par[P_FZ_MIN])

    # eq. 14: f_F = -K_PF (r_F - r_F,des) - K_DF (r_F' - r_F,des') at the floating foot's k points
    ff = floating[FL_FOOT]
    kf = floating[FL_K] if ff >= 0 else 0
    for j in range(kf):
        T, V = T_feet[ff], V_feet[ff]
        p = _point(T, flo[0, j])
        dx, dy, dz = p[0] - T[0, 3], p[1] - T[1, 3], p[2] - T[2, 3]
        v = (V[3] + (V[1] * dz - V[2] * dy), V[4] + (V[2] * dx - V[0] * dz), V[5] + (V[0] * dy - V[1] * dx))
        for a in range(3):
            f_F[j, a] = -par[P_SW_KP + a] * (p[a] - flo[1, j, a]) - par[P_SW_KD + a] * (v[a] - flo[2, j, a])
    fb0, fb1, fb2 = f_P[0], f_P[1], f_P[2]  # the balance layer's GAF
    if par[P_COMPENSATE] != 0.0 and kf > 0:  # eq. 15: f_P - sum_j f_Fj, its vertical bounded again
        for a in range(3):
            s = 0.0
            for j in range(kf):
                s += f_F[j, a]
            f_P[a] = f_P[a] - s
        f_P[2] = min(f_P[2], -par[P_FZ_MIN])
    compensated = f_P[0] != fb0 or f_P[1] != fb1 or f_P[2] != fb2

    alpha = 0  # the supporting corners in the world
    for k in support:
        for j in range(nc):
            points[alpha, 0], points[alpha, 1], points[alpha, 2] = _point(T_feet[k], corners[k, j])
            alpha += 1
    if alpha == 0 or not f_P[2] < 0.0:  # flight branch (Controller.compute): no support or no push, no force
        for a in range(3):
            f_P[a] = 0.0
        for a in range(2):
            zmp_raw[a], zmp_des[a], zmp_balance[a] = np.nan, np.nan, np.nan
        for j in range(alpha):
            for a in range(3):
                f_S[j, a] = 0.0
        return alpha, 0.0

    # footnote 2: the ZMP of f_P, truncated to the (shrunk) support polygon, f_P recomputed
    hull = work[MAX_POINTS:]
    nh = _convex_hull(points, alpha, work[:MAX_POINTS], hull)
    _shrink(hull, nh, par[P_MARGIN])
    h = r_C[2] - GROUND_Z
    for a in range(2):
        zmp_raw[a] = r_C[a] + h * f_P[a] / (-f_P[2])
    zmp_des[0], zmp_des[1] = _project(zmp_raw[0], zmp_raw[1], hull, nh)
    if abs(zmp_des[0] - zmp_raw[0]) > 1e-12 or abs(zmp_des[1] - zmp_raw[1]) > 1e-12:
        for a in range(2):
            f_P[a] = (zmp_des[a] - r_C[a]) * (-f_P[2]) / h
    if compensated:  # the balance layer's ZMP: that of the GAF before eq. 15, truncated
        zmp_balance[0], zmp_balance[1] = _project(r_C[0] + h * fb0 / (-fb2), r_C[1] + h * fb1 / (-fb2), hull, nh)
    else:
        zmp_balance[:] = zmp_des

    # eqs. 10-11: f_S,j = w_j f_P, w = A_z^T (A_z A_z^T)^-1 [x_P, y_P, 1]^T
    sxx = sxy = syy = sx = sy = 0.0
    for j in range(alpha):
        x, y = points[j, 0], points[j, 1]
        sxx, sxy, syy, sx, sy = sxx + x * x, sxy + x * y, syy + y * y, sx + x, sy + y
    c00, c01, c02 = syy * alpha - sy * sy, sx * sy - sxy * alpha, sxy * sy - syy * sx  # cofactors (symmetric)
    c11, c12, c22 = sxx * alpha - sx * sx, sxy * sx - sxx * sy, sxx * syy - sxy * sxy
    det = sxx * c00 + sxy * c01 + sx * c02
    if det == 0.0:
        raise LinAlgError("Singular matrix")
    zx, zy = zmp_des[0], zmp_des[1]
    y0, y1, y2 = (c00 * zx + c01 * zy + c02) / det, (c01 * zx + c11 * zy + c12) / det, (c02 * zx + c12 * zy + c22) / det
    for j in range(alpha):
        w = points[j, 0] * y0 + points[j, 1] * y1 + y2
        for a in range(3):
            f_S[j, a] = w * f_P[a]

    tau_z = 0.0  # eqs. 19-20, added as eq. 21's couple B^# (-tau_z) about the corners' centroid
    if par[P_HEADING] != 0.0:
        yaw = math.atan2(R_pel[1, 0], R_pel[0, 0])  # rpy_from_matrix(R_pel)[2]
        tau_z += -par[P_YAW_KP] * ((yaw - refs[R_YAW] + math.pi) % (2 * math.pi) - math.pi) - par[P_YAW_KD] * w_pel[2]
    if par[P_YAW_SWING] != 0.0 and kf > 0:  # eq. 20, read on the robot: +sum (r_F - r_P) x f_F (repro.control.yaw)
        s = 0.0
        for j in range(kf):
            p = _point(T_feet[ff], flo[0, j])
            s += (p[0] - zmp_des[0]) * f_F[j, 1] - (p[1] - zmp_des[1]) * f_F[j, 0]
        tau_z += s
    if tau_z != 0.0:
        mx, my = 0.0, 0.0
        for j in range(alpha):
            mx += points[j, 0]
            my += points[j, 1]
        mx, my = mx / alpha, my / alpha
        bb = 0.0
        for j in range(alpha):
            bb += (points[j, 1] - my) ** 2
            bb += (points[j, 0] - mx) ** 2
        s = -tau_z / bb
        for j in range(alpha):
            f_S[j, 0] += -(points[j, 1] - my) * s
            f_S[j, 1] += (points[j, 0] - mx) * s
    return alpha, tau_z


@numba.njit(cache=True, error_model="numpy")
def tick_torques(Jc, T_feet, J_feet, V_feet, R_pel, w_pel, R_hat, w_hat, J_hat, dq, support, floating, refs, flo, tau_a,
                 nc, par, damping, torso, ankles, tau, f_S, f_F, points):
    """``Controller.compute`` after ``distribute``: tau of eq. 12 with the distributed f_S, J_F^T f_F and the sole
    attitude, eq. 24 and the pelvis hold weighted by f_S's vertical loads. nc corners per sole; else as ``tick``."""
    n = dq.shape[0]
    ff = floating[FL_FOOT]
    kf = floating[FL_K] if ff >= 0 else 0

    # eq. 12: tau = J_S^T f_S - D q' + tau_F, J_S,j = J_v - [r_j - o]x J_w - J_C per corner
    tau[:] = 0.0
    j = 0
    for k in support:
        T = T_feet[k]
        for _ in range(nc):
            _add_points_jt(tau, J_feet[k], Jc, points[j, 0] - T[0, 3], points[j, 1] - T[1, 3], points[j, 2] - T[2, 3],
                           f_S[j, 0], f_S[j, 1], f_S[j, 2])
            j += 1
    for i in range(n):
        tau[i] = tau[i] - damping[i] * dq[i]
    for j in range(kf):  # tau_F = J_F^T f_F (eq. 14's forces through the points' Jacobian relative to the CoM)
        T = T_feet[ff]
        p = _point(T, flo[0, j])
        _add_points_jt(tau, J_feet[ff], Jc, p[0] - T[0, 3], p[1] - T[1, 3], p[2] - T[2, 3], f_F[j, 0], f_F[j, 1],
                       f_F[j, 2])
    if kf > 0 and floating[FL_FLAT] != 0 and (par[P_SW_ATT_KP] > 0 or par[P_SW_ATT_KD] > 0):
        # the swing sole held level, zero yaw: J_w^T M through its ankle joints (a departure); R, w: T's
        # first three rows and columns, V's angular part
        M = _attitude_moment(T_feet[ff], V_feet[ff], (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), par[P_SW_ATT_KP],
                             par[P_SW_ATT_KD], (1.0, 1.0, 1.0))
        J = J_feet[ff]
        for t in ankles[ff]:
            tau[t] += J[0, t] * M[0] + J[1, t] * M[1] + J[2, t] * M[2]
    for i in range(n):  # eq. 12's tau_a
        tau[i] = tau[i] + tau_a[i]

    # eq. 24: torso attitude through the torso joints, tau_A = J_w,hat^T M (a NaN reference: off)
    if not (math.isnan(refs[R_RPY]) or math.isnan(refs[R_RPY + 1]) or math.isnan(refs[R_RPY + 2])):
        M = _attitude_moment(R_hat, w_hat, refs[R_RPY:R_RPY + 3], refs[R_RATE:R_RATE + 3], par[P_ATT_KP],
                             par[P_ATT_KD], (1.0, 1.0, 1.0))
        for t in torso:
            tau[t] += J_hat[0, t] * M[0] + J_hat[1, t] * M[1] + J_hat[2, t] * M[2]

    if par[P_PELVIS] != 0.0:  # pelvis hold: -J_w,foot^T M shared by the feet's vertical loads
        M = _attitude_moment(R_pel, w_pel, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), par[P_PEL_KP], par[P_PEL_KD],
                             par[P_PEL_AXES:P_PEL_AXES + 3])
        wsum = 0.0
        for f in range(len(support)):
            wsum += _load(f_S, nc, f)
        for f in range(len(support)):
            w = _load(f_S, nc, f) / wsum if wsum > 0 else 1.0 / len(support)
            J = J_feet[support[f]]
            for i in range(n):
                tau[i] = tau[i] - w * (J[0, i] * M[0] + J[1, i] * M[1] + J[2, i] * M[2])


class CompiledController:
    """``Controller(robot, cfg)`` with the compiled ``tick``: parameters and buffers made once.

    ``compute(kin, refs)`` returns tau, a buffer the next tick overwrites; ``kin`` is the tuple of
    ``tick``'s kinematic inputs (float64, C-contiguous: another layout compiles another
    specialisation), as ``sense`` reads them from DART. The diagnostics of the tick are the
    attributes f_P, zmp_des, zmp_raw, zmp_balance, tau_z and alpha with f_S[:alpha] and
    points[:alpha], f_F[:k] and qp; ``command`` copies them into a ``Command``. With
    ``controller.distribution: qp`` the QP runs in Python between ``tick_forces`` and
    ``tick_torques`` (``distribute``, on ``qp_workspace`` prepared as ``Controller``'s).
    """

    def __init__(self, robot: Robot, cfg: ControllerCfg):
        self.robot, self.cfg, n = robot, cfg, robot.n_joints
        c, g = cfg.com, robot.groups
        par = np.zeros(N_PAR)
        par[P_KP:P_KP + 3], par[P_KD:P_KD + 3] = (c.kp_xy, c.kp_xy, c.kp_z), (c.kd_xy, c.kd_xy, c.kd_z)
        par[[P_MASS, P_FZ_MIN, P_MARGIN]] = robot.mass, cfg.gaf.fz_min, cfg.gaf.zmp_margin
        par[[P_ATT_KP, P_ATT_KD]] = cfg.attitude.kp, cfg.attitude.kd
        par[[P_PELVIS, P_PEL_KP, P_PEL_KD]] = cfg.pelvis.enabled, cfg.pelvis.kp, cfg.pelvis.kd
        par[P_PEL_AXES:P_PEL_AXES + 3] = cfg.pelvis.axes
        par[[P_HEADING, P_YAW_KP, P_YAW_KD, P_FEEDFORWARD]] = cfg.yaw.heading, cfg.yaw.kp, cfg.yaw.kd, c.feedforward
        par[P_SW_KP:P_SW_KP + 3], par[P_SW_KD:P_SW_KD + 3] = swing_gains(cfg.swing)  # eq. 14, scalars broadcast
        s = cfg.swing
        par[[P_SW_ATT_KP, P_SW_ATT_KD, P_COMPENSATE, P_YAW_SWING]] = (s.attitude_kp, s.attitude_kd, s.compensate,
                                                                       cfg.yaw.compensate_swing)
        damping = joint_damping(robot, cfg.damping)
        corners = np.ascontiguousarray([robot.feet[s].corners_local for s in SIDES], dtype=float)
        ankles = np.array([[robot.joint_index(f"{s}_ankle_{a}") for a in ("yaw", "pitch", "roll")] for s in SIDES],
                          dtype=np.int64)
        # the arrays every tick reads, fixed for the run: the soles' corners, par, D, the torso and ankle joints
        self.fixed = (corners, par, damping, np.ascontiguousarray(g["torso"], dtype=np.int64), ankles)
        self._support = {s: np.array([SIDES.index(x) for x in s], dtype=np.int64)
                         for s in (("left", "right"), ("right", "left"), ("left",), ("right",), ())}
        self.foot_index = {robot.feet[s].body.getName(): k for k, s in enumerate(SIDES)}
        nc = corners.shape[1]
        self.refs, self.floating, self.flo = np.zeros(N_REFS), np.zeros(3, dtype=np.int64), np.zeros((3, nc, 3))
        self.tau_a = np.zeros(n)
        self.tau, self.f_P, self.zmp_des, self.zmp_raw, self.zmp_balance = (np.zeros(k) for k in (n, 3, 2, 2, 2))
        self.f_S, self.points, self.f_F = np.zeros((MAX_POINTS, 3)), np.zeros((MAX_POINTS, 3)), np.zeros((nc, 3))
        self.work = np.zeros((3 * MAX_POINTS, 2))
        self._out = (self.tau, self.f_P, self.zmp_des, self.zmp_raw, self.zmp_balance, self.f_S, self.f_F, self.points,
                     self.work)
        self.alpha, self.tau_z, self.qp = 0, 0.0, None
        self.qp_workspace = QpWorkspace()
        if cfg.distribution == "qp":  # as Controller.__init__: one sole's corners, or both soles'
            self.qp_workspace.prepare((nc, 2 * nc), cfg.qp)
        self._feet = [robot.feet[s].body for s in SIDES]
        self._pelvis, self._hat = robot.skel.getBodyNode(0), robot.skel.getBodyNode("hat")
        self.kin = (np.zeros(3), np.zeros(3), np.zeros((3, n)), np.zeros((2, 4, 4)), np.zeros((2, 6, n)),
                    np.zeros((2, 6)), np.zeros((3, 3)), np.zeros(3), np.zeros((3, 3)), np.zeros(3), np.zeros((6, n)),
                    np.zeros(n))

    def sense(self) -> tuple:
        """``self.kin`` filled from DART through ``Robot``'s kinematics, the arrays ``Controller.compute`` reads.

        r_C, v_C, Jc, T_feet, J_feet, V_feet, R_pel, w_pel, R_hat, w_hat, J_hat, dq, as in ``tick``.
        """
        r = self.robot
        r_C, v_C, Jc, T_feet, J_feet, V_feet, R_pel, w_pel, R_hat, w_hat, J_hat, dq = self.kin
        r_C[:], v_C[:], Jc[:] = r.com(), r.com_velocity(), r.com_jacobian_joints()
        for k, body in enumerate(self._feet):
            T_feet[k], J_feet[k] = r.world_transform(body), r.body_jacobian_joints(body)
            V_feet[k] = body.getSpatialVelocity(WORLD, WORLD)
        R_pel[:], w_pel[:] = r.rotation(self._pelvis), r.angular_velocity(self._pelvis)
        R_hat[:], w_hat[:] = r.rotation(self._hat), r.angular_velocity(self._hat)
        J_hat[:] = r.body_jacobian_joints(self._hat)
        dq[:] = r.velocities()[N_BASE:]
        return self.kin

    def pack_floating(self, floating, floating_buf, flo) -> None:
        """refs.floating into ``tick``'s floating (FL_*) and flo; ValueError for two bodies or more, or not a foot."""
        if not floating:
            floating_buf[FL_FOOT] = -1
            return
        if len(floating) > 1:
            names = ", ".join(ft.body_name for ft in floating)
            raise ValueError(f"floating points on {len(floating)} bodies ({names}): the compiled controller has one "
                             "floating foot")
        ft = floating[0]
        if ft.body_name not in self.foot_index:
            raise ValueError(f"floating points on {ft.body_name}: the compiled controller has a floating foot only")
        k = len(ft.points_local)
        flo[0, :k], flo[1, :k], flo[2, :k] = ft.points_local, ft.position, ft.velocity
        floating_buf[FL_FOOT], floating_buf[FL_K], floating_buf[FL_FLAT] = self.foot_index[ft.body_name], k, ft.flat

    def compute(self, kin: tuple, refs) -> np.ndarray:
        """Joint torques (N m) of ``Controller.compute(refs)`` at the state ``kin``."""
        b = self.refs
        pack_refs(refs, b)
        self.pack_floating(refs.floating, self.floating, self.flo)
        pack_joint_torque(refs, self.tau_a)
        support = self._support[tuple(refs.support)]
        if self.cfg.distribution != "qp":
            self.alpha, self.tau_z = tick(*kin, support, self.floating, b, self.flo, self.tau_a, *self.fixed, *self._out)
            return self.tau
        r_C, v_C, Jc, T_feet, J_feet, V_feet, R_pel, w_pel, R_hat, w_hat, J_hat, dq = kin
        corners, par, damping, torso, ankles = self.fixed
        self.alpha, self.tau_z = tick_forces(r_C, v_C, T_feet, V_feet, R_pel, w_pel, support, self.floating, b,
                                             self.flo, corners, par, self.f_P, self.zmp_des, self.zmp_raw,
                                             self.zmp_balance, self.f_S, self.f_F, self.points, self.work)
        self.qp = distribute_qp(self.cfg, self.f_S, self.points, self.alpha, self.qp_workspace, self.f_P)
        tick_torques(Jc, T_feet, J_feet, V_feet, R_pel, w_pel, R_hat, w_hat, J_hat, dq, support, self.floating, b,
                     self.flo, self.tau_a, corners.shape[1], par, damping, torso, ankles, self.tau, self.f_S, self.f_F,
                     self.points)
        return self.tau

    def command(self) -> Command:
        """The last tick as a ``Command`` (copies)."""
        return snapshot(self.tau, self.f_P, self.zmp_des, self.zmp_raw, self.f_S, self.points, self.f_F,
                        self.zmp_balance, self.alpha, self.tau_z, self.floating, self.qp)


def pack_refs(refs, out: np.ndarray) -> None:
    """A tick's ``References`` (CoM, its velocity and acceleration, torso rpy and rate, yaw) into ``out`` (R_*)."""
    out[R_COM:R_COM + 3], out[R_VEL:R_VEL + 3] = refs.com, refs.com_velocity
    out[R_ACC:R_ACC + 3], out[R_RPY:R_RPY + 3] = refs.com_acceleration, refs.torso_rpy
    out[R_RATE:R_RATE + 3], out[R_YAW] = refs.torso_rate, refs.yaw


def pack_joint_torque(refs, out: np.ndarray) -> None:
    """``References.joint_torque`` (eq. 12's tau_a, N m) into ``out``; zeros when it is None."""
    if refs.joint_torque is None:
        out[:] = 0.0
    else:
        out[:] = refs.joint_torque


def distribute_qp(cfg: ControllerCfg, f_S: np.ndarray, points: np.ndarray, alpha: int, workspace: QpWorkspace,
                  f_P: np.ndarray):
    """``distribute`` (qp) of f_S[:alpha] at points[:alpha] written back into f_S; returns the ``QpResult``, or None
    without solving after the flight branch (``tick_forces`` left no vertical push in f_P), as ``Controller.compute``."""
    if not f_P[2] < 0.0:
        return None
    f, res = distribute(cfg, f_S[:alpha], points[:alpha], workspace)
    f_S[:alpha] = f
    return res


def snapshot(tau, f_P, zmp_des, zmp_raw, f_S, points, f_F, zmp_balance, alpha, tau_z, floating, qp) -> Command:
    """A tick's outputs (``tick``'s buffers, alpha, tau_z, its floating ints, its ``QpResult`` or None) as a
    ``Command`` of copies, which the next tick does not overwrite."""
    k = floating[FL_K] if floating[FL_FOOT] >= 0 else 0
    return Command(tau.copy(), f_P.copy(), zmp_des.copy(), zmp_raw.copy(), f_S[:alpha].copy(), points[:alpha].copy(),
                   f_F[:k].copy(), zmp_balance.copy(), float(tau_z), qp)
