"""Floating points (eqs. 14-15) and yaw moments (eqs. 19-21): signs on hand-computed values.

What the terms do to the robot (the swing sole tracks, the ground carries the swing reaction, the
heading error decays, eq. 20 leaves less base yaw, the couple of eq. 21 is the commanded yaw moment
measured on the simulator's corner forces) is tests/test_terms.py's.
"""
import numpy as np
import pytest

from repro.control.distribution import distribute_contact_forces
from repro.control.swing import compensate_gaf, floating_point_forces, moment_zmp_shift
from repro.control.yaw import heading_moment, yaw_contact_forces

SOLE = np.array([[-0.05, 0.04, 0.0], [-0.05, 0.14, 0.0], [0.10, 0.14, 0.0], [0.10, 0.04, 0.0]])


def test_floating_force_pulls_towards_the_target():
    f = np.zeros((1, 3))
    floating_point_forces(np.array([[0.1, 0.0, 0.2]]), np.zeros((1, 3)), np.array([[0.0, 0.0, 0.3]]), np.zeros((1, 3)), 1,
                          np.full(3, 1000.0), np.full(3, 10.0), f)
    np.testing.assert_allclose(f, [[-100.0, 0.0, 100.0]])


def test_floating_force_damps_the_points_velocity():
    """At the target, moving at 0.2 m/s up: eq. 14's D term pushes down, with the vertical gain of a per-axis pair."""
    f = np.zeros((1, 3))
    floating_point_forces(np.zeros((1, 3)), np.array([[0.0, 0.0, 0.2]]), np.zeros((1, 3)), np.zeros((1, 3)), 1,
                          np.full(3, 1000.0), np.array([10.0, 10.0, 80.0]), f)
    np.testing.assert_allclose(f, [[0.0, 0.0, -16.0]])


def test_support_forces_stay_at_the_compensated_gaf():
    """With eq. 15 the contact forces sum to f_P - sum f_F, and the CoP stays the desired ZMP."""
    f_P = np.array([10.0, -5.0, -700.0])
    f_F = np.array([[30.0, 0.0, 40.0], [-5.0, 12.0, 3.0]])
    f_comp = f_P.copy()
    compensate_gaf(f_comp, f_F, len(f_F))
    f_S = distribute_contact_forces(f_comp, np.array([0.02, 0.09]), SOLE)
    np.testing.assert_allclose(f_S.sum(axis=0) + f_F.sum(axis=0), f_P, atol=1e-9)


def test_moment_shift_makes_the_ground_supply_the_floating_forces_roll_and_pitch_moment():
    """The contact forces at the ZMP moved by ``moment_zmp_shift`` put on the robot, about the CoM, the roll and pitch
    moment of the floating forces' couple (+f_F at the points, -f_F at the CoM); a forward swing force on a sole below
    the CoM moves the centre of pressure forward, a leftward one moves it left."""
    r_C = np.array([0.02, 0.05, 0.70])
    r_F = np.array([[0.30, -0.05, 0.06], [0.45, -0.05, 0.06], [0.45, -0.15, 0.06], [0.30, -0.15, 0.06]])
    f_F = np.array([[50.0, 0.0, 10.0], [60.0, 5.0, 0.0], [40.0, 0.0, -5.0], [55.0, -3.0, 2.0]])
    f_P = np.array([-20.0, 8.0, -735.0])  # the GAF (on the ground), its line through the CoM
    dx, dy = moment_zmp_shift(r_F, f_F, len(f_F), r_C, f_P[2])
    assert dx > 0.0  # 205 N forward, 0.64 m below the CoM
    h = r_C[2]
    zmp = r_C[:2] + h * f_P[:2] / (-f_P[2]) + (dx, dy)
    f_S = distribute_contact_forces(f_P, zmp, SOLE + [0.0, -0.2, 0.0])
    pts = SOLE + [0.0, -0.2, 0.0]
    on_robot = np.cross(pts - r_C, -f_S).sum(axis=0)  # the ground's forces -f_S on the robot, about the CoM
    couple = np.cross(r_F - r_C, f_F).sum(axis=0)
    np.testing.assert_allclose(on_robot[:2], couple[:2], atol=1e-9)
    _, dy_left = moment_zmp_shift(r_F[:1], np.array([[0.0, 100.0, 0.0]]), 1, r_C, f_P[2])
    assert dy_left > 0.0


def test_yaw_forces_are_a_pure_couple_with_the_wanted_moment_on_the_robot():
    tau = 12.0  # N m wanted on the robot
    f = yaw_contact_forces(tau, SOLE)  # forces the robot applies to the ground
    np.testing.assert_allclose(f.sum(axis=0), 0.0, atol=1e-12)
    for origin in (np.zeros(3), np.array([0.3, -0.2, 0.0])):  # a pure couple: the same about any point
        r = SOLE - origin
        on_robot = -np.sum(r[:, 0] * f[:, 1] - r[:, 1] * f[:, 0])  # the ground's moment, -f at r, written out
        assert on_robot == pytest.approx(tau)


def test_heading_moment_opposes_the_error_and_wraps():
    assert heading_moment(0.1, 0.0, 0.0, 1000, 10) == pytest.approx(-100.0)
    assert heading_moment(np.pi - 0.01, -np.pi + 0.01, 0.0, 1000, 10) == pytest.approx(20.0)
