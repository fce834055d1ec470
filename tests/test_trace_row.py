"""The trace row (repro/trace_row.py), the same code in both loops: each entry is the quantity its column names.

A posed state written by hand: the pelvis turned by a known yaw, pitched HAT, two feet with known
corner forces. Tolerance 1e-12 (m, rad, N: every entry is a few double-precision operations on
inputs of order 1-1000).
"""
import numpy as np
import pytest

from repro import trace_row as tr
from repro.control.rotations import matrix_from_rpy

TOL = 1e-12
N_JOINTS = 3
BASE_RPY = (0.1, -0.2, 0.3)  # rad


def _quaternion_zyx(roll, pitch, yaw):
    """(w, x, y, z) of Rz(yaw) Ry(pitch) Rx(roll): the product of the three axis quaternions."""
    cr, sr, cp, sp, cy, sy = (f(a / 2) for a in (roll, pitch, yaw) for f in (np.cos, np.sin))
    return [cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy]


def _transform(rpy, p):
    T = np.eye(4)
    T[:3, :3] = matrix_from_rpy(rpy)
    T[:3, 3] = p
    return T


def _row(forces, active, f_S=np.zeros((0, 3)), acc=None):
    """row_fill on bodies: the pelvis at (0.1, 0.2, 0.8) turned by BASE_RPY, the HAT by (0.05, -0.1, 0.2), two feet."""
    T = np.array([_transform(BASE_RPY, (0.1, 0.2, 0.8)), _transform((0.05, -0.1, 0.2), (0.0, 0.0, 1.0)),
                  _transform((0.0, 0.0, 0.0), (0.0, 0.1, 0.05)), _transform((0.0, 0.02, -0.1), (0.0, -0.1, 0.05))])
    points = np.array([[x, y, 0.0] for y0 in (0.1, -0.1) for x, y in ((-0.05, y0 - 0.04), (-0.05, y0 + 0.04),
                                                                        (0.15, y0 + 0.04), (0.15, y0 - 0.04))])
    q, dq, tau = np.arange(6.0 + N_JOINTS), -np.arange(6.0 + N_JOINTS), np.array([1.0, 2.0, 3.0])
    acc = np.array([10.0, 20.0, 7000.0, 5.0, 0.0, 0.0, 10.0]) if acc is None else acc
    row = np.zeros(tr.ROW_FIXED + 3 * N_JOINTS)
    tr.row_fill(row, T, np.array([0.0, 0.1, 0.7]), np.array([0.2, 0.0, -0.1]), q, dq, tau, forces, points,
                active, acc, np.array([0.03, -0.01]), f_S, len(f_S), 1.0, np.array([2, 3]),
                np.array([[0.0, 0.0, -0.05], [0.0, 0.0, -0.05]]), 1, 4)
    return row, acc, points


def test_attitudes_positions_and_sums_are_the_columns_quantities():
    forces = np.zeros((8, 3))
    forces[:, 2] = 90.0
    row, acc, _ = _row(forces, np.ones(8, dtype=np.bool_))
    np.testing.assert_allclose(row[tr.RW_COM:tr.RW_GRF], [0.0, 0.1, 0.7, 0.2, 0.0, -0.1], atol=TOL)
    g = tr.RW_GRF
    np.testing.assert_allclose(row[g:g + 3], [1.0, 2.0, 700.0], atol=TOL)  # the mean over the 10 steps summed
    np.testing.assert_allclose(row[g + 3:g + 5], [0.05, 0.0], atol=TOL)  # equal forces: the corners' centroid
    np.testing.assert_allclose(row[g + 5:g + 7], [0.03, -0.01], atol=TOL)
    np.testing.assert_allclose(row[g + 7:g + 10], [0.05, -0.1, 0.2], atol=TOL)  # HAT roll, pitch, yaw
    b = tr.RW_BASE
    np.testing.assert_allclose(row[b:b + 3], [0.1, 0.2, 0.8], atol=TOL)
    np.testing.assert_allclose(row[b + 3:b + 7], _quaternion_zyx(*BASE_RPY), atol=TOL)
    assert row[b + 7] == pytest.approx(BASE_RPY[2], abs=TOL)
    np.testing.assert_allclose(row[b + 8:b + 15], [0.0, 0.1, 0.0, 0.0, 0.0, 0.0, 1.0], atol=TOL)  # left sole
    centre = matrix_from_rpy((0.0, 0.02, -0.1)) @ [0.0, 0.0, -0.05] + [0.0, -0.1, 0.05]
    np.testing.assert_allclose(row[b + 15:b + 22], [*centre, 0.0, 0.02, -0.1, 1.0], atol=TOL)  # right sole, pitched
    p = tr.RW_PUSH
    np.testing.assert_allclose(row[p:p + 3], [0.5, 0.0, 0.0], atol=TOL)
    j = tr.RW_JOINTS
    np.testing.assert_array_equal(row[j:j + 3 * N_JOINTS], [6, 7, 8, -6, -7, -8, 1, 2, 3])
    assert not acc.any()  # the sums start again after a row


