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
    """tau_z2 of eq. 20 (N m): -sum_j [(x_Fj - x_P), (y_Fj - y_P)] x [f_xFj, f_yFj].

    The yaw moment about the ZMP that the floating-point forces f_F (k x 3, N) put on the robot,
    with its sign reversed, so that adding it cancels theirs.
    """
    d = np.asarray(r_F)[:, :2] - np.asarray(zmp)[:2]
    f = np.asarray(f_F)[:, :2]
    return -float(np.sum(d[:, 0] * f[:, 1] - d[:, 1] * f[:, 0]))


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
