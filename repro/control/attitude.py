"""Orientation PD terms: the torso attitude of eq. 24 and the pelvis (base) attitude hold.

Both compute a desired moment M = -K_P e - K_D (w - w_des) (world frame, N m) from the
rotation-vector error e of a body and map it to joint torques tau = +-J_w^T M through the joint
columns of an angular Jacobian. The kernels are ``attitude_moment``, ``torso_attitude_torques`` and
``pelvis_attitude_torques``.
"""
from __future__ import annotations

from repro.control.rotations import rotation_vector_error, rpy_matrix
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
def pelvis_attitude_torques(tau, J_feet, support, f_S, nc, M):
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
    """
    n = tau.shape[0]
    wsum = 0.0
    for f in range(len(support)):
        wsum += foot_load(f_S, nc, f)
    for f in range(len(support)):
        w = foot_load(f_S, nc, f) / wsum if wsum > 0 else 1.0 / len(support)
        J = J_feet[support[f]]
        for i in range(n):
            tau[i] = tau[i] - w * (J[0, i] * M[0] + J[1, i] * M[1] + J[2, i] * M[2])
