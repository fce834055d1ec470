"""Orientation PD terms: the torso attitude of eq. 24 and the pelvis (base) attitude hold.

Both compute a desired moment M = -K_P e - K_D (w - w_des) (world frame, N m) from the
rotation-vector error e of a body and map it to joint torques tau = +-J_w^T M through the joint
columns of an angular Jacobian.
"""
from __future__ import annotations

import numpy as np

from repro.control.rotations import matrix_from_rpy, rotation_error


def attitude_moment(R, w, rpy_des, w_des, kp, kd, axes=(1.0, 1.0, 1.0)) -> np.ndarray:
    """M = -K_P e - K_D (w - w_des) in the world frame (N m), e the error of R against rpy_des.

    ``axes`` masks world axes (roll x, pitch y, yaw z) that are not controlled.
    """
    e = rotation_error(R, matrix_from_rpy(rpy_des))
    return np.asarray(axes) * (-kp * e - kd * (np.asarray(w) - np.asarray(w_des)))


def torso_attitude_torques(J_w_torso: np.ndarray, M: np.ndarray) -> np.ndarray:
    """tau_A of eq. 24 (N m) on the torso joints: J_w^T M, J_w the HAT's angular Jacobian.

    Differs from the paper: eq. 24 writes the PD on the torso angles phi; we take phi as the
    HAT's world orientation and apply the PD moment through the torso joints (a local feedback,
    exactly eq. 24 when the pelvis is level). The reaction -M acts on the pelvis.
    """
    return J_w_torso.T @ M


def pelvis_attitude_torques(J_w_feet: list[np.ndarray], weights: list[float], M: np.ndarray) -> np.ndarray:
    """Joint torques (N m) that apply the moment M to the pelvis through the supporting legs.

    With a foot fixed on the ground, a leg's joint rates q' turn the pelvis at w = -J_w q', J_w
    the foot's angular Jacobian with the base held fixed; by virtual work the torques
    tau = -J_w^T M apply M to the pelvis. The moment is shared between the supporting feet by
    ``weights`` (their share of the vertical load, summing to 1).

    Differs from the paper: nothing in eqs. 12-13 or 24 holds the base orientation (Sec. III-E
    only says contact forces can make moments); without this term the pelvis drifts, measured
    up to about 1 rad in a squat (shared/DART_NOTES.md). Switch it off with
    ``controller.pelvis.enabled: false``.
    """
    tau = np.zeros(J_w_feet[0].shape[1]) if J_w_feet else 0.0
    for J, w in zip(J_w_feet, weights):
        tau = tau - w * (J.T @ M)
    return tau
