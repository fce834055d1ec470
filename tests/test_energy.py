"""Energy bookkeeping (repro.sim.energy): the robot's energy change equals the work done on it."""
import numpy as np
import pandas as pd
import pytest

from repro.schema import SimCfg
from repro.metrics import ENERGY_RESIDUAL, energy_metrics
from repro.model.pose import stand
from repro.model.robot import load_robot
from repro.sim import energy
from repro.sim.energy import EnergyBook
from repro.sim.world import Simulation


STEPS = 400


def _drift(robot, dt: float, steps: int = STEPS) -> float:
    """Semi-implicit Euler's energy error in free fall, J: each step the kinetic energy grows by
    m g dt (v_n + v_n+1) / 2 but the potential energy falls by m g dt v_n+1, so E changes by
    -m g^2 dt^2 / 2 per step."""
    return -0.5 * robot.mass * 9.81 ** 2 * dt ** 2 * steps


def _airborne(torque: float, steps: int = STEPS):
    """Model I 1 m above the ground (no contact), knees driven by ``torque`` N m for ``steps`` physics steps."""
    robot = load_robot("model_i")
    q = robot.positions()
    q[5] = 1.0  # base z, m: every corner far above the ground
    q[6 + robot.joint_index("left_knee_pitch")] = q[6 + robot.joint_index("right_knee_pitch")] = 0.6
    robot.skel.setPositions(q)
    sim = Simulation(robot, SimCfg())
    book = EnergyBook(robot, sim.cfg.physics_step, sim.contact)
    tau = np.zeros(robot.n_joints)
    tau[[robot.joint_index("left_knee_pitch"), robot.joint_index("right_knee_pitch")]] = torque
    for _ in range(steps):
        contact = sim.contact.evaluate()
        assert not contact.active.any()
        sim.contact.apply(contact)
        sim.tau = tau
        book.step(contact, sim.tau, sim.push)
        sim.step_dynamics()
    return [*book.values(), _drift(robot, sim.cfg.physics_step, steps)]


def test_free_fall_with_zero_torques_conserves_energy():
    """Only gravity: E = T + m g z_C stays constant (DART's integration error alone), no work booked."""
    d_e, w_j, w_c, w_p, flow, drift = _airborne(0.0)
    assert w_j == 0.0 and w_c == 0.0 and w_p == 0.0
    assert d_e == pytest.approx(drift, abs=1e-6)  # J: -0.36 J over 0.2 s of falling, the integrator's alone


def test_joint_torques_do_the_booked_work():
    """5 N m on both knees in the air: the energy change is the joint work, which is not small."""
    d_e, w_j, w_c, w_p, flow, drift = _airborne(5.0)
    assert abs(w_j) > 1.0  # J
    assert d_e - drift == pytest.approx(w_j, abs=0.01 * abs(w_j))
    assert abs(d_e - drift + w_j) > abs(w_j)  # the work's sign matters
    assert flow == pytest.approx(abs(w_j), rel=0.5)


def _balance_trace(scale: float) -> pd.DataFrame:
    t = np.linspace(0.0, 2.0, 401)
    w = 10.0 * np.sin(3 * t)  # J
    return pd.DataFrame({"t": t, "energy_change": scale * w, "work_joints": w, "work_contact": 0.0 * t,
                         "work_push": 0.0 * t, "work_flow": 60.0 * t / 2.0})


def test_energy_metric_fails_when_work_goes_unbooked():
    """A 5 % gap between the energy change and the work (0.5 J of a 60 J flow is 0.8 %, 5 J is 8 %)."""
    assert energy_metrics(_balance_trace(1.0))[0].passed
    m = energy_metrics(_balance_trace(1.5))[0]
    assert m.passed is False and m.value > 100 * ENERGY_RESIDUAL


def test_passive_ankle_damping_is_booked_as_joint_work():
    """sim.ankle_damping: DART damps the ankles (implicitly); the book counts that work, so the
    balance still closes, and the spinning ankles lose a measurable amount of energy."""
    robot = load_robot("model_i")
    q = robot.positions()
    q[5] = 1.0
    robot.skel.setPositions(q)
    dq = robot.skel.getVelocities()
    ankles = [i for i in range(6, robot.skel.getNumDofs()) if "ankle" in robot.skel.getDof(i).getName()]
    dq[ankles] = 5.0  # rad/s
    robot.skel.setVelocities(dq)
    sim = Simulation(robot, SimCfg(ankle_damping=20.0))
    assert robot.skel.getDof(ankles[0]).getDampingCoefficient() == 20.0
    book = EnergyBook(robot, sim.cfg.physics_step, sim.contact)
    for _ in range(STEPS):
        contact = sim.contact.evaluate()
        sim.contact.apply(contact)
        book.step(contact, sim.tau, sim.push)
        sim.step_dynamics()
    d_e, w_j, w_c, w_p, flow = book.values()
    drift = _drift(robot, sim.cfg.physics_step)
    assert w_j < -0.1  # J: damping only takes energy out
    assert d_e - drift == pytest.approx(w_j, abs=0.01 * abs(w_j))


