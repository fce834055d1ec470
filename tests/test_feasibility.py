"""The point-mass stepping bound and the swing leg's momentum budget (repro.feasibility; docs/walking.md)."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from repro.feasibility import core as fz
from repro.model.robot import load_robot

COM_HEIGHT = 0.6909  # m, the CoM height of the feasibility tables (repro.feasibility.core.CONFIG_SET)
PUSHES = [(4.0, 0.1, np.array([-1500.0, 0.0])), (7.0, 0.1, np.array([1500.0, 0.0])),
          (10.0, 0.1, np.array([0.0, -1000.0])), (13.0, 0.1, np.array([0.0, 1000.0])),
          (16.0, 0.1, np.array([0.0, -500.0]))]


@pytest.fixture(scope="module")
def model():
    return fz.SwingModel(load_robot("model_i"))


def _dart_wrench(model, pose, t, h=2e-4):
    """DART's recursive Newton-Euler at time t of ``pose`` (rates by central differences): the external wrench on
    the floating base that produces the motion against gravity, as the force F and its moment tau_o about the world
    origin, and the CoM. The FreeJoint's (torque, force) act at the upright pelvis, world axes."""
    qm, q0, qp = pose(t - h), pose(t), pose(t + h)
    sk = model.skel
    sk.setPositions(q0)
    sk.setVelocities((qp - qm) / (2 * h))
    sk.setAccelerations((qp - 2 * q0 + qm) / h ** 2)
    sk.computeInverseDynamics(False, False, False)
    w = np.asarray(sk.getForces())[:6]
    return w[3:], w[:3] + np.cross(q0[3:6], w[3:]), np.asarray(sk.getCOM())


def test_centroidal_momentum_rate_matches_darts_inverse_dynamics(model):
    """The budget's dP/dt and dL_c/dt (differentiated momenta) against DART's recursive Newton-Euler: the base wrench
    W = (tau_o, F) that produces q'' against gravity gives dP/dt = F + M g and dL_c/dt = tau_o - c x F."""
    for hold in fz.HOLDS:
        pose = fz.swing_pose(model, 0.45, 0.25, COM_HEIGHT, hold=hold)
        tr = fz.swing_trajectory(model, 0.45, 0.25, COM_HEIGHT, hold=hold, samples=5)
        for t, Ldot, Pdot in zip(tr["t"], tr["Ldot"], tr["Pdot"]):
            F, tau_o, c = _dart_wrench(model, pose, t)
            assert np.allclose(Pdot, F + model.mass * np.array([0.0, 0.0, -fz.G]), atol=0.05), (hold, t)
            assert np.allclose(Ldot, tau_o - np.cross(c, F), atol=0.05), (hold, t)
            assert np.abs(Ldot).max() > 5.0  # the swing asks something


def test_forward_swing_acceleration_moves_the_cop_forward(model):
    """Early in a step the swing sole accelerates forward. With the CoM held on its line the rest of the body must
    accelerate back: a couple that the ground takes by a forward CoP (the runs' +0.8 mm per N of forward swing
    force, docs/walking.md); with the pelvis held the ground pushes forward (dP_x/dt > 0)."""
    early = slice(1, 5)  # t = T/20 .. T/5 of 20 samples: the quintic's acceleration is forward
    tr = fz.swing_trajectory(model, 0.45, 0.25, COM_HEIGHT, hold="com", samples=20)
    assert (fz.cop_offset(tr, model.mass)[early, 0] > 0.01).all()
    tr = fz.swing_trajectory(model, 0.45, 0.25, COM_HEIGHT, hold="pelvis", samples=20)
    assert (tr["Pdot"][early, 0] > 50.0).all()


def _dart_cop(model, pose, t):
    """The centre of pressure (x, y, m) of the ground wrench DART's inverse dynamics needs at time t of ``pose``."""
    F, tau_o, _ = _dart_wrench(model, pose, t)
    return np.array([-tau_o[1] / F[2], tau_o[0] / F[2]])  # (p x F) = tau_o on the ground plane z = 0


