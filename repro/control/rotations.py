"""Rotation and rigid-body helpers: roll-pitch-yaw (Z-Y-X) angles, the rotation-vector error of two frames,
points of a body. The kernels (``rpy_matrix``, ``rotation_vector_error``, ``body_point``,
``body_point_velocity``) are what the controller's tick runs; the array functions below them are their
Python-facing forms for the rest of repro (metrics, plots, passivity, traces).
"""
from __future__ import annotations

import math

import numpy as np

from repro.jit import fma, njit


@njit
def dot3(a, b):
    """a . b of the first three entries of two vectors (or rows)."""
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@njit
def rpy_matrix(r, p, y):
    """R = Rz(yaw) Ry(pitch) Rx(roll) of (roll, pitch, yaw) in rad, its rows as tuples."""
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return ((cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr),
            (sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr),
            (-sp, cp * sr, cp * cr))


@njit
def rpy_matrices_into(rpy, out):
    """out[i] = ``rpy_matrix`` of the row rpy[i] (roll, pitch, yaw, rad), for n x 3 rpy and n x 3 x 3 out."""
    for i in range(rpy.shape[0]):
        R = rpy_matrix(rpy[i, 0], rpy[i, 1], rpy[i, 2])
        for a in range(3):
            for b in range(3):
                out[i, a, b] = R[a][b]


@njit
def rotation_vector_error(R, D):
    """World-frame rotation vector e (rad, a 3-tuple) of E = R D^T: the rotation taking D to R.

    ``R`` and ``D`` are rotations given by their rows (3 x 3, or the top-left block of a 4 x 4
    transform; tuples or arrays). e = angle / (2 sin angle) [E_21 - E_12, E_02 - E_20, E_10 - E_01],
    angle = acos((tr E - 1) / 2), and half the bracket below 1e-9 rad.
    """
    R0, R1, R2 = R[0], R[1], R[2]  # E_ij = R_i . D_j
    c = min(max((dot3(R0, D[0]) + dot3(R1, D[1]) + dot3(R2, D[2]) - 1.0) / 2.0, -1.0), 1.0)
    angle = math.acos(c)
    s = 0.5 if angle < 1e-9 else angle / (2.0 * math.sin(angle))
    return ((dot3(R2, D[1]) - dot3(R1, D[2])) * s, (dot3(R0, D[2]) - dot3(R2, D[0])) * s,
            (dot3(R1, D[0]) - dot3(R0, D[1])) * s)


@njit
def body_point(T, c):
    """World position (m, a 3-tuple) R c + o of the point c (body frame, m) of the body at T (4 x 4).

    The sums left to right: numpy's one-row ``c[None] @ T[:3, :3].T + T[:3, 3]`` on DART's column-major T (its
    dgemv), the same bits (tests/test_swc.py)."""
    return (c[0] * T[0, 0] + c[1] * T[0, 1] + c[2] * T[0, 2] + T[0, 3], c[0] * T[1, 0] + c[1] * T[1, 1] + c[2] * T[1, 2]
            + T[1, 3], c[0] * T[2, 0] + c[1] * T[2, 1] + c[2] * T[2, 2] + T[2, 3])


@njit
def body_points_into(T, P, n, out):
    """out[:n] = the world positions of the body points P[:n] (body frame, m) of the body at T (4 x 4), 2 <= n:
    numpy's ``P @ T[:3, :3].T + T[:3, 3]`` (``Robot.points_world``), the same bits.

    numpy hands a product of two or more rows to OpenBLAS's dgemm, whose kernels (Haswell's, under the pin of
    repro/__init__.py) sum each entry's three products as fma(p_2, R_j2, fma(p_1, R_j1, p_0 R_j0)); the translation
    is numpy's add after it. Measured equal on 20,000 random rotations for 2-16 rows, row- and column-major T
    (tests/test_swc.py). One row goes to dgemv instead, whose sums on DART's column-major T are ``body_point``'s.
    """
    for i in range(n):
        p0, p1, p2 = P[i, 0], P[i, 1], P[i, 2]
        for j in range(3):
            out[i, j] = fma(p2, T[j, 2], fma(p1, T[j, 1], p0 * T[j, 0])) + T[j, 3]


@njit
def body_point_velocity(T, V, p):
    """World velocity (m/s, a 3-tuple) v_o + w x (p - o) of the world point p of the body at T moving with
    V = [w; v_o] (DART's spatial velocity in the world frame, rad/s and m/s)."""
    dx, dy, dz = p[0] - T[0, 3], p[1] - T[1, 3], p[2] - T[2, 3]
    return V[3] + (V[1] * dz - V[2] * dy), V[4] + (V[2] * dx - V[0] * dz), V[5] + (V[0] * dy - V[1] * dx)


def rpy_from_matrix(R: np.ndarray) -> np.ndarray:
    """(roll, pitch, yaw) in rad with R = Rz(yaw) Ry(pitch) Rx(roll)."""
    pitch = np.arcsin(np.clip(-R[2, 0], -1.0, 1.0))
    return np.array([np.arctan2(R[2, 1], R[2, 2]), pitch, np.arctan2(R[1, 0], R[0, 0])])


def matrix_from_rpy(rpy) -> np.ndarray:
    """R = Rz(yaw) Ry(pitch) Rx(roll) as an array (``rpy_matrix``)."""
    r, p, y = (float(a) for a in rpy)
    return np.array(rpy_matrix(r, p, y))


def rotation_error(R: np.ndarray, R_des: np.ndarray) -> np.ndarray:
    """World-frame rotation vector e (rad) of R R_des^T as an array (``rotation_vector_error``)."""
    return np.array(rotation_vector_error(np.ascontiguousarray(R, dtype=float), np.ascontiguousarray(R_des, dtype=float)))


def quaternion_from_matrix(R: np.ndarray) -> np.ndarray:
    """Unit quaternion (w, x, y, z) of a rotation matrix, w >= 0."""
    w = np.sqrt(max(0.0, 1.0 + R[0, 0] + R[1, 1] + R[2, 2])) / 2.0
    x = np.copysign(np.sqrt(max(0.0, 1.0 + R[0, 0] - R[1, 1] - R[2, 2])) / 2.0, R[2, 1] - R[1, 2])
    y = np.copysign(np.sqrt(max(0.0, 1.0 - R[0, 0] + R[1, 1] - R[2, 2])) / 2.0, R[0, 2] - R[2, 0])
    z = np.copysign(np.sqrt(max(0.0, 1.0 - R[0, 0] - R[1, 1] + R[2, 2])) / 2.0, R[1, 0] - R[0, 1])
    q = np.array([w, x, y, z])
    return q / np.linalg.norm(q)
