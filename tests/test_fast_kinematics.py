"""The vectorised hot paths equal their straightforward per-point versions (docs/performance.md).

A regression guard, not evidence: it holds one copy of the code to another. The evidence that the laws
are right is physical (tests/test_terms.py, whose sign mutations `make mutations` catches in both loops)
and symbolic (`repro verify`).

``Robot.points_world / points_velocity / points_jacobian`` were rewritten for speed (one transform
per body, numpy on all points at once). Each is compared here with the plain per-point formula it
replaced, at 10 seeded random configurations, to 1e-12 (absolute, in m, m/s and Jacobian entries
of order 1; the fast versions do the same floating-point operations in the same order, so the
actual difference is 0 on this machine, which is what keeps traces byte-identical). The corner
springs are one numba kernel since issue 21: tests/test_contact.py checks their laws.
"""
from __future__ import annotations

import dartpy as dart
import numpy as np
import pytest

from repro.model.robot import N_BASE, cross_rows, load_robot, skew

TOL = 1e-12
SEEDS = range(10)
W = dart.dynamics.Frame.World()


# --- the straightforward versions (as first written, one point at a time) ----------------------
def ref_points_world(body, pts):
    T = body.getWorldTransform()
    return np.array([np.asarray(T.rotation()) @ p + np.asarray(T.translation()) for p in pts])


def ref_points_velocity(body, pts):
    V = np.asarray(body.getSpatialVelocity(W, W))
    o = np.asarray(body.getWorldTransform().translation())
    return np.array([V[3:] + np.cross(V[:3], p - o) for p in ref_points_world(body, pts)])


def ref_points_jacobian(skel, body, pts):
    J = np.asarray(skel.getWorldJacobian(body))[:, N_BASE:]
    Jc = np.asarray(skel.getCOMLinearJacobian())[:, N_BASE:]
    o = np.asarray(body.getWorldTransform().translation())
    return np.vstack([J[3:] - skew(p - o) @ J[:3] - Jc for p in ref_points_world(body, pts)])


# --- fixtures ----------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def robot():
    return load_robot("model_i")


def randomize(robot, rng, scale=0.5):
    n = robot.skel.getNumDofs()
    robot.skel.setPositions(rng.normal(scale=scale, size=n))
    robot.skel.setVelocities(rng.normal(size=n))


# --- kinematics --------------------------------------------------------------------------------
@pytest.mark.parametrize("seed", SEEDS)
def test_points_world_velocity_jacobian_equal_per_point_versions(robot, seed):
    rng = np.random.default_rng(seed)
    randomize(robot, rng)
    for foot in robot.feet.values():
        for pts in (foot.corners_local, foot.centre_local[None], rng.normal(scale=0.1, size=(7, 3))):
            np.testing.assert_allclose(robot.points_world(foot.body, pts), ref_points_world(foot.body, pts), rtol=0, atol=TOL)
            np.testing.assert_allclose(robot.points_velocity(foot.body, pts), ref_points_velocity(foot.body, pts), rtol=0, atol=TOL)
            J = robot.points_jacobian(foot.body, pts)
            assert J.shape == (3 * len(pts), robot.n_joints)
            np.testing.assert_allclose(J, ref_points_jacobian(robot.skel, foot.body, pts), rtol=0, atol=TOL)
            J_body = robot.body_jacobian_joints(foot.body)
            np.testing.assert_allclose(robot.points_jacobian(foot.body, pts, J_body), J, rtol=0, atol=0)


@pytest.mark.parametrize("seed", SEEDS)
def test_rotation_and_world_transform_are_the_world_transform(robot, seed):
    randomize(robot, np.random.default_rng(seed))
    for body in (robot.feet["left"].body, robot.skel.getBodyNode("hat")):
        T = body.getWorldTransform()
        np.testing.assert_array_equal(robot.rotation(body), np.asarray(T.rotation()))
        np.testing.assert_array_equal(robot.world_transform(body)[:3, 3], np.asarray(T.translation()))
        np.testing.assert_array_equal(robot.angular_velocity(body), np.asarray(body.getAngularVelocity(W, W)))


@pytest.mark.parametrize("seed", SEEDS)
def test_cross_rows_is_the_cross_product(seed):
    rng = np.random.default_rng(seed)
    a, b, w = rng.normal(size=(8, 3)), rng.normal(size=(8, 3)), rng.normal(size=3)
    np.testing.assert_array_equal(cross_rows(a, b), np.cross(a, b))
    np.testing.assert_array_equal(cross_rows(w, b), np.cross(w, b))
    # and it is a cross product: orthogonal to both factors, e_x x e_y = e_z
    assert np.allclose((cross_rows(a, b) * a).sum(axis=1), 0.0, atol=1e-12)
    np.testing.assert_array_equal(cross_rows(np.eye(3)[0], np.eye(3)[1][None]), [[0.0, 0.0, 1.0]])
