"""Commanded joint torques from desired contact forces, eq. 12."""
from __future__ import annotations

import numpy as np


def joint_torques(J_S: np.ndarray, f_S: np.ndarray, dq: np.ndarray, damping: np.ndarray) -> np.ndarray:
    """tau = J_S^T f_S - D dq (eq. 12 without tau_a), N m, one entry per actuated joint.

    J_S (3 alpha x n) is d(r_S - r_C)/dq, the contact points relative to the CoM with the base
    pose held fixed; f_S (alpha x 3, N) the forces the robot applies to the ground (the sign
    convention of ``repro.control.gaf``); ``damping`` the diagonal of D (N m s/rad).

    Differs from the paper: eq. 12 prints "+ D q'"; joint damping must remove energy, so the term
    is -D q' with D positive.
    """
    return J_S.T @ np.asarray(f_S).reshape(-1) - damping * dq
