"""Floating points: task-space PD forces for points not in contact (eqs. 14-15, Sec. III-D), and the swing-sole attitude.

The kernels are ``floating_point_forces`` (eq. 14), ``translated_targets_into`` (its targets for points that move
with one reference point), ``compensate_gaf`` (eq. 15), and two departures:
``moment_zmp_shift`` (eq. 15's force compensation extended to the floating forces' roll and pitch moment) and
``sole_attitude_torques``; ``floating_forces`` is eq. 14's array form.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from repro.control.attitude import attitude_moment
from repro.jit import njit

ZERO3 = (0.0, 0.0, 0.0)


@dataclass
class FloatingTarget:
    """Targets for points of one body that is not in contact (a swing foot, a hand).

    ``points_local`` (k x 3, m) in the body frame; ``position`` and ``velocity`` (k x 3) the
    world-frame targets r_F,des (m) and r_F,des' (m/s).
    """

    body_name: str
    points_local: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    flat: bool = False  # also hold the body level with zero yaw (swing sole attitude, a departure)
    heading: bool = False  # with flat: its yaw held to the pelvis's heading instead of zero (a departure)


@njit
def floating_point_forces(r_F, v_F, r_des, v_des, k, kp, kd, f_F):
    """f_F of eq. 14 (N, into f_F[:k]): -K_PF (r_F - r_F,des) - K_DF (r_F' - r_F,des') at k floating points.

    ``r_F`` (m), ``v_F`` (m/s) the points and their velocities, ``r_des``, ``v_des`` their targets
    (k x 3, world frame); ``kp`` (N/m) and ``kd`` (N s/m) the (x, y, z) diagonals (the paper's are
    equal, ``repro.control.controller.swing_gains``).

    The forces the robot applies at its floating points (the same convention as f_S: mapped to
    torques by tau = J_F^T f_F with J_F the Jacobian relative to the CoM, they act on the point
    like an external force f_F, accelerating it towards the target).
    """
    for j in range(k):
        for a in range(3):
            f_F[j, a] = -kp[a] * (r_F[j, a] - r_des[j, a]) - kd[a] * (v_F[j, a] - v_des[j, a])


@njit
def translated_targets_into(offsets, x, y, z, vx, vy, vz, position, velocity):
    """Eq. 14's targets of a body's points that move with one reference point: position (k x 3, m) = offsets (k x 3,
    the points' offsets from the reference point) + (x, y, z), the reference point's target, and velocity (k x 3,
    m/s) = (vx, vy, vz) at every point.

    numpy's ``np.add(offsets, (x, y, z))`` and a row broadcast, element for element (one addition each: the same
    bits); the walking references' swing sole (``repro.scenarios.walking``): 0.35 us a tick, numpy's took 1.6.
    """
    for j in range(offsets.shape[0]):
        position[j, 0], position[j, 1], position[j, 2] = offsets[j, 0] + x, offsets[j, 1] + y, offsets[j, 2] + z
        velocity[j, 0], velocity[j, 1], velocity[j, 2] = vx, vy, vz


@njit
def compensate_gaf(f_P, f_F, k):
    """Eq. 15 in place: f_P <- f_P - sum_j f_Fj over f_F[:k], so the supports still produce the wanted CoM motion.

    J_F^T f_F relative to the CoM acts like +f_F at the points and -f_F at the CoM; the ground
    must add the reaction +f_F, i.e. the force on the ground changes by -f_F (N).
    """
    for a in range(3):
        s = 0.0
        for j in range(k):
            s += f_F[j, a]
        f_P[a] = f_P[a] - s


@njit
def moment_zmp_shift(r_F, f_F, k, r_C, f_Pz):
    """(dx, dy) (m): how far the ground's centre of pressure must move so that the ground supplies the floating
    forces' roll and pitch moment about the CoM, M = sum_j (r_Fj - r_C) x f_Fj over f_F[:k] (N m).

    Eq. 15 puts the reaction of the floating forces into the GAF as a force through the CoM; but J_F^T f_F
    relative to the CoM acts like +f_F at the points and -f_F at the CoM, a couple of moment M, which the rest
    of the robot takes as the reaction unless the ground supplies it (eq. 20's reasoning, about the vertical).
    The ground's force -f_P (f_Pz < 0, the GAF on the ground) through the CoM has no moment about it; moved by
    (dx, dy) on the ground it has the moment (dx, dy, 0) x (-f_P), whose roll and pitch are M_x, M_y when
    dy = M_x / (-f_Pz) and dx = -M_y / (-f_Pz). A forward swing force on a sole below the CoM (M_y < 0)
    moves the centre of pressure forward.

    Differs from the paper: eq. 15 compensates the force only (``controller.swing.compensate_moment``).
    """
    mx = 0.0
    my = 0.0
    for j in range(k):
        dx, dy, dz = r_F[j, 0] - r_C[0], r_F[j, 1] - r_C[1], r_F[j, 2] - r_C[2]
        mx += dy * f_F[j, 2] - dz * f_F[j, 1]
        my += dz * f_F[j, 0] - dx * f_F[j, 2]
    n = -f_Pz
    return -my / n, mx / n


@njit
def sole_attitude_torques(tau, T, V, J, joints, kp, kd, yaw):
    """tau[joints] += J_w^T M (N m): the swing sole held level with yaw ``yaw`` (rad) through its ankle joints.

    M = -kp e - kd w (N m, world frame; ``attitude_moment`` against roll = pitch = 0 and that yaw) of the sole
    at T (4 x 4) turning at V[:3] (rad/s), J (6 x n) its Jacobian's joint columns ([angular; linear]),
    ``joints`` the ankle joints' indices; the shank takes the reaction. ``kp`` [N m/rad], ``kd`` [N m s/rad].
    ``yaw`` is 0 (the world's heading) unless the scenario holds the sole to the pelvis's
    (``FloatingTarget.heading``, ``tick_torques``).

    Differs from the paper: eq. 14 controls points only. Off unless the scenario asks for a flat sole
    (``FloatingTarget.flat``) and ``controller.swing.attitude_kp`` or ``attitude_kd`` is set.
    """
    M = attitude_moment(T, V, (0.0, 0.0, yaw), ZERO3, kp, kd, (1.0, 1.0, 1.0))
    for t in joints:
        tau[t] += J[0, t] * M[0] + J[1, t] * M[1] + J[2, t] * M[2]


def floating_forces(r_F, v_F, r_des, v_des, kp, kd) -> np.ndarray:
    """``floating_point_forces`` on arrays (k x 3, N); ``kp``, ``kd`` scalars or (x, y, z)."""
    arr = [np.ascontiguousarray(np.asarray(x, dtype=float).reshape(-1, 3)) for x in (r_F, v_F, r_des, v_des)]
    f = np.zeros_like(arr[0])
    floating_point_forces(*arr, len(f), np.broadcast_to(np.asarray(kp, dtype=float), 3).copy(),
                          np.broadcast_to(np.asarray(kd, dtype=float), 3).copy(), f)
    return f