@pytest.mark.parametrize("hold, D, T", [("com", 0.45, 0.25), ("pelvis", 0.3, 3.0)])
def test_cop_offset_is_darts_centre_of_pressure(model, hold, D, T):
    """``cop_offset`` (the shift from the CoM's straight line) against the centre of pressure of DART's inverse
    dynamics, where its weight-normalised form is exact: with the CoM held at constant height (F_z = M g, F_x = 0:
    the dynamic moment's sign and frame) and on a slow step with the pelvis held (the CoM's own deviation, the
    leg's weight moving)."""
    pose = fz.swing_pose(model, D, T, COM_HEIGHT, hold=hold)
    tr = fz.swing_trajectory(model, D, T, COM_HEIGHT, hold=hold, samples=10)
    dp = fz.cop_offset(tr, model.mass)
    c = tr["com"]
    s = ((tr["t"] - tr["t"][0]) / (tr["t"][-1] - tr["t"][0]))[:, None]
    line = c[0, :2] + s * (c[-1, :2] - c[0, :2])
    want = np.array([_dart_cop(model, pose, t) for t in tr["t"]]) - line
    assert np.allclose(dp, want, atol=1e-3), (hold, np.abs(dp - want).max())
    assert np.abs(want[:, 0]).max() > 0.005  # m: the shift is there to be got wrong


def test_hat_momentum_per_rate_is_its_pitch_inertia_about_the_com():
    """The torso-pitch column of the centroidal momentum at the standing posture against its closed form: a HAT of
    mass m, pitch inertia I_yy and CoM d above its joint, turning at w, moves its CoM at w d forwards, so
    dL_c,y / dw = I_yy + m d (z_HAT - z_C)."""
    from repro.model.build_urdf import HAT_COM_Z, TORSO_JOINT_Z
    from repro.symbolic.urdf import parse_urdf

    robot = load_robot("model_i")
    m_ = fz.SwingModel(robot)
    hat = parse_urdf(robot.path).links["hat"]
    base = m_.standing_base(COM_HEIGHT)
    z_hat = base[1] + TORSO_JOINT_Z + HAT_COM_Z
    want = hat.inertia[1, 1] + hat.mass * HAT_COM_Z * (z_hat - COM_HEIGHT)
    assert m_.hat_momentum_per_rate(COM_HEIGHT) == pytest.approx(want, rel=1e-9)


def test_cop_demand_scales_as_distance_over_time_squared(model):
    """Inertial forces dominate at these speeds: the CoP shift grows about linearly with D and as 1 / T^2."""
    span = {(D, T): fz.swing_budget(model, D, T, COM_HEIGHT, hold="com").cop_span
            for D, T in ((0.15, 0.3), (0.3, 0.3), (0.15, 0.2))}
    assert span[(0.3, 0.3)] / span[(0.15, 0.3)] == pytest.approx(2.0, rel=0.15)
    assert span[(0.15, 0.2)] / span[(0.15, 0.3)] == pytest.approx((0.3 / 0.2) ** 2, rel=0.1)
    assert span[(0.15, 0.3)] > 0.05  # m: not nothing


def test_standing_still_asks_nothing(model):
    """No motion, no CoP shift: a step of (almost) zero length."""
    b = fz.swing_budget(model, 1e-6, 0.3, COM_HEIGHT, clearance=0.0, hold="com")
    assert b.cop_span < 1e-6 and b.yaw < 1e-4


def test_out_of_reach_is_an_error():
    with pytest.raises(ValueError, match="reach"):
        fz.leg_ik(0.5, -0.5)
    h, k, a = fz.leg_ik(0.0, -0.6)
    assert h + k + a == pytest.approx(0.0) and k > 0  # sole flat, knee bent forward


