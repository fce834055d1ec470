"""The compiled kinematics (repro/fast/kinematics.py) equal DART's at random states.

Each state: pelvis rotation vector of norm in [0, 2] rad (the first one 1e-10, the small-angle
branch), translation ~ N(0, 1) m, joints uniform in +-1.5 rad, velocities uniform in +-2 (rad/s,
m/s), set with skel.setPositions / setVelocities; 10 seeds on model I, 5 on model II and on a
hand-built skeleton with rotated joint offsets, a weld and a second free joint.

TOL = 1e-12, absolute, on every entry (m, rad/s, m/s, Jacobian entries in m or 1): the entries are
of order 1 to 10, and both sides compose chains of at most 11 joints in double precision, so they
agree to some 1e-15 (measured max differences, model I: T 2.2e-16, J 1.1e-15, V 2.1e-15,
com 0, com_vel 8.9e-16, J_com 5.6e-16; model II and the hand-built skeleton: at most 3.1e-15,
in V); any wrong formula or convention shows at 1e-3 or more.
"""
from __future__ import annotations

import dartpy as dart
import numpy as np
import pytest

from repro.errors import ModelError
from repro.fast.kinematics import Kinematics, tree_from_skeleton
from repro.model.robot import load_robot

TOL = 1e-12
W = dart.dynamics.Frame.World()
OUTPUTS = ("T", "J", "V", "com", "com_vel", "J_com")


def random_state(skel, seed):
    """A seeded (q, dq) as described in the module docstring, set on skel."""
    rng = np.random.default_rng(seed)
    n = skel.getNumDofs()
    u = rng.normal(size=3)
    q = np.r_[u / np.linalg.norm(u) * (1e-10 if seed == 0 else rng.uniform(0.0, 2.0)),
              rng.normal(size=3), rng.uniform(-1.5, 1.5, n - 6)]
    dq = rng.uniform(-2.0, 2.0, n)
    skel.setPositions(q)
    skel.setVelocities(dq)
    return q, dq


def dart_outputs(skel):
    """DART's values of the six outputs at skel's current state."""
    bodies = [skel.getBodyNode(i) for i in range(skel.getNumBodyNodes())]
    return {"T": np.array([b.getTransform().matrix() for b in bodies]),
            "J": np.array([skel.getWorldJacobian(b) for b in bodies]),
            "V": np.array([b.getSpatialVelocity(W, W) for b in bodies]),
            "com": skel.getCOM(), "com_vel": skel.getCOMLinearVelocity(),
            "J_com": skel.getCOMLinearJacobian()}


def max_differences(skel, seeds):
    """Per output, the max |compiled - DART| over the seeded states."""
    kin = Kinematics(tree_from_skeleton(skel))
    worst = dict.fromkeys(OUTPUTS, 0.0)
    for seed in seeds:
        kin.update(*random_state(skel, seed))
        for name, ref in dart_outputs(skel).items():
            worst[name] = max(worst[name], np.abs(getattr(kin, name) - ref).max())
    return worst


@pytest.fixture(scope="module")
def model_i():
    return load_robot("model_i").skel


@pytest.fixture(scope="module")
def model_i_differences(model_i):
    return max_differences(model_i, range(10))


@pytest.mark.parametrize("name", OUTPUTS)
def test_model_i_output_equals_dart(model_i_differences, name):
    """On model I, each output equals DART's (T, J, V, com, com_vel, J_com) to TOL."""
    assert model_i_differences[name] < TOL


def test_velocity_is_jacobian_times_dq(model_i):
    """V[b] = J[b] dq for every body (the velocity recursion agrees with the Jacobian one)."""
    kin = Kinematics(tree_from_skeleton(model_i))
    for seed in range(10):
        q, dq = random_state(model_i, seed)
        kin.update(q, dq)
        assert np.abs(kin.V - kin.J @ dq).max() < TOL


def test_model_ii_equals_dart():
    """On model II (arms, 32 bodies), every output equals DART's to TOL."""
    worst = max_differences(load_robot("model_ii").skel, range(5))
    assert max(worst.values()) < TOL, worst


