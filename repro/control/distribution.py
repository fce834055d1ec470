"""Contact force distribution (eqs. 9-11) and contact moment distribution (eqs. 16-18).

Sign convention (used throughout repro): ``f_S`` are the forces the robot applies to the ground
at the contact points (pointing down when standing), as in the paper's definition of the GAF
f_P := -lambda (Sec. III-A). Positions ``r_S`` may be given relative to the CoM (as printed) or
in any frame translated from it: the minimum-norm solution of eq. 10 is the same (the row of
ones makes it invariant to a shift of origin).

``distribute_forces`` (eqs. 10-11) and ``add_yaw_forces`` (eq. 18) are the controller's kernels;
``distribute_contact_forces`` and ``distribute_yaw_moment`` are their array forms (tests, ``repro verify``).
``distribution_matrix``, ``moment_matrix`` and ``min_norm_right_inverse`` build the printed matrices
A_z, B and A^# for the symbolic checks, which compare them and the kernels with CasADi.
"""
from __future__ import annotations

import numpy as np
from numpy.linalg import LinAlgError

from repro.jit import njit


def distribution_matrix(points: np.ndarray) -> np.ndarray:
    """A_z of eq. 9: the 3 x alpha contact force distribution matrix.

    A_z = [[x_S1 .. x_Salpha], [y_S1 .. y_Salpha], [1 .. 1]], with (x_Sj, y_Sj) the horizontal
    positions of the alpha contact points (m), ``points`` alpha x 2 (or x 3, z ignored).
    """
    p = np.asarray(points, dtype=float)
    return np.vstack([p[:, 0], p[:, 1], np.ones(len(p))])


def min_norm_right_inverse(A: np.ndarray) -> np.ndarray:
    """A^# = A^T (A A^T)^-1, the minimum-norm right inverse (eq. 10).

    Differs from the paper: eq. 10 prints A_z^T (A_z^T A_z)^-1, which for a 3 x alpha matrix with
    alpha > 3 is an alpha x alpha matrix of rank 3 and cannot be inverted; the minimum-norm
    right inverse the text describes is A^T (A A^T)^-1.
    """
    return A.T @ np.linalg.inv(A @ A.T)


@njit
def distribute_forces(f_P, zmp, points, alpha, f_S):
    """Desired contact forces f_S[:alpha] (N, on the ground) for a desired GAF and ZMP, eqs. 10-11, into ``f_S``.

    f_zS = A_z^# f_zP [x_P, y_P, 1]^T (eq. 10), and the horizontal GAF components are distributed
    through the same weighting, f_xS = A_z^# f_xP [x_P, y_P, 1]^T, likewise y (eq. 11, where the
    paper omits A_x, A_y): f_Sj = w_j f_P with w = A_z^T (A_z A_z^T)^-1 [x_P, y_P, 1]^T, weights
    summing to 1. ``f_P`` the GAF (force on the ground, N), ``zmp`` the desired ZMP (x_P, y_P) in the
    frame of ``points`` (alpha x 2 or more, m). The forces sum to f_P and their centre of pressure is
    the ZMP; they are not constrained to be pushing (a corner can be asked to pull). The symmetric
    3 x 3 A_z A_z^T is inverted in closed form (cofactors); LinAlgError when it is singular (the points
    on one line).
    """
    sxx = sxy = syy = sx = sy = 0.0
    for j in range(alpha):
        x, y = points[j, 0], points[j, 1]
        sxx, sxy, syy, sx, sy = sxx + x * x, sxy + x * y, syy + y * y, sx + x, sy + y
    c00, c01, c02 = syy * alpha - sy * sy, sx * sy - sxy * alpha, sxy * sy - syy * sx  # cofactors (symmetric)
    c11, c12, c22 = sxx * alpha - sx * sx, sxy * sx - sxx * sy, sxx * syy - sxy * sxy
    det = sxx * c00 + sxy * c01 + sx * c02
    if det == 0.0:
        raise LinAlgError("Singular matrix")
    zx, zy = zmp[0], zmp[1]
    y0, y1, y2 = (c00 * zx + c01 * zy + c02) / det, (c01 * zx + c11 * zy + c12) / det, (c02 * zx + c12 * zy + c22) / det
    for j in range(alpha):
        w = points[j, 0] * y0 + points[j, 1] * y1 + y2
        for a in range(3):
            f_S[j, a] = w * f_P[a]


def distribute_contact_forces(f_P: np.ndarray, zmp: np.ndarray, points: np.ndarray) -> np.ndarray:
    """``distribute_forces`` on arrays: the alpha x 3 contact forces (N) for the GAF ``f_P`` and ZMP ``zmp``."""
    p = np.ascontiguousarray(np.asarray(points, dtype=float))
    f = np.zeros((len(p), 3))
    distribute_forces(np.asarray(f_P, dtype=float), np.asarray(zmp, dtype=float), p, len(p), f)
    return f


def moment_matrix(points: np.ndarray) -> np.ndarray:
    """B of eq. 17: the 1 x 2 alpha contact moment distribution matrix.

    B = [-y_S1, x_S1, ..., -y_Salpha, x_Salpha], acting on [f_xS1, f_yS1, ..., f_xSalpha, f_ySalpha],
    so that B f = sum_j (x_Sj f_ySj - y_Sj f_xSj), the yaw moment of eq. 16 about the origin of
    ``points``. Differs from the paper: the printed B has index and ordering typos
    ([-y_S1, x_S2, ...] on [.., f_yS alpha, f_xS alpha]); this is the row eq. 16 defines.
    """
    p = np.asarray(points, dtype=float)
    return np.column_stack([-p[:, 1], p[:, 0]]).reshape(1, -1)