def test_lipm_neutral_gait_keeps_its_speed_unpushed():
    run = fz.lipm_schedule([], step_time=0.3, max_step=0.6, com_height=COM_HEIGHT, mass=75.0, speed=0.5)
    assert run.survived
    x = np.array([f[0] for f in run.feet])
    assert np.allclose(np.diff(x), 0.5 * 0.3, atol=1e-9)  # every step the steady one: the speed persists
    y = np.array([f[1] for f in run.feet])
    assert np.allclose(np.abs(y), 0.05, atol=1e-9) and (np.sign(y[1:]) == -np.sign(y[:-1])).all()


def test_lipm_push_from_the_front_walks_backwards_and_keeps_that_speed():
    """The paper's "walks to the direction of the external force": after 1500 N from the front the steps go back, at
    a steady length (neutral: no return to the old speed)."""
    run = fz.lipm_schedule([(4.0, 0.1, np.array([-1500.0, 0.0]))], step_time=0.25, max_step=0.7,
                           com_height=COM_HEIGHT, mass=75.0, duration=8.0)
    assert run.survived
    x = np.array([f[0] for f in run.feet])
    t = np.array(run.touchdowns)
    late = np.diff(x)[t[1:] > 5.0]
    assert (late < -0.2).all()  # m per step, backwards
    assert np.ptp(late) < 1e-6  # the same step every time


def test_lipm_schedule_needs_long_fast_steps():
    """Fig. 11's schedule is beyond 0.3 m steps at 0.3 s and within 0.5 m steps at 0.2 s (the bound's extremes)."""
    short = fz.lipm_schedule(PUSHES, step_time=0.3, max_step=0.3, com_height=COM_HEIGHT, mass=75.0)
    assert not short.survived and 4.0 < short.t_end < 5.0
    fast = fz.lipm_schedule(PUSHES, step_time=0.2, max_step=0.5, com_height=COM_HEIGHT, mass=75.0)
    assert fast.survived and 0.3 < fast.longest_step <= 0.5


def test_committed_lipm_table_is_the_modules():
    """Regression guard: data/studies/feasibility_lipm.csv is what the module computes now."""
    from repro.config import load_config

    cfg = load_config(fz.ROOT / fz.CONFIG, list(fz.CONFIG_SET))
    committed = pd.read_csv(fz.ROOT / "data" / "studies" / "feasibility_lipm.csv")
    pd.testing.assert_frame_equal(fz.lipm_table(cfg).reset_index(drop=True), committed, check_dtype=False)


def test_quintic_peak():
    s = np.linspace(0, 1, 200001)
    acc = 60 * s - 180 * s ** 2 + 120 * s ** 3  # d^2/ds^2 of 10 s^3 - 15 s^4 + 6 s^5
    assert np.abs(acc).max() == pytest.approx(fz.QUINTIC_PEAK, rel=1e-6)
    assert math.isclose(fz.QUINTIC_PEAK, 5.7735, rel_tol=1e-4)


def test_committed_speed_table_rows_are_the_modules(model):
    """Regression guard on two rows of data/studies/feasibility_speed.csv (the whole table takes 10 s)."""
    committed = pd.read_csv(fz.ROOT / "data" / "studies" / "feasibility_speed.csv").set_index("speed_m_s")
    for v in (0.6, 1.1):
        r = committed.loc[v]
        b = fz.swing_budget(model, 2 * v * r.step_time_pelvis_s, r.step_time_pelvis_s, COM_HEIGHT, hold="pelvis")
        assert max(b.cop_forward, b.cop_backward) == pytest.approx(r.cop_pelvis_m, abs=1e-4)
    assert committed.index.tolist() == list(fz.SPEEDS)


# --- repro.feasibility.nlp: a flat-footed steady step found by trajectory optimisation --------------------------------

@pytest.fixture(scope="module")
def planar():
    from repro.feasibility import nlp

    return nlp.PlanarModel(fz.ROOT / "repro" / "model" / "model_i.urdf")


@pytest.fixture(scope="module")
def efforts():
    from repro.sim.perturb import torque_limits

    robot = load_robot("model_i")
    return dict(zip(robot.joint_names, torque_limits(robot, 1.0)))


