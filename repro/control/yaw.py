"""Yaw moment by contact forces: base heading PD (eq. 19), swing compensation (eq. 20), eq. 21."""
from __future__ import annotations

import numpy as np

from repro.control.distribution import distribute_yaw_moment


def wrap_angle(a: float) -> float:
    return float((a + np.pi) % (2 * np.pi) - np.pi)


def heading_moment(yaw: float, yaw_des: float, yaw_rate: float, kp: float, kd: float) -> float:
    """tau_z1 of eq. 19 (N m): -K_PY (e_3 - e_3,des) - K_DY e_3', the yaw moment wanted on the base."""
    return -kp * wrap_angle(yaw - yaw_des) - kd * yaw_rate


def swing_compensation_moment(r_F: np.ndarray, f_F: np.ndarray, zmp: np.ndarray) -> float:
    """tau_z2 of eq. 20 (N m), read as a moment the ground puts on the robot: +sum_j (r_Fj - r_P) x f_Fj (z).

    ``r_F`` (k x 3, m) the floating points, ``f_F`` (k x 3, N) eq. 14's forces there (the forces the
    robot applies at them, ``repro.control.swing``), ``zmp`` the desired ZMP r_P (x, y, m).

    Sign convention, written once for eqs. 19-21: ``tau_z`` is the yaw moment the ground puts on the
    robot (eq. 19's -K_PY (e_3 - e_3,des) restores the heading only in this reading), and
    ``yaw_contact_forces`` realises it through the supports. The forces f_F drive the floating
    points through J_F^T f_F; what they put into the floating bodies' angular momentum about the
    ZMP is sum_j (r_Fj - r_P) x f_Fj, and unless the ground supplies that moment the rest of the
    robot (the base) takes it as the reaction and yaws the other way. So the ground must supply
    +sum_j (r_Fj - r_P) x f_Fj.

    Differs from the paper: eq. 20 prints tau_z2 = -sum_j [(x_Fj - x_P), (y_Fj - y_P)] x [f_xFj, f_yFj],
    a moment the robot puts on the ground (the opposite convention to eq. 19's, shared/paper/NOTES.md).
    Read on the robot, the printed sign doubles the reaction instead of cancelling it: measured on
    configs/reach.yaml with eq. 19 off (10 s), peak base yaw 1.47 rad with the printed sign, 0.21 rad
    with eq. 20 off, 0.12 rad with this one (tests/test_terms.py pins it by that measurement).
    """
    d = np.asarray(r_F)[:, :2] - np.asarray(zmp)[:2]
    f = np.asarray(f_F)[:, :2]
    return float(np.sum(d[:, 0] * f[:, 1] - d[:, 1] * f[:, 0]))


def yaw_contact_forces(tau_z: float, points: np.ndarray) -> np.ndarray:
    """Contact forces (alpha x 3, N, on the ground) that give the robot the yaw moment tau_z, eq. 18/21.

    The ground's moment on the robot is minus that of the forces the robot applies, so the forces
    added to f_S are B^# (-tau_z). Differs from the paper: B is built with the contact positions
    relative to their centroid, so that B^# tau is a pure couple and leaves the GAF (and, with
    equal normal forces, the ZMP) unchanged; with positions relative to the CoM as printed, B^#
    also adds a net horizontal force whenever the CoM is not over the centroid.
    """
    p = np.asarray(points)[:, :2]
    f = np.zeros((len(p), 3))
    f[:, :2] = distribute_yaw_moment(-tau_z, p - p.mean(axis=0))
    return f
