"""The gross applied force (GAF): CoM PD (eq. 23), gravity compensation (eq. 13), ZMP truncation (footnote 2).

Sign convention, written once for all of repro: the GAF f_P is the force the robot applies to the
ground (Sec. III-A, f_P := -lambda), so that eq. 5 reads M r_C'' = M g - f_P with
g = [0, 0, -9.81] m/s^2; at rest f_P = M g points down.

Differs from the paper: eq. 13 prints f_P = f_u - M g, which points up at rest and contradicts
eq. 5. We use f_P = M g - f_u, the reading under which M r_C'' = f_u (the desired ground reaction
on the robot is f_u - M g); ``tests/test_terms.py`` pins the sign physically (test_eq13_*).

The kernels (``com_pd_force``, ``desired_gaf``, ``bound_vertical``, ``truncate_gaf``) are the controller's;
``truncate_gaf_to_support`` is the array form of the truncation for tests and scripts.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from repro.control.support import hull_into, project, shrink_into
from repro.jit import njit
from repro.sim.ground import GROUND_Z

GRAVITY = np.array([0.0, 0.0, -9.81])  # m/s^2
GRAVITY_Z = -9.81  # m/s^2, GRAVITY[2]


@njit
def com_pd_force(r_C, v_C, r_des, v_des, kp, kd, f_u):
    """f_u of eq. 23 (N, into ``f_u``): -K_PC (r_C - r_C,des) - K_DC (r_C' - r_C,des'), diagonal gains.

    ``r_C``, ``r_des`` (m) and ``v_C``, ``v_des`` (m/s) world-frame 3-vectors; ``kp`` [N/m] and ``kd``
    [N s/m] the (x, y, z) diagonals. A NaN in ``r_des`` (or ``v_des``) switches the P (or D) term of
    that axis off: the axis is not controlled.
    """
    for a in range(3):
        e = 0.0 if math.isnan(r_des[a]) else r_C[a] - r_des[a]
        de = 0.0 if math.isnan(v_des[a]) else v_C[a] - v_des[a]
        f_u[a] = -kp[a] * e - kd[a] * de


@njit
def bound_vertical(f_P, fz_min):
    """The vertical ground reaction -f_zP bounded below by ``fz_min`` (N), in place: the controller never
    asks for take-off (Sec. V-B, "a lower bound for f_zu")."""
    f_P[2] = min(f_P[2], -fz_min)


@njit
def desired_gaf(f_u, mass, fz_min, f_P):
    """f_P = M g - f_u (eq. 13, sign as in the module docstring; N, force on the ground), into ``f_P``,
    its vertical reaction bounded by ``fz_min`` (``bound_vertical``). ``mass`` M in kg."""
    for a in range(3):
        f_P[a] = mass * (GRAVITY_Z if a == 2 else 0.0) - f_u[a]
    bound_vertical(f_P, fz_min)


@njit
def zmp_of_gaf(f_P, r_C, ground_z):
    """(x, y) of the ZMP of a GAF (m, world frame): where the line through the CoM along f_P meets the
    ground, r_P,xy = r_C,xy + h f_P,xy / (-f_zP), h = z_C - ground_z (footnote 2)."""
    h = r_C[2] - ground_z
    return r_C[0] + h * f_P[0] / (-f_P[2]), r_C[1] + h * f_P[1] / (-f_P[2])


@njit
def truncate_gaf(f_P, r_C, hull, k, ground_z, dx, dy, zmp_raw, zmp):
    """Footnote 2: the desired ZMP of f_P truncated to the support polygon hull[:k], f_P recomputed to match.

    ``zmp_raw`` gets the ZMP of f_P (``zmp_of_gaf``) moved by (dx, dy) (m: 0 in the paper; the floating forces'
    moment with ``controller.swing.compensate_moment``, ``repro.control.swing.moment_zmp_shift``), ``zmp`` its
    projection onto the polygon (``project``); when they differ (by more than 1e-12 m), the horizontal GAF is
    recomputed in place so that its line passes through the truncated ZMP less the shift:
    f_P,xy = (r_P - d - r_C),xy (-f_zP) / h. The vertical GAF is unchanged. Needs f_zP < 0 (a vertical push;
    the caller's flight branch otherwise). Returns whether it truncated.
    """
    h = r_C[2] - ground_z
    zx, zy = zmp_of_gaf(f_P, r_C, ground_z)
    zmp_raw[0], zmp_raw[1] = zx + dx, zy + dy
    zmp[0], zmp[1] = project(zmp_raw[0], zmp_raw[1], hull, k)
    truncated = abs(zmp[0] - zmp_raw[0]) > 1e-12 or abs(zmp[1] - zmp_raw[1]) > 1e-12
    if truncated:
        f_P[0] = (zmp[0] - dx - r_C[0]) * (-f_P[2]) / h
        f_P[1] = (zmp[1] - dy - r_C[1]) * (-f_P[2]) / h
    return truncated


@dataclass
class ZmpResult:
    f_P: np.ndarray  # GAF after truncation (N, force on the ground)
    zmp_raw: np.ndarray  # ZMP of the untruncated GAF (world x, y, m)
    zmp: np.ndarray  # truncated ZMP (world x, y, m)
    truncated: bool


def truncate_gaf_to_support(f_P, r_C, points, ground_z: float = GROUND_Z, margin: float = 0.0) -> ZmpResult:
    """``truncate_gaf`` on arrays: the GAF ``f_P`` (N) truncated to the convex hull of ``points`` (m, x y [z])
    shrunk by ``margin`` (m). Flight branch: a GAF with no vertical push (f_zP >= 0) or no points gives
    f_P = 0 and a NaN ZMP (no ground force, so no ZMP), as the controller's tick."""
    f_P = np.array(f_P, dtype=float)
    p = np.asarray(points, dtype=float)
    p = np.ascontiguousarray(p[:, :2]) if p.size else np.zeros((0, 2))
    if not f_P[2] < 0.0 or len(p) == 0:
        nan2 = np.full(2, np.nan)
        return ZmpResult(np.zeros(3), nan2, nan2.copy(), False)
    hull = np.zeros((2 * len(p), 2))
    k = hull_into(p, len(p), np.zeros((len(p), 2)), hull)
    shrink_into(hull, k, float(margin))
    zmp_raw, zmp = np.zeros(2), np.zeros(2)
    truncated = truncate_gaf(f_P, np.asarray(r_C, dtype=float), hull, k, float(ground_z), 0.0, 0.0, zmp_raw, zmp)
    return ZmpResult(f_P, zmp_raw, zmp, bool(truncated))
