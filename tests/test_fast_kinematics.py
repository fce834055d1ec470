"""The vectorised hot paths equal their straightforward per-point versions (docs/performance.md).

A regression guard, not evidence: it holds one copy of the code to another. The evidence that the laws
are right is physical (tests/test_terms.py, whose sign mutations `make mutations` catches in both loops)
and symbolic (`repro verify`).

``Robot.points_world / points_velocity / points_jacobian`` and ``CornerSprings.evaluate / apply``
were rewritten for speed (one transform per body, numpy on all points at once). Each is compared
here with the plain per-point formula it replaced, at 10 seeded random configurations, to
1e-12 (absolute, in m, m/s, N, N m and Jacobian entries of order 1; the fast versions do the
same floating-point operations in the same order, so the actual difference is 0 on this
machine, which is what keeps traces byte-identical).
"""
from __future__ import annotations

import dartpy as dart
import numpy as np
import pytest

from repro.schema import ContactCfg
from repro.model.pose import stand
from repro.model.robot import N_BASE, cross_rows, load_robot, skew
from repro.sim.contact import ContactState, CornerSprings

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


class RefCornerSprings:
    """Corner springs one corner at a time: the model of repro/sim/contact.py's docstring."""

    def __init__(self, feet, cfg, ground_z=0.0):
        self.feet, self.cfg, self.gz = feet, cfg, ground_z
        self.anchor = np.full((4 * len(feet), 2), np.nan)

    def evaluate(self):
        c = self.cfg
        P = np.vstack([ref_points_world(f.body, f.corners_local) for f in self.feet])
        V = np.vstack([ref_points_velocity(f.body, f.corners_local) for f in self.feet])
        F = np.zeros_like(P)
        active = np.zeros(len(P), bool)
        for i, (p, v) in enumerate(zip(P, V)):
            d = self.gz - p[2]
            if d <= 0:
                self.anchor[i] = np.nan
                continue
            active[i] = True
            fn = max(0.0, c.stiffness * d - c.damping * v[2])
            if np.isnan(self.anchor[i, 0]):
                self.anchor[i] = p[:2]
            ft = -c.tangential_stiffness * (p[:2] - self.anchor[i]) - c.tangential_damping * v[:2]
            if np.linalg.norm(ft) > c.friction * fn:
                ft *= c.friction * fn / np.linalg.norm(ft)
                self.anchor[i] = p[:2] + ft / c.tangential_stiffness
            F[i] = [ft[0], ft[1], fn]
        return P, F, active

    def apply(self, P, F, active):
        for k, f in enumerate(self.feet):
            o = np.asarray(f.body.getWorldTransform().translation())
            for i in range(4 * k, 4 * k + 4):
                if active[i]:
                    f.body.addExtForce(F[i], np.zeros(3), False, True)
                    f.body.addExtTorque(np.cross(P[i] - o, F[i]), False)


# --- fixtures ----------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def robot():
    return load_robot("model_i")


def randomize(robot, rng, scale=0.5):
    n = robot.skel.getNumDofs()
    robot.skel.setPositions(rng.normal(scale=scale, size=n))
    robot.skel.setVelocities(rng.normal(size=n))


def near_ground(robot, rng, q0):
    """A standing pose perturbed so that some corners are in the ground and some in the air."""
    n = robot.skel.getNumDofs()
    q = q0 + np.concatenate([rng.normal(scale=0.03, size=3), rng.normal(scale=0.003, size=3), rng.normal(scale=0.02, size=n - 6)])
    robot.skel.setPositions(q)
    robot.skel.setVelocities(rng.normal(scale=0.3, size=n))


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


# --- contact -----------------------------------------------------------------------------------
def test_corner_springs_equal_per_corner_model_through_touchdown_slip_and_liftoff(robot):
    """40 perturbed standing states in sequence (anchors carried over): forces, anchors, moments."""
    cfg = ContactCfg()
    rng = np.random.default_rng(0)
    stand(robot, 0.6, sink=0.0005)
    q0 = np.asarray(robot.skel.getPositions()).copy()
    fast, ref = CornerSprings(robot, cfg), RefCornerSprings([robot.feet[s] for s in ("left", "right")], cfg)
    seen = {"air": 0, "ground": 0, "slip": 0}
    for _ in range(40):
        near_ground(robot, rng, q0)
        anchors_before = ref.anchor.copy()
        P, F, active = ref.evaluate()
        state = fast.evaluate()
        assert isinstance(state, ContactState)
        np.testing.assert_array_equal(state.active, active)
        np.testing.assert_allclose(state.points, P, rtol=0, atol=TOL)
        np.testing.assert_allclose(state.forces, F, rtol=0, atol=1e-9)  # N; forces of order 1e2
        np.testing.assert_allclose(fast.anchor, ref.anchor, rtol=0, atol=TOL, equal_nan=True)
        assert np.all(state.forces[:, 2] >= 0.0) and np.all(state.forces[~active] == 0.0)
        seen["air"] += int((~active).sum())
        seen["ground"] += int(active.sum())
        moved = active & ~np.isnan(anchors_before[:, 0]) & (np.abs(ref.anchor - anchors_before).max(axis=1) > 0)
        seen["slip"] += int(moved.sum())
        # the applied wrench: one force and moment per foot equals the per-corner forces
        for f in ref.feet:
            f.body.clearExternalForces()
        ref.apply(P, F, active)
        wrench_ref = [np.asarray(f.body.getExternalForceGlobal()).copy() for f in ref.feet]
        for f in ref.feet:
            f.body.clearExternalForces()
        fast.apply(state)
        wrench_fast = [np.asarray(f.body.getExternalForceGlobal()).copy() for f in ref.feet]
        for f in ref.feet:
            f.body.clearExternalForces()
        np.testing.assert_allclose(np.array(wrench_fast), np.array(wrench_ref), rtol=0, atol=1e-9)
        # without recorded origins apply() asks DART for them: same wrench
        fast.apply(ContactState(state.points, state.forces, state.active))
        np.testing.assert_allclose(np.array([np.asarray(f.body.getExternalForceGlobal()) for f in ref.feet]),
                                   np.array(wrench_fast), rtol=0, atol=0)
        for f in ref.feet:
            f.body.clearExternalForces()
    # the sequence exercised every branch: corners in the air, in the ground, and slipping
    assert min(seen.values()) > 0, seen