def random_offset(rng):
    T = dart.math.Isometry3()
    T.set_rotation(dart.math.expMapRot(rng.normal(size=3)))
    T.set_translation(rng.normal(0.0, 0.2, 3))
    return T


def test_offsets_weld_and_inner_free_joint_equal_dart():
    """Joint offsets with rotations, a WeldJoint, and a FreeJoint under a moving body: all outputs
    equal DART's to TOL (the URDF models have translation-only offsets and one root free joint)."""
    rng = np.random.default_rng(7)
    skel = dart.dynamics.Skeleton("offsets")
    _, root = skel.createFreeJointAndBodyNodePair()
    parents = [root]
    for kind, up in (("rev", 0), ("weld", 1), ("rev", 2), ("rev", 0), ("free", 4), ("rev", 5)):
        create = {"rev": skel.createRevoluteJointAndBodyNodePair, "weld":
                  skel.createWeldJointAndBodyNodePair, "free": skel.createFreeJointAndBodyNodePair}
        joint, body = create[kind](parents[up])
        if kind == "rev":
            axis = rng.normal(size=3)
            joint.setAxis(axis / np.linalg.norm(axis))
        if kind != "free":
            joint.setTransformFromParentBodyNode(random_offset(rng))
            joint.setTransformFromChildBodyNode(random_offset(rng))
        parents.append(body)
    for body in parents:
        body.setMass(rng.uniform(0.5, 5.0))
        body.setLocalCOM(rng.normal(0.0, 0.1, 3))
    worst = max_differences(skel, range(5))
    assert max(worst.values()) < TOL, worst


def test_unsupported_joints_raise_model_error():
    """A BallJoint, or a FreeJoint with joint offsets, raises ModelError naming the joint."""
    skel = dart.dynamics.Skeleton("ball")
    _, root = skel.createFreeJointAndBodyNodePair()
    joint, _ = skel.createBallJointAndBodyNodePair(root)
    joint.setName("shoulder_ball")
    with pytest.raises(ModelError, match="shoulder_ball"):
        tree_from_skeleton(skel)
    skel = dart.dynamics.Skeleton("offset_free")
    joint, _ = skel.createFreeJointAndBodyNodePair()
    joint.setName("floating")
    joint.setTransformFromChildBodyNode(random_offset(np.random.default_rng(0)))
    with pytest.raises(ModelError, match="floating"):
        tree_from_skeleton(skel)


def test_partial_call_gives_the_full_calls_bits():
    """``full`` False (a plain physics step of the compiled loop): T, V and the Jacobians of the flagged bodies (the
    soles and their ancestors) are the full call's to the bit, the other bodies' Jacobians and the CoM untouched;
    every Jacobian column outside ``ancestor_columns`` is exactly 0."""
    from repro.fast.kinematics import jacobian_bodies, kinematics

    robot = load_robot("model_i")
    skel = robot.skel
    tree = tree_from_skeleton(skel)
    feet = [robot.feet[s].body.getIndexInSkeleton() for s in ("left", "right")]
    jac = jacobian_bodies(tree.parent, feet)
    assert jac[0] == 1 and jac[feet].all() and not jac.all()
    full = Kinematics(tree)
    for seed in range(5):
        q, dq = random_state(skel, seed)
        full.update(q, dq)
        out = [np.full_like(getattr(full, name), 7.0) for name in OUTPUTS]
        out[1][:] = 0.0  # J: zeroed, as the contract asks
        J_stale = out[1].copy()
        kinematics(*tree, q, dq, *out, jac, False)
        T, J, V, com, com_vel, J_com = out
        assert np.array_equal(T, full.T) and np.array_equal(V, full.V)
        assert np.array_equal(J[jac == 1], full.J[jac == 1])
        assert np.array_equal(J[jac == 0], J_stale[jac == 0])
        assert (com == 7.0).all() and (com_vel == 7.0).all() and (J_com == 7.0).all()
        for b in range(len(tree.parent)):
            outside = np.setdiff1d(np.arange(len(q)), tree.cols[tree.col_ptr[b]:tree.col_ptr[b + 1]])
            assert (full.J[b][:, outside] == 0.0).all()
