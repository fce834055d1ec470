"""Eqs. 9-11 and 16-18: the distributed forces realise the GAF, the ZMP and the yaw moment.

Checked against quantities written out here (the centre of pressure of eq. 8, the yaw moment of
eq. 16 as cross products) and against numpy's least-squares solver (an SVD, another algorithm
for the minimum-norm solution), not against the module's own matrices. That the simulator
realises the forces is tests/test_terms.py's ``test_eq10_11_*`` and ``test_eq21_*``.
"""
import numpy as np
import pytest

from repro.control.distribution import (centre_of_pressure, command_values, distribute_contact_forces,
                                        distribute_yaw_moment, distribution_matrix, min_norm_right_inverse,
                                        moment_matrix)

rng = np.random.default_rng(7)
FEET = np.array([[-0.05, 0.04, 0], [-0.05, 0.14, 0], [0.10, 0.14, 0], [0.10, 0.04, 0],
                 [-0.05, -0.14, 0], [-0.05, -0.04, 0], [0.10, -0.04, 0], [0.10, -0.14, 0]], dtype=float)


@pytest.mark.parametrize("seed", range(10))
def test_forces_sum_to_the_gaf_and_their_cop_is_the_zmp(seed):
    r = np.random.default_rng(seed)
    f_P = np.array([r.normal(0, 50), r.normal(0, 50), -r.uniform(300, 900)])
    zmp = np.array([r.uniform(-0.05, 0.10), r.uniform(-0.14, 0.14)])
    f = distribute_contact_forces(f_P, zmp, FEET)
    np.testing.assert_allclose(f.sum(axis=0), f_P, atol=1e-9)
    cop = (FEET[:, :2] * f[:, 2:3]).sum(axis=0) / f[:, 2].sum()  # eq. 8 written out
    np.testing.assert_allclose(cop, zmp, atol=1e-12)
    np.testing.assert_allclose(centre_of_pressure(f, FEET), zmp, atol=1e-12)


@pytest.mark.parametrize("seed", range(10))
def test_vertical_forces_are_the_least_norm_ones_with_that_cop(seed):
    """Eq. 10 is the minimum-norm solution: numpy's SVD least squares on the rows sum f_z = F, sum x f_z = x_P F,
    sum y f_z = y_P F (written out) gives the same forces."""
    r = np.random.default_rng(seed)
    F = -r.uniform(300, 900)
    zmp = np.array([r.uniform(-0.05, 0.10), r.uniform(-0.14, 0.14)])
    rows = np.vstack([np.ones(len(FEET)), FEET[:, 0], FEET[:, 1]])
    fz = np.linalg.lstsq(rows, np.array([F, zmp[0] * F, zmp[1] * F]), rcond=None)[0]
    np.testing.assert_allclose(distribute_contact_forces(np.array([0.0, 0.0, F]), zmp, FEET)[:, 2], fz, atol=1e-9)


def test_min_norm_right_inverse_is_a_right_inverse_and_minimal():
    A = distribution_matrix(FEET)
    Ap = min_norm_right_inverse(A)
    np.testing.assert_allclose(A @ Ap, np.eye(3), atol=1e-12)
    b = np.array([0.01, -0.02, 1.0])
    x = Ap @ b
    null = np.linalg.svd(A)[2][3:]  # any other solution adds a null-space component
    for n in null:
        assert np.linalg.norm(x + 0.1 * n) > np.linalg.norm(x)


def test_the_printed_inverse_cannot_be_formed():
    """Erratum of eq. 10: A_z^T A_z is 8 x 8 of rank 3."""
    A = distribution_matrix(FEET)
    assert np.linalg.matrix_rank(A.T @ A) == 3


def test_yaw_moment_of_b_sharp_tau_is_tau():
    B = moment_matrix(FEET)
    tau = 3.7
    f = distribute_yaw_moment(tau, FEET)
    assert float((B @ f.reshape(-1))[0]) == pytest.approx(tau)
    yaw = np.sum(FEET[:, 0] * f[:, 1] - FEET[:, 1] * f[:, 0])  # eq. 16 written out
    assert yaw == pytest.approx(tau)


def test_yaw_forces_are_the_least_norm_ones_with_that_moment():
    """Eq. 18: B^# tau is the smallest set of horizontal forces with yaw moment tau; numpy's SVD least squares
    on the row of eq. 16 written out (x_j f_yj - y_j f_xj) gives the same forces."""
    row = np.column_stack([-FEET[:, 1], FEET[:, 0]]).reshape(1, -1)  # [f_x1, f_y1, ...] -> sum_j x_j f_yj - y_j f_xj
    f = np.linalg.lstsq(row, np.array([3.7]), rcond=None)[0].reshape(-1, 2)
    np.testing.assert_allclose(distribute_yaw_moment(3.7, FEET), f, atol=1e-12)


def _command_values_numpy(f_S, points):
    """``command_values``'s array form, as it was written before its kernel: numpy's sums and centre of pressure."""
    f = np.asarray(f_S, dtype=float).reshape(-1, 3)
    total = f.sum(axis=0)
    zmp = centre_of_pressure(f, np.asarray(points)) if -total[2] > 1.0 else np.full(2, np.nan)
    return [float(zmp[0]), float(zmp[1]), *(-total).tolist()]


def test_command_values_are_numpys_bit_for_bit():
    """``command_columns`` (compiled) gives the array form's bits: the sums in numpy's orders (in order from 0.0 over
    the points per axis, the vertical force's pairwise below and above 8 and 128 points), signed zeros, NaN, and
    the ZMP NaN at 1 N or less."""
    r = np.random.default_rng(21)
    for n in [1, 2, 3, 4, 7, 8, 9, 15, 16, 17, 24, 127, 128, 129, 300] * 40:
        f = r.normal(size=(n, 3)) * 10.0 ** r.integers(-3, 4)
        f[:, 2] -= r.uniform(0.0, 3.0) * n
        if r.random() < 0.2:
            f[r.integers(n), r.integers(3)] = -0.0
        if r.random() < 0.05:
            f[r.integers(n), r.integers(3)] = np.nan
        p = r.normal(size=(n, 3))
        assert np.array(command_values(f, p)).tobytes() == np.array(_command_values_numpy(f, p)).tobytes()
    assert np.isnan(command_values(np.zeros((0, 3)), np.zeros((0, 3)))).all()
