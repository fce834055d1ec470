"""The corner-spring contact (repro/sim/contact.py): the laws of its docstring, one property each.

Kernel tests put corners at chosen positions and velocities (k = 1e5 N/m, c = 300 N s/m,
k_t = 1e5 N/m, c_t = 300 N s/m, mu = 1, the configs' values); DART tests pose model I. Tolerances:
forces are of order 1e1-1e3 N and every input is exact to about 1e-16 m (kinematics composed in
double precision), so the laws hold to 1e-9 N; the last test compares two DART steps at 1e-12
(m/s, rad/s: velocities of order 1).
"""
import dartpy as dart
import numpy as np
import pytest

from repro.config import ContactCfg, load_config
from repro.model.pose import stand
from repro.model.robot import SIDES, load_robot
from repro.run import REPO_ROOT
from repro.sim import contact as cs
from repro.sim.world import Simulation

CFG = ContactCfg()
K, C, K_T, C_T, MU = CFG.stiffness, CFG.damping, CFG.tangential_stiffness, CFG.tangential_damping, CFG.friction
TOL = 1e-9  # N
WORLD = dart.dynamics.Frame.World()


def _forces(P, Vc, anchor=None):
    """corner_forces on the given corners; returns (F, active, anchor after)."""
    P, Vc = np.atleast_2d(np.asarray(P, float)), np.atleast_2d(np.asarray(Vc, float))
    anchor = np.full((len(P), 2), np.nan) if anchor is None else anchor
    F, active = np.zeros_like(P), np.zeros(len(P), dtype=np.bool_)
    cs.corner_forces(P, Vc, cs.contact_params(CFG), anchor, F, active)
    return F, active, anchor


@pytest.fixture
def standing():
    """Model I flat on both soles at rest, in a world with the corner springs."""
    cfg = load_config(REPO_ROOT / "configs" / "squat.yaml")
    robot = load_robot(cfg.model)
    sim = Simulation(robot, cfg.sim)
    return cfg, robot, sim


# --- the corners' kinematics, in each loop -----------------------------------------------------------
@pytest.mark.parametrize("seed", range(5))
def test_corner_positions_and_velocities_are_darts_in_both_loops(standing, seed):
    """At seeded random states the corners' world positions and velocities, as the Python loop (CornerSprings, numpy)
    and the compiled loop (``corners`` on DART's transforms and spatial velocities) compute them, equal DART's own
    point kinematics (transform times corner, ``getLinearVelocity`` at the corner) to 1e-12 m, m/s."""
    cfg, robot, sim = standing
    rng = np.random.default_rng(seed)
    skel = robot.skel
    skel.setPositions(rng.normal(scale=0.5, size=skel.getNumDofs()))
    skel.setVelocities(rng.normal(size=skel.getNumDofs()))
    feet = [robot.feet[s] for s in SIDES]
    P_dart = np.vstack([[np.asarray(f.body.getWorldTransform().multiply(c)) for c in f.corners_local] for f in feet])
    V_dart = np.vstack([[np.asarray(f.body.getLinearVelocity(c, WORLD, WORLD)) for c in f.corners_local] for f in feet])
    state = sim.contact.evaluate()
    np.testing.assert_allclose(state.points, P_dart, rtol=0, atol=1e-12)
    np.testing.assert_allclose(state.velocities, V_dart, rtol=0, atol=1e-12)
    np.testing.assert_allclose(sim.contact.corner_velocities(), V_dart, rtol=0, atol=1e-12)
    T = np.array([f.body.getTransform().matrix() for f in feet])
    V = np.array([f.body.getSpatialVelocity(WORLD, WORLD) for f in feet])
    P, Vc = np.zeros((8, 3)), np.zeros((8, 3))
    cs.corners(T, V, np.array([0, 1]), np.array([f.corners_local for f in feet]), P, Vc)
    np.testing.assert_allclose(P, P_dart, rtol=0, atol=1e-12)
    np.testing.assert_allclose(Vc, V_dart, rtol=0, atol=1e-12)


# --- the normal spring-damper ----------------------------------------------------------------------
@pytest.mark.parametrize("d", [2e-4, 9.2e-4, 3e-3])  # m
def test_a_sole_pressed_by_d_carries_k_d_per_corner(standing, d):
    """Both soles flat and at rest, d below the ground: every corner pushes up with k d, no tangential force."""
    cfg, robot, sim = standing
    stand(robot, cfg.initial.knee, sink=d)
    state = sim.contact.evaluate()
    assert state.active.all()
    np.testing.assert_allclose(state.forces[:, 2], K * d, rtol=0, atol=TOL)
    np.testing.assert_allclose(state.forces[:, :2], 0.0, rtol=0, atol=TOL)