def test_passive_drop_onto_the_soles_closes_the_book():
    """Model I released 2 cm above the ground, no torques, 0.15 s (300 steps): it falls, lands on its corner
    springs and sags. The energy change equals the booked contact work plus the integrator's share for gravity,
    m g dt (v_Cz(t) - v_Cz(0)) / 2 (semi-implicit Euler: the trapezoid books the kinetic energy's change, the
    potential moves by m g v_n+1 dt), to 3 % of the contact work (measured 1.2 %: the rest is the change of the
    mass matrix within each step, O(dt))."""
    robot = load_robot("model_i")
    sim = Simulation(robot, SimCfg())
    stand(robot, 0.6, sink=-0.02)  # m: the soles 2 cm above the ground
    book = EnergyBook(robot, sim.cfg.physics_step, sim.contact)
    vz0 = float(robot.com_velocity()[2])
    landed = False
    for _ in range(300):
        contact = sim.contact.evaluate()
        landed |= bool(contact.active.any())
        sim.contact.apply(contact)
        book.step(contact, sim.tau, sim.push)
        sim.step_dynamics()
    d_e, w_j, w_c, w_p, flow = book.values()
    integrator = 0.5 * robot.mass * 9.81 * sim.cfg.physics_step * (float(robot.com_velocity()[2]) - vz0)
    assert landed and w_j == 0.0 and w_p == 0.0
    assert w_c < -2.0  # J: the landing takes energy out through the springs' dampers (and the sag stores some)
    assert abs(d_e - w_c - integrator) < 0.03 * abs(w_c)
    assert flow >= abs(w_c)


def test_book_kernels_sum_force_times_mean_velocity_over_each_step():
    """book_step then book_settle: each work is dt/2 force . (v_before + v_after), the flow their absolute sum;
    NaN corner velocities (a contact model that gives none) make the contact work and the flow NaN."""
    rng = np.random.default_rng(2)
    dt, n, nc = 5e-4, 4, 8
    tau, F, push = rng.normal(size=n), rng.normal(size=(nc, 3)), np.array([50.0, -20.0, 5.0])
    dq0, dq1 = rng.normal(size=n), rng.normal(size=n)
    V0, V1 = rng.normal(size=(nc, 3)), rng.normal(size=(nc, 3))
    p0, p1 = rng.normal(size=3), rng.normal(size=3)
    damping = np.zeros(n)
    for V_after, finite in ((V1, True), (np.full((nc, 3), np.nan), False)):
        b = np.zeros(energy.BOOK_SIZE)
        tau0, dq0_, F0, push0 = np.zeros(n), np.zeros(n), np.zeros((nc, 3)), np.zeros(3)
        energy.book_step(b, dt, dq0, V0, p0, damping, False, tau, F, push, tau0, dq0_, F0, push0)
        energy.book_settle(b, dt, dq1, V_after, p1, damping, False, tau0, dq0_, F0, push0)
        w = [dt / 2 * tau @ (dq0 + dq1), dt / 2 * np.sum(F * (V0 + V1)), dt / 2 * push @ (p0 + p1)]
        assert b[energy.W_JOINTS] == pytest.approx(w[0], abs=1e-15)
        assert b[energy.W_PUSH] == pytest.approx(w[2], abs=1e-15)
        if finite:
            assert b[energy.W_CONTACT] == pytest.approx(w[1], abs=1e-15)
            assert b[energy.W_FLOW] == pytest.approx(sum(abs(x) for x in w), abs=1e-15)
        else:
            assert np.isnan(b[energy.W_CONTACT]) and np.isnan(b[energy.W_FLOW])
        energy.book_settle(b, dt, dq1, V_after, p1, damping, False, tau0, dq0_, F0, push0)  # nothing pending: no-op
        assert b[energy.W_JOINTS] == pytest.approx(w[0], abs=1e-15)