@njit
def add_yaw_forces(tau_z, points, alpha, cx, cy, f_S):
    """f_S[:alpha, :2] += B^# tau_z (N), eq. 18: the horizontal contact forces whose yaw moment about (cx, cy) is tau_z.

    B = [-(y_S1 - cy), x_S1 - cx, ..., -(y_Salpha - cy), x_Salpha - cx] (eq. 17 about (cx, cy)), so
    B^# = B^T (B B^T)^-1 = B^T / sum_j |r_Sj - c|^2. ``tau_z`` in N m, ``points`` (m) x, y.
    """
    bb = 0.0
    for j in range(alpha):
        bb += (points[j, 1] - cy) ** 2
        bb += (points[j, 0] - cx) ** 2
    s = tau_z / bb
    for j in range(alpha):
        f_S[j, 0] += -(points[j, 1] - cy) * s
        f_S[j, 1] += (points[j, 0] - cx) * s


def distribute_yaw_moment(tau_z: float, points: np.ndarray) -> np.ndarray:
    """Horizontal contact forces (alpha x 2, N) producing the yaw moment tau_z (N m) about the origin of ``points``,
    eq. 18 (``add_yaw_forces``). Callers that want a pure couple pass points relative to their centroid
    (``repro.control.yaw``)."""
    p = np.ascontiguousarray(np.asarray(points, dtype=float))
    f = np.zeros((len(p), 3))
    add_yaw_forces(float(tau_z), p, len(p), 0.0, 0.0, f)
    return f[:, :2].copy()


def centre_of_pressure(forces: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(x, y) of the centre of pressure of vertical forces at points, eq. 8 (m)."""
    fz = np.asarray(forces)[:, 2]
    return (np.asarray(points)[:, :2] * fz[:, None]).sum(axis=0) / fz.sum()


COMMAND_COLUMNS = ["zmp_x_cmd", "zmp_y_cmd", "gaf_x_cmd", "gaf_y_cmd", "gaf_z_cmd"]
"""Trace columns of the contact forces a tick commands (shared/CONTRACT.md): the ZMP of the commanded
forces (after eqs. 15 and 21, and the QP when it runs), m, and the ground reaction on the robot they
ask for, -sum_j f_Sj (N, world frame); NaN for a controller that commands no contact force."""


@njit
def pairwise_sum(x, lo, n):
    """x[lo] + ... + x[lo + n - 1] as numpy's ``sum`` of a vector adds them (its pairwise summation,
    ``pairwise_sum_DOUBLE``): in order from 0.0 below 8 terms, up to 128 in eight running sums, beyond in halves."""
    if n < 8:
        s = 0.0
        for i in range(lo, lo + n):
            s += x[i]
        return s
    if n <= 128:
        r0, r1, r2, r3 = x[lo], x[lo + 1], x[lo + 2], x[lo + 3]
        r4, r5, r6, r7 = x[lo + 4], x[lo + 5], x[lo + 6], x[lo + 7]
        i = 8
        while i < n - n % 8:
            j = lo + i
            r0, r1, r2, r3 = r0 + x[j], r1 + x[j + 1], r2 + x[j + 2], r3 + x[j + 3]
            r4, r5, r6, r7 = r4 + x[j + 4], r5 + x[j + 5], r6 + x[j + 6], r7 + x[j + 7]
            i += 8
        s = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
        for j in range(lo + i, lo + n):
            s += x[j]
        return s
    half = n // 2
    half -= half % 8
    return pairwise_sum(x, lo, half) + pairwise_sum(x, lo + half, n - half)


@njit
def command_columns(f_S, points):
    """``command_values`` of f_S and points (alpha x 3, alpha > 0), compiled: (ZMP x, y, reaction x, y, z).

    numpy's operations of the array form in the same order, the same bits (tests/test_distribution.py): the
    reaction's sum over the points per axis in order from 0.0 (``f.sum(axis=0)``), the ZMP's moments
    likewise and its vertical force by numpy's pairwise summation (``centre_of_pressure``).
    """
    n = f_S.shape[0]
    t0, t1, t2, m0, m1 = 0.0, 0.0, 0.0, 0.0, 0.0
    fz = np.empty(n)
    for j in range(n):
        t0, t1, t2 = t0 + f_S[j, 0], t1 + f_S[j, 1], t2 + f_S[j, 2]
        m0, m1 = m0 + points[j, 0] * f_S[j, 2], m1 + points[j, 1] * f_S[j, 2]
        fz[j] = f_S[j, 2]
    if not -t2 > 1.0:
        return np.nan, np.nan, -t0, -t1, -t2
    w = 0.0 + pairwise_sum(fz, 0, n)
    return m0 / w, m1 / w, -t0, -t1, -t2


def command_values(f_S: np.ndarray, points: np.ndarray) -> list[float]:
    """The COMMAND_COLUMNS of a tick's commanded forces on the ground ``f_S`` (alpha x 3, N) at ``points`` (m).

    The ZMP is their centre of pressure (eq. 8), NaN when they press the ground with 1 N or less;
    the reaction is -sum f_S. Empty ``f_S``: all NaN. ``command_columns``: 0.8 us a log row, numpy's took 5.9.
    """
    f = np.ascontiguousarray(f_S, dtype=float).reshape(-1, 3)
    if not len(f):
        return [np.nan] * len(COMMAND_COLUMNS)
    return list(command_columns(f, np.ascontiguousarray(points, dtype=float)))