def test_at_the_rest_penetration_the_corners_carry_the_weight(standing):
    """rest_penetration: the 8 corners' normal forces sum to m g (the state every run starts in)."""
    cfg, robot, sim = standing
    stand(robot, cfg.initial.knee, sink=cs.rest_penetration(robot.mass, cfg.sim.contact))
    state = sim.contact.evaluate()
    assert state.forces[:, 2].sum() == pytest.approx(robot.mass * 9.81, abs=1e-6)
    assert cs.rest_penetration(robot.mass, cfg.sim.contact) == pytest.approx(0.92e-3, abs=0.01e-3)  # m, docstring


def test_the_normal_damper_resists_the_penetration_rate_and_never_pulls():
    """f_n = k d - c v_z: sinking at 0.1 m/s adds c 0.1; rising faster than k d / c gives 0, not a pull."""
    d = 1e-3
    F, active, _ = _forces([[0.0, 0.0, -d]] * 3, [[0.0, 0.0, -0.1], [0.0, 0.0, 0.1], [0.0, 0.0, 2 * K * d / C]])
    assert active.all()
    np.testing.assert_allclose(F[:, 2], [K * d + C * 0.1, K * d - C * 0.1, 0.0], rtol=0, atol=TOL)


def test_a_corner_in_the_air_carries_nothing_and_forgets_its_anchor():
    """At or above the ground: no force, inactive, anchor NaN (a new touchdown sets a new one)."""
    anchor = np.array([[0.1, 0.2], [0.3, 0.4]])
    F, active, anchor = _forces([[0.1, 0.2, 0.0], [0.3, 0.4, 0.01]], [[0.0, 0.0, -1.0], [1.0, 0.0, -1.0]], anchor)
    assert not active.any() and np.all(F == 0.0) and np.isnan(anchor).all()


# --- tangential spring and Coulomb slip -------------------------------------------------------------
def test_a_sticking_corner_is_a_spring_to_its_touchdown_point():
    """Touchdown at p0 sets the anchor; displaced by 0.1 mm at rest the corner is pulled back by k_t 0.1 mm."""
    d, p0 = 1e-3, np.array([0.05, -0.02])
    _, _, anchor = _forces([[*p0, -d]], [[0.0, 0.0, 0.0]])
    np.testing.assert_array_equal(anchor[0], p0)
    delta = np.array([1e-4, -0.5e-4])  # m: |k_t delta| = 11 N < mu k d = 100 N
    F, _, anchor = _forces([[*(p0 + delta), -d]], [[0.0, 0.0, 0.0]], anchor)
    np.testing.assert_allclose(F[0, :2], -K_T * delta, rtol=0, atol=TOL)
    np.testing.assert_array_equal(anchor[0], p0)  # below the limit the anchor stays


@pytest.mark.parametrize("seed", range(10))
def test_a_sliding_corner_gets_mu_n_opposite_to_its_velocity(seed):
    """A corner sliding at 1-3 m/s in a seeded direction: |f_t| = mu f_n, f_t parallel to -v, over 20 steps of sliding."""
    rng = np.random.default_rng(seed)
    d, dt = 1e-3, 5e-4
    angle, speed = rng.uniform(0, 2 * np.pi), rng.uniform(1.0, 3.0)
    v = speed * np.array([np.cos(angle), np.sin(angle)])  # m/s: c_t |v| >= 300 N > mu k d = 100 N
    p, anchor = rng.normal(scale=0.1, size=2), None
    for _ in range(20):
        F, active, anchor = _forces([[*p, -d]], [[*v, 0.0]], anchor)
        f_n, f_t = F[0, 2], F[0, :2]
        assert active[0] and f_n == pytest.approx(K * d, abs=TOL)
        assert np.hypot(*f_t) == pytest.approx(MU * f_n, abs=TOL)
        np.testing.assert_allclose(f_t / np.hypot(*f_t), -v / speed, rtol=0, atol=1e-12)
        np.testing.assert_allclose(anchor[0], p + f_t / K_T, rtol=0, atol=1e-15)  # the spring alone at the limit
        p = p + v * dt


# --- the foot wrench --------------------------------------------------------------------------------
def test_the_foot_wrench_is_the_sum_of_the_corner_forces_and_their_moments():
    """foot_wrenches: F = sum f_i, M = sum (p_i - o) x f_i about the foot origin, at seeded corners and forces."""
    rng = np.random.default_rng(1)
    T = np.tile(np.eye(4), (2, 1, 1))
    T[:, :3, 3] = rng.normal(size=(2, 3))
    P, F = rng.normal(size=(8, 3)), rng.normal(scale=100.0, size=(8, 3))
    W = np.zeros((2, 6))
    cs.foot_wrenches(T, np.array([0, 1]), 4, P, F, W)
    for k in range(2):
        rows = slice(4 * k, 4 * k + 4)
        np.testing.assert_allclose(W[k, 3:], F[rows].sum(axis=0), rtol=0, atol=TOL)
        np.testing.assert_allclose(W[k, :3], np.cross(P[rows] - T[k, :3, 3], F[rows]).sum(axis=0), rtol=0, atol=TOL)