def test_measured_zmp_is_the_centre_of_pressure_of_the_touching_corners_and_nan_in_flight():
    rng = np.random.default_rng(0)
    forces = np.zeros((8, 3))
    forces[:, 2] = rng.uniform(10.0, 200.0, 8)
    active = np.array([True, True, False, True, False, False, True, True])
    row, _, points = _row(forces, active)
    w = forces[active, 2]
    np.testing.assert_allclose(row[tr.RW_GRF + 3:tr.RW_GRF + 5], (points[active, :2] * w[:, None]).sum(0) / w.sum(), atol=TOL)
    assert row[tr.RW_BASE + 14] == 1.0 and row[tr.RW_BASE + 21] == 1.0  # both feet touch
    row, _, _ = _row(forces * 0.0 + [0.0, 0.0, 0.1], np.ones(8, dtype=np.bool_))  # 0.8 N in all: no ZMP
    assert np.isnan(row[tr.RW_GRF + 3:tr.RW_GRF + 5]).all()
    row, _, _ = _row(np.zeros((8, 3)), np.zeros(8, dtype=np.bool_))
    assert row[tr.RW_BASE + 14] == 0.0 and row[tr.RW_BASE + 21] == 0.0


def test_commanded_forces_are_counted_pulling_and_outside_the_cone():
    """f_S on the ground: normal n = -f_z. One pulls (n < 0), one pushes outside mu = 1, one inside, one on the edge."""
    f_S = np.array([[0.0, 0.0, 10.0], [30.0, 40.0, -40.0], [3.0, 4.0, -40.0], [30.0, 40.0, -50.0]])
    row, _, _ = _row(np.zeros((8, 3)), np.zeros(8, dtype=np.bool_), f_S)
    assert row[tr.ROW_FIXED + 3 * N_JOINTS - 2:].tolist() == [1.0, 1.0]


def test_assemble_splices_the_references_in_the_columns_order():
    class Refs:
        com, com_velocity, torso_rpy = np.array([7.0, 8.0, 9.0]), np.array([0.4, 0.0, 0.0]), np.array([0.1, 0.2, 0.3])

    kin = np.arange(float(tr.ROW_FIXED + 3 * N_JOINTS))
    out = tr.assemble(1.5, kin, Refs, [-1.0, -2.0, -3.0], [2.0, np.nan, np.nan, np.nan], [11.0, 12.0],
                      [21.0, 22.0], [31.0])
    head = [1.5, *kin[:6], 7.0, 8.0, 9.0, 0.4, *kin[6:16], 0.1, 0.2, 0.3, *kin[16:38], -1.0, -2.0, -3.0]
    np.testing.assert_array_equal(out[:len(head)], head)
    rest = out[len(head):]
    np.testing.assert_array_equal(rest[:len(kin) - 38], kin[38:])
    np.testing.assert_array_equal(rest[len(kin) - 38:], [2.0, np.nan, np.nan, np.nan, 11.0, 12.0, 21.0, 22.0, 31.0])
