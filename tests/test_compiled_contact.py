"""The compiled corner springs, wrench mapping and energy book against the Python reference (repro.sim).

A regression guard, not evidence: it holds one copy of the code to another. The evidence that the laws
are right is physical (tests/test_terms.py, whose sign mutations `make mutations` catches in both loops)
and symbolic (`repro verify`).

The kinematic inputs here come from DART itself (transforms, spatial velocities, Jacobians), so
these tests hold ``repro.fast.contact`` alone to ``repro.sim.contact`` and ``repro.sim.energy``.
"""
import dartpy as dart
import numpy as np
import pytest

from repro.config import load_config
from repro.fast import contact as fc
from repro.model.pose import stand
from repro.model.robot import load_robot
from repro.sim.energy import EnergyBook
from repro.sim.world import Simulation
from repro.run import REPO_ROOT

CONFIGS = REPO_ROOT / "configs"

WORLD = dart.dynamics.Frame.World()


def _setup(config="squat.yaml"):
    cfg = load_config(CONFIGS / config)
    robot = load_robot(cfg.model)
    sim = Simulation(robot, cfg.sim)
    stand(robot, cfg.initial.knee, sink=robot.mass * 9.81 / (8 * cfg.sim.contact.stiffness))
    return cfg, robot, sim


def _dart_arrays(robot):
    """T, V, J of every body as DART gives them (world frame, [angular; linear])."""
    skel = robot.skel
    bodies = [skel.getBodyNode(i) for i in range(skel.getNumBodyNodes())]
    T = np.array([b.getTransform().matrix() for b in bodies])
    V = np.array([b.getSpatialVelocity(WORLD, WORLD) for b in bodies])
    J = np.array([skel.getWorldJacobian(b) for b in bodies])
    return T, V, J


class _Compiled:
    """The compiled contact's buffers for model I's two soles."""

    def __init__(self, robot, c):
        self.feet = np.array([robot.feet[s].body.getIndexInSkeleton() for s in ("left", "right")], dtype=np.int64)
        self.local = np.array([robot.feet[s].corners_local for s in ("left", "right")])
        self.params = np.array([0.0, c.stiffness, c.damping, c.tangential_stiffness, c.tangential_damping, c.friction])
        self.anchor = np.full((8, 2), np.nan)
        self.P, self.Vc, self.F = np.zeros((8, 3)), np.zeros((8, 3)), np.zeros((8, 3))
        self.active = np.zeros(8, dtype=np.bool_)

    def evaluate(self, T, V):
        fc.corners(T, V, self.feet, self.local, self.P, self.Vc)
        fc.corner_forces(self.P, self.Vc, self.params, self.anchor, self.F, self.active)


def test_corner_forces_equal_the_python_springs_through_touchdown_slip_and_lift_off():
    """Positions, velocities, forces, contact flags and anchors match CornerSprings over 400 steps of a fall onto the soles with sliding."""
    cfg, robot, sim = _setup()
    skel = robot.skel
    q = np.asarray(skel.getPositions()).copy()
    q[5] += 0.01  # 1 cm up: the soles touch down, bounce, and with the push below they slide
    skel.setPositions(q)
    dq = np.asarray(skel.getVelocities()).copy()
    dq[3:5] = [0.6, -0.3]  # body-frame linear velocity of the pelvis: the soles land sliding
    skel.setVelocities(dq)
    comp = _Compiled(robot, cfg.sim.contact)
    worst, seen_slip, seen_air = 0.0, False, False
    for _ in range(400):
        ref = sim.contact.evaluate()
        T, V, _ = _dart_arrays(robot)
        comp.evaluate(T, V)
        assert comp.active.tolist() == ref.active.tolist()
        np.testing.assert_allclose(comp.P, ref.points, rtol=0, atol=1e-15)
        np.testing.assert_allclose(comp.Vc, ref.velocities, rtol=0, atol=1e-13)
        np.testing.assert_array_equal(np.isnan(comp.anchor), np.isnan(sim.contact.anchor))
        worst = max(worst, float(np.abs(comp.F - ref.forces).max()))
        seen_air |= not ref.active.all()
        ft = np.hypot(ref.forces[:, 0], ref.forces[:, 1])
        seen_slip |= bool((ft[ref.active] >= cfg.sim.contact.friction * ref.forces[ref.active, 2] * (1 - 1e-12)).any())
        sim.contact.apply(ref)
        sim.step_dynamics()
    assert seen_air and seen_slip
    # same formulas, rounding order differs (numpy's matmul vs the written-out products): forces of
    # up to ~1e3 N agree to 1e-9 N
    assert worst < 1e-9


