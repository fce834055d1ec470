"""Floating points: task-space PD forces for points not in contact (eqs. 14-15, Sec. III-D)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class FloatingTarget:
    """Targets for points of one body that is not in contact (a swing foot, later a hand).

    ``points_local`` (k x 3, m) in the body frame; ``position`` and ``velocity`` (k x 3) the
    world-frame targets r_F,des (m) and r_F,des' (m/s).
    """

    body_name: str
    points_local: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    flat: bool = False  # also hold the body level with zero yaw (swing sole attitude, a departure)


def floating_point_forces(r_F, v_F, r_des, v_des, kp, kd) -> np.ndarray:
    """f_F of eq. 14 (k x 3, N): -K_PF (r_F - r_F,des) - K_DF (r_F' - r_F,des').

    ``kp`` (N/m) and ``kd`` (N s/m) are scalars (the paper's equal diagonal) or (x, y, z) 3-vectors.

    The forces the robot applies at its floating points (the same convention as f_S: mapped to
    torques by tau = J_F^T f_F with J_F the Jacobian relative to the CoM, they act on the point
    like an external force f_F, accelerating it towards the target).
    """
    return -kp * (np.asarray(r_F) - r_des) - kd * (np.asarray(v_F) - v_des)


def compensate_gaf(f_P: np.ndarray, f_F: np.ndarray) -> np.ndarray:
    """Eq. 15: f_P <- f_P - sum_j f_Fj, so the supports still produce the wanted CoM motion.

    J_F^T f_F relative to the CoM acts like +f_F at the points and -f_F at the CoM; the ground
    must add the reaction +f_F, i.e. the force on the ground changes by -f_F.
    """
    return np.asarray(f_P) - np.asarray(f_F).reshape(-1, 3).sum(axis=0)
