"""Yaw moment by contact forces: base heading PD (eq. 19), floating-point compensation (eq. 20), the couple (eq. 21).

Sign convention, written once for eqs. 19-21: ``tau_z`` is the yaw moment the ground puts on the
robot (eq. 19's -K_PY (e_3 - e_3,des) restores the heading only in this reading), and
``yaw_couple`` realises it through the supports. The kernels are ``heading_moment``,
``floating_compensation_moment`` and ``yaw_couple``; ``swing_compensation_moment`` and
``yaw_contact_forces`` are their array forms.
"""
from __future__ import annotations

import math

import numpy as np

from repro.control.distribution import add_yaw_forces
from repro.jit import njit


@njit
def wrap_angle(a):
    """a wrapped to [-pi, pi) (rad)."""
    return (a + math.pi) % (2 * math.pi) - math.pi


@njit
def heading_moment(yaw, yaw_des, yaw_rate, kp, kd):
    """tau_z1 of eq. 19 (N m): -K_PY (e_3 - e_3,des) - K_DY e_3', the yaw moment wanted on the base.

    ``yaw`` the base (pelvis) yaw and ``yaw_des`` its reference (rad, the error wrapped), ``yaw_rate``
    its world-frame rate (rad/s); ``kp`` [N m/rad], ``kd`` [N m s/rad].
    """
    return -kp * wrap_angle(yaw - yaw_des) - kd * yaw_rate


@njit
def floating_compensation_moment(r_F, f_F, k, zmp):
    """tau_z2 of eq. 20 (N m), read as a moment the ground puts on the robot: +sum_j (r_Fj - r_P) x f_Fj (z).

    ``r_F`` (k x 3, m) the floating points, ``f_F`` (k x 3, N) eq. 14's forces there (the forces the
    robot applies at them, ``repro.control.swing``), ``zmp`` the desired ZMP r_P (x, y, m).

    The forces f_F drive the floating points through J_F^T f_F; what they put into the floating
    bodies' angular momentum about the ZMP is sum_j (r_Fj - r_P) x f_Fj, and unless the ground
    supplies that moment the rest of the robot (the base) takes it as the reaction and yaws the other
    way. So the ground must supply +sum_j (r_Fj - r_P) x f_Fj.

    Differs from the paper: eq. 20 prints tau_z2 = -sum_j [(x_Fj - x_P), (y_Fj - y_P)] x [f_xFj, f_yFj],
    a moment the robot puts on the ground (the opposite convention to eq. 19's, shared/paper/NOTES.md).
    Read on the robot, the printed sign doubles the reaction instead of cancelling it: measured on
    configs/reach.yaml with eq. 19 off (10 s), peak base yaw 1.47 rad with the printed sign, 0.21 rad
    with eq. 20 off, 0.12 rad with this one (tests/test_terms.py pins it by that measurement).
    """
    s = 0.0
    for j in range(k):
        s += (r_F[j, 0] - zmp[0]) * f_F[j, 1] - (r_F[j, 1] - zmp[1]) * f_F[j, 0]
    return s


@njit
def yaw_couple(tau_z, points, alpha, f_S):
    """f_S[:alpha] += the contact forces (N, on the ground) that give the robot the yaw moment tau_z (N m), eq. 21.

    The ground's moment on the robot is minus that of the forces the robot applies, so the forces
    added are B^# (-tau_z) (eq. 18, ``add_yaw_forces``). Differs from the paper: B is built with the
    contact positions relative to their centroid, so that B^# tau is a pure couple and leaves the GAF
    (and, with equal normal forces, the ZMP) unchanged; with positions relative to the CoM as printed,
    B^# also adds a net horizontal force whenever the CoM is not over the centroid.
    """
    mx, my = 0.0, 0.0
    for j in range(alpha):
        mx += points[j, 0]
        my += points[j, 1]
    mx, my = mx / alpha, my / alpha
    add_yaw_forces(-tau_z, points, alpha, mx, my, f_S)


def swing_compensation_moment(r_F: np.ndarray, f_F: np.ndarray, zmp: np.ndarray) -> float:
    """``floating_compensation_moment`` on arrays (N m)."""
    r, f = np.ascontiguousarray(r_F, dtype=float).reshape(-1, 3), np.ascontiguousarray(f_F, dtype=float).reshape(-1, 3)
    return float(floating_compensation_moment(r, f, len(r), np.asarray(zmp, dtype=float)))


def yaw_contact_forces(tau_z: float, points: np.ndarray) -> np.ndarray:
    """``yaw_couple`` on arrays: the alpha x 3 forces (N, on the ground) giving the robot the yaw moment tau_z (N m)."""
    p = np.ascontiguousarray(np.asarray(points, dtype=float))
    f = np.zeros((len(p), 3))
    yaw_couple(float(tau_z), p, len(p), f)
    return f
