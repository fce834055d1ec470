"""Energy bookkeeping (repro.sim.energy): the robot's energy change equals the work done on it."""
import numpy as np
import pandas as pd
import pytest

from repro.schema import SimCfg
from repro.metrics import ENERGY_RESIDUAL, energy_metrics
from repro.model.robot import load_robot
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