def test_foot_wrenches_through_the_jacobian_move_dart_as_its_external_forces_do():
    """One DART step with J^T [M; F] in the generalized forces gives the velocities of addExtForce/addExtTorque to 1e-12."""
    cfg, robot, sim = _setup()
    skel = robot.skel
    rng = np.random.default_rng(3)
    q0 = np.asarray(skel.getPositions()).copy()
    q0[5] -= 0.002  # pressed in: every corner pushes
    dq0 = rng.normal(0, 0.3, skel.getNumDofs())
    tau = rng.normal(0, 20, robot.n_joints)
    push = np.array([120.0, -40.0, 10.0])
    after = []
    for mode in ("python", "compiled"):
        skel.setPositions(q0)
        skel.setVelocities(dq0)
        sim.contact.anchor[:] = np.nan
        ref = sim.contact.evaluate()
        if mode == "python":
            sim.contact.apply(ref)
            sim.push, sim.tau = push, tau
            sim.step_dynamics()
        else:
            T, V, J = _dart_arrays(robot)
            gen = np.zeros(skel.getNumDofs())
            feet = np.array([robot.feet[s].body.getIndexInSkeleton() for s in ("left", "right")], dtype=np.int64)
            fc.generalized_forces(T, J, feet, 4, ref.points, ref.forces, push, 0, tau, gen)
            skel.setForces(gen)
            sim.world.step()
        after.append(np.asarray(skel.getVelocities()).copy())
    assert np.abs(after[0]).max() > 0.1
    np.testing.assert_allclose(after[1], after[0], rtol=0, atol=1e-12)


@pytest.mark.parametrize("config", ["squat.yaml", "speed_walking.yaml"])  # without and with the ankles' damping
def test_energy_book_matches_the_python_book_step_by_step(config):
    """The compiled book's four works equal EnergyBook's to 1e-9 J after 300 steps with torques, a push and DART's joint damping."""
    cfg, robot, sim = _setup(config)
    skel = robot.skel
    rng = np.random.default_rng(5)
    book = EnergyBook(robot, cfg.sim.physics_step, sim.contact)
    n = robot.n_joints
    damping = np.array([skel.getDof(i).getDampingCoefficient() for i in range(6, skel.getNumDofs())])
    state = np.zeros(fc.BOOK_SIZE)
    tau0, dq0, F0, push0 = np.zeros(n), np.zeros(n), np.zeros((8, 3)), np.zeros(3)
    for k in range(300):
        contact = sim.contact.evaluate()
        tau = rng.normal(0, 5, n)
        push = np.array([80.0, 0.0, 0.0]) if 100 <= k < 150 else np.zeros(3)
        dq = np.asarray(skel.getVelocities())[6:]
        v_pel = np.asarray(skel.getBodyNode(0).getLinearVelocity())
        fc.book_step(state, cfg.sim.physics_step, dq, contact.velocities, v_pel, damping, bool(damping.any()),
                     tau, contact.forces, push, tau0, dq0, F0, push0)
        book.step(contact, tau, push)
        sim.contact.apply(contact)
        sim.push, sim.tau = push, tau
        sim.step_dynamics()
        if k % 50 == 49:  # a log row: both settle the pending step with the velocities now
            ref = book.values()[1:]
            fc.book_settle(state, cfg.sim.physics_step, np.asarray(skel.getVelocities())[6:], sim.contact.corner_velocities(),
                           np.asarray(skel.getBodyNode(0).getLinearVelocity()), damping, bool(damping.any()), tau0, dq0, F0, push0)
            np.testing.assert_allclose(state[:4], ref, rtol=0, atol=1e-9)
    assert abs(state[fc.W_PUSH]) > 1e-3 and abs(state[fc.W_JOINTS]) > 1e-3
