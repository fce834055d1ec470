"""Eqs. 9-11 and 16-18: the distributed forces realise the GAF, the ZMP and the yaw moment."""
import numpy as np
import pytest

from repro.control.distribution import (centre_of_pressure, distribute_contact_forces, distribute_yaw_moment,
                                        distribution_matrix, min_norm_right_inverse, moment_matrix)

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
    np.testing.assert_allclose(centre_of_pressure(f, FEET), zmp, atol=1e-12)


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


def test_b_times_its_minimum_norm_inverse_is_one():
    """Eq. 18: B B^# = 1 with B^# = B^T (B B^T)^-1."""
    B = moment_matrix(FEET)
    B_sharp = B.T / float((B @ B.T)[0, 0])
    assert float((B @ B_sharp)[0, 0]) == pytest.approx(1.0)
