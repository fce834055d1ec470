"""Signs and equations of the GAF layer (eqs. 5, 13, 23 and the ZMP truncation).

The sign of eq. 13 is pinned physically in tests/test_terms.py: standing, the CoM height holds
to 1e-4 m with M g in the GAF and sags 0.17 m without it, and the ground's measured force is the
commanded -f_P (``test_eq13_*``, ``test_eq10_11_ground_gives_the_commanded_gaf``).
"""
import numpy as np
import pytest

from repro.control.gaf import com_pd_force, desired_gaf, truncate_gaf_to_support
from repro.control.support import convex_hull, inside_polygon

M = 75.0  # kg


def gaf(f_u, fz_min):
    """f_P of the ``desired_gaf`` kernel (eq. 13) for f_u (N)."""
    f_P = np.zeros(3)
    desired_gaf(np.asarray(f_u, dtype=float), M, fz_min, f_P)
    return f_P


def pd(r_C, v_C, r_des, v_des, kp, kd):
    """f_u of the ``com_pd_force`` kernel (eq. 23)."""
    f_u = np.zeros(3)
    com_pd_force(*(np.asarray(x, dtype=float) for x in (r_C, v_C, r_des, v_des, kp, kd)), f_u)
    return f_u


def test_gaf_at_rest_is_the_weight_pressing_down():
    f_P = gaf(np.zeros(3), fz_min=0.0)
    np.testing.assert_allclose(f_P, [0, 0, -M * 9.81])


def test_lower_bound_keeps_a_pushing_vertical_reaction():
    f_P = gaf([0, 0, -2 * M * 9.81], fz_min=150.0)  # asks to pull the robot down
    assert f_P[2] == pytest.approx(-150.0)


def test_com_pd_pulls_back_towards_the_reference_and_nan_switches_off():
    f = pd([0.1, 0, 0.8], [0, 0, 0], [0, 0, 0.8], [0, 0, 0], kp=[100, 100, 5000], kd=[50, 50, 500])
    assert f[0] == pytest.approx(-10.0) and f[2] == 0.0
    f = pd([0.1, 0, 0.7], [0.2, 0, 0.1], [np.nan, 0, np.nan], [np.nan, 0, 0], kp=[100] * 3, kd=[50, 50, 500])
    assert f[0] == 0.0 and f[2] == pytest.approx(-50.0)  # z only damped, x free


SQUARE = convex_hull(np.array([[-0.05, -0.15], [0.10, -0.15], [0.10, 0.15], [-0.05, 0.15]]))


def test_zmp_inside_is_kept_and_lies_on_the_gaf_line():
    r_C = np.array([0.01, 0.02, 0.75])
    f_P = gaf([5.0, -3.0, 0.0], 0.0)
    z = truncate_gaf_to_support(f_P, r_C, SQUARE)
    assert not z.truncated
    # the line r_C + t f_P meets the ground at the ZMP
    t = -r_C[2] / f_P[2]
    np.testing.assert_allclose(r_C[:2] + t * f_P[:2], z.zmp, atol=1e-12)
    # a forward push on the CoM puts the ZMP behind it
    assert z.zmp[0] < r_C[0]


def test_truncated_zmp_is_on_the_polygon_and_the_gaf_recomputed_through_it():
    r_C = np.array([0.0, 0.0, 0.75])
    f_P = gaf([-400.0, 0.0, 0.0], 0.0)  # asks the ZMP far ahead
    z = truncate_gaf_to_support(f_P, r_C, SQUARE)
    assert z.truncated and z.zmp[0] == pytest.approx(0.10)
    assert inside_polygon(z.zmp, SQUARE, tol=1e-9)
    t = -r_C[2] / z.f_P[2]
    np.testing.assert_allclose(r_C[:2] + t * z.f_P[:2], z.zmp, atol=1e-12)
    assert z.f_P[2] == f_P[2]