def test_planar_momenta_are_darts(planar, model):
    """The symbolic URDF model's CoM and momenta (a second reading of the file) against DART's bodies."""
    from repro.feasibility import nlp

    rng = np.random.default_rng(0)
    robot = model.robot
    dof = {name: 6 + i for i, name in enumerate(robot.joint_names)}
    for _ in range(5):
        z, zd = rng.normal(0, 0.3, nlp.NZ), rng.normal(0, 1.0, nlp.NZ)
        z[1] = 0.6
        q, dq = np.zeros(robot.skel.getNumDofs()), np.zeros(robot.skel.getNumDofs())
        # DART 6.20's FreeJoint: rotation vector (pitch about y) and translation, their rates: the angular velocity
        # in the pelvis's frame (about y either way) and the translation's rate in the world (measured: the momentum
        # of a pitched pelvis's x rate is M e_x)
        q[[1, 3, 5]], dq[[1, 3, 5]] = z[[2, 0, 1]], zd[[2, 0, 1]]
        for name, a, b in zip(nlp.JOINTS, z[3:], zd[3:]):
            q[dof[name]], dq[dof[name]] = a, b
        c, P, _ = model.momentum(q, dq)
        assert np.allclose(np.asarray(planar.com(z)).ravel(), c, atol=1e-12)
        # the pelvis's translation rows of dT/dz' are the linear momentum (x, z) ...
        assert np.allclose(np.asarray(planar.p(z, zd)).ravel()[:2], P[[0, 2]], atol=1e-9)
        # ... and z'^T dT/dz' = 2 T, DART's kinetic energy
        robot.skel.setPositions(q)
        robot.skel.setVelocities(dq)
        T = robot.skel.computeKineticEnergy()
        assert float(np.dot(zd, np.asarray(planar.p(z, zd)).ravel())) == pytest.approx(2 * T, rel=1e-9)


def test_flat_footed_step_exists_and_darts_dynamics_agree(planar, model, efforts):
    """The paper's gait (0.15 m steps at 0.3 s, 0.5 m/s) as a torque-minimal flat-footed step on 20 knots: IPOPT
    finds one inside the sole and the efforts, and DART's inverse dynamics, given the NLP's ground force at its centre
    of pressure, needs the NLP's joint torques and no force on the pelvis (its sagittal rows)."""
    from repro.feasibility import nlp

    r = nlp.solve_step(planar, 0.3, 0.3, COM_HEIGHT, efforts, objective="torque", knots=20)
    assert r.converged and r.exists
    assert r.cop <= fz.SOLE_HALF + 1e-6 and r.torque_ratio < 1.0 and r.friction <= 1.0 + 1e-6
    check = nlp.dart_check(planar, model.robot, r)
    assert check["torque_error"] < 1.0  # N m, against peaks of tens
    assert check["residual"] < 20.0  # N, N m: the discretisations differ at O(h^2), h = 15 ms; the weight is 736 N
    longer = nlp.solve_step(planar, 0.6, 0.3, COM_HEIGHT, efforts, objective="torque", knots=20)
    assert longer.converged and longer.torque_ratio > r.torque_ratio  # a longer, faster step costs more torque


def test_push_recovery_after_a_push_from_the_front_walks_slower(planar, efforts):
    """solve_push_recovery on 3 steps of 12 knots: 600 N from the front for 0.1 s (0.8 m/s on 75 kg) at 0.3 s of a
    0.5 m/s gait. IPOPT finds a recovery within the efforts; the knots before the push are the steady gait's (the
    first foothold is the steady step's); and the gait it ends in is slower than the one it was pushed out of, by
    about the push's velocity change (a sign error in the push's generalised force would make it faster)."""
    from repro.feasibility import nlp

    r = nlp.solve_push_recovery(planar, efforts, COM_HEIGHT, 0.25, 3, -600.0, 0.3, knots=12)
    assert r.converged and r.exists
    assert r.footholds[1] == pytest.approx(0.125, abs=1e-6)  # step 0 landed before the push, as the steady gait
    assert r.final_speed < 0.5 - 0.3
    assert r.lowest_com >= 0.9 * 0.7  # m: a walk, not a crouch