def test_a_sole_pressed_off_centre_gets_the_moment_of_its_corner_forces(standing):
    """One sole tilted about its heel edge (toe deeper): DART receives the foot force 4 k d_mean and the heel-to-toe
    moment of the corner forces, as external force and torque on the foot."""
    cfg, robot, sim = standing
    stand(robot, cfg.initial.knee, sink=1e-3)
    q = np.asarray(robot.skel.getPositions()).copy()
    q[6 + robot.joint_index("left_ankle_pitch")] += 0.01  # rad: the left toe goes down, the heel up
    robot.skel.setPositions(q)
    state = sim.contact.evaluate()
    foot = robot.feet["left"].body
    foot.clearExternalForces()
    sim.contact.apply(state)
    wrench = np.asarray(foot.getExternalForceGlobal())  # [moment about the world origin; force], world frame
    left = slice(0, 4)
    assert state.active[left].all() and np.ptp(state.forces[left, 2]) > 10.0  # N: toe and heel loaded unequally
    np.testing.assert_allclose(wrench[3:], state.forces[left].sum(axis=0), rtol=0, atol=TOL)
    np.testing.assert_allclose(wrench[:3], np.cross(state.points[left], state.forces[left]).sum(axis=0), rtol=0, atol=TOL)
    o = np.asarray(foot.getWorldTransform().translation())
    about_o = wrench[:3] - np.cross(o, wrench[3:])
    cop_moment = np.cross(state.points[left] - o, state.forces[left]).sum(axis=0)
    assert np.abs(about_o).max() > 1.0 and np.abs(about_o - cop_moment).max() < TOL  # N m: off-centre load, its moment
    foot.clearExternalForces()


def test_foot_wrenches_through_the_jacobian_move_dart_as_its_external_forces_do(standing):
    """One DART step with J^T [M; F] in the generalized forces (the compiled loop's way) gives the velocities
    of addExtForce/addExtTorque (the Python loop's) to 1e-12."""
    cfg, robot, sim = standing
    stand(robot, cfg.initial.knee, sink=cs.rest_penetration(robot.mass, cfg.sim.contact))
    skel = robot.skel
    rng = np.random.default_rng(3)
    q0 = np.asarray(skel.getPositions()).copy()
    q0[5] -= 0.002  # pressed in: every corner pushes
    dq0 = rng.normal(0, 0.3, skel.getNumDofs())
    tau = rng.normal(0, 20, robot.n_joints)
    push = np.array([120.0, -40.0, 10.0])
    bodies = [skel.getBodyNode(i) for i in range(skel.getNumBodyNodes())]
    after = []
    for mode in ("external forces", "generalized forces"):
        skel.setPositions(q0)
        skel.setVelocities(dq0)
        sim.contact.anchor[:] = np.nan
        state = sim.contact.evaluate()
        if mode == "external forces":
            sim.contact.apply(state)
            sim.push, sim.tau = push, tau
            sim.step_dynamics()
        else:
            T = np.array([b.getTransform().matrix() for b in bodies])
            J = np.array([skel.getWorldJacobian(b) for b in bodies])
            gen = np.zeros(skel.getNumDofs())
            feet = np.array([robot.feet[s].body.getIndexInSkeleton() for s in SIDES], dtype=np.int64)
            cs.generalized_forces(T, J, feet, 4, state.points, state.forces, push, 0, tau, gen)
            skel.setForces(gen)
            sim.world.step()
        after.append(np.asarray(skel.getVelocities()).copy())
    assert np.abs(after[0] - dq0).max() > 0.1
    np.testing.assert_allclose(after[1], after[0], rtol=0, atol=1e-12)


@pytest.mark.parametrize("seed", range(5))
def test_a_floating_points_position_and_velocity_are_darts(seed):
    """eq. 14 reads r_F and r_F' through ``rotations.body_point`` and ``body_point_velocity`` (v_o + w x (p - o)); at
    random states of model I they equal DART's point kinematics to 1e-12 (a cross product of the other sign, or the
    body frame's offset read as a world one, is off by the body's rotation rate times the lever, ~0.1-1 m/s here)."""
    from repro.control.rotations import body_point, body_point_velocity

    robot = load_robot("model_i")
    skel = robot.skel
    rng = np.random.default_rng(seed)
    skel.setPositions(rng.normal(scale=0.5, size=skel.getNumDofs()))
    skel.setVelocities(rng.normal(size=skel.getNumDofs()))
    for name in ("left_foot", "right_shank", "hat"):
        body = skel.getBodyNode(name)
        T = np.asarray(body.getTransform().matrix())
        V = np.asarray(body.getSpatialVelocity(WORLD, WORLD))
        for c in rng.normal(scale=0.1, size=(4, 3)):
            p = np.array(body_point(T, c))
            assert np.allclose(p, T[:3, :3] @ c + T[:3, 3], atol=1e-12)
            v = np.array(body_point_velocity(T, V, p))
            assert np.allclose(v, np.asarray(body.getLinearVelocity(c, WORLD, WORLD)), atol=1e-12), name
