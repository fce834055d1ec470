"""Symbolic verification (repro verify): every check passes, and every check can fail.

Each perturbation test hands one check one wrong input (a sign of J_S, a mass, the printed
pseudo-inverse, ...) and asserts that this check fails, so no check passes vacuously.
"""
from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from repro.cli import app
from repro.control.distribution import distribute_contact_forces, distribute_yaw_moment, distribution_matrix, moment_matrix
from repro.errors import ModelError
from repro.model.robot import N_BASE, load_robot
from repro.symbolic import checks as C
from repro.symbolic import dart_probe as D
from repro.symbolic import verify as V
from repro.symbolic.kinematics import SymbolicKinematics
from repro.symbolic.urdf import parse_urdf


@pytest.fixture(scope="module")
def samples():
    return V.gather_samples("model_i", n_configs=20, seed=0)


@pytest.fixture(scope="module")
def dist(samples):
    return V.distribution_samples(samples)


@pytest.fixture(scope="module")
def static(samples):
    """Contact forces for standing (f_P = M g, ZMP under the CoM), J_S^T f_S and DART's static terms."""
    f = [V.static_forces(samples.kin.mass, p, c) for p, c in zip(samples.points_dart, samples.com_dart)]
    taus, terms = V.static_torques(samples, f)
    return f, taus, terms


def test_every_check_passes_and_covers_the_three_groups(samples, dist):
    results = V.jacobian_checks(samples) + V.gaf_checks(samples) + V.distribution_checks(dist)
    failed = [(c.name, c.max_error, c.tolerance) for c in results if not c.passed]
    assert not failed
    assert len(results) >= 8
    groups = {c.name.split(".")[0] for c in results}
    assert groups == {"jacobian", "gaf", "distribution"}
    assert len({c.name for c in results}) == len(results)


def test_the_symbolic_model_reads_the_urdf_masses():
    model = parse_urdf(load_robot("model_i").path)
    assert model.root == "pelvis"
    assert len(model.movable_joints) == 17
    assert model.mass == pytest.approx(75.0, abs=1e-9)  # 2 x 14.2 + 7.5 + 39.1 kg (Sec. V-A)


# --- jacobian checks fail on a wrong J_S, mass or contact set ------------------------------------

def _flip_one(Js):
    out = [J.copy() for J in Js]
    out[0][:, 0] *= -1.0  # the sign of one column of J_S at one configuration
    return out


def test_controller_vs_casadi_fails_on_a_flipped_sign(samples):
    c = C.check_match("x", "eq. 12", _flip_one(samples.J_controller), samples.J_casadi, V.TOL_JS)
    assert not c.passed


def test_casadi_vs_fd_fails_without_the_com_term(samples):
    """d r_S/dq instead of d(r_S - r_C)/dq: the CoM Jacobian must be subtracted (Sec. III-B)."""
    wrong = []
    for x, J in zip(samples.states, samples.J_casadi):
        R, p = D.base_pose(x)
        J_C = samples.kin.com_jacobian(x[N_BASE:], R, p)
        wrong.append(J + np.tile(J_C, (J.shape[0] // 3, 1)))
    assert not C.check_match("x", "eq. 12", wrong, samples.J_casadi_fd, V.TOL_FD).passed


def test_controller_vs_fd_fails_on_a_flipped_sign(samples):
    assert not C.check_match("x", "eq. 12", _flip_one(samples.J_controller), samples.J_dart_fd, V.TOL_FD).passed


def test_com_check_fails_on_a_wrong_mass(samples):
    model = parse_urdf(samples.robot.path).with_mass("hat", 38.0)  # 1 kg off the HAT
    kin = SymbolicKinematics(model, samples.robot.joint_names)
    coms = [kin.com(x[N_BASE:], *D.base_pose(x)) for x in samples.states]
    assert not C.check_match("x", "r_C", coms, samples.com_dart, V.TOL_POS).passed


def test_contact_points_check_fails_on_swapped_feet(samples):
    kin = SymbolicKinematics(samples.kin.model, samples.robot.joint_names, ("right_foot", "left_foot"))
    pts = [kin.contact_points(x[N_BASE:], *D.base_pose(x)) for x in samples.states]
    assert not C.check_match("x", "r_S", pts, samples.points_dart, V.TOL_POS).passed


# --- gaf checks fail on a wrong mass, sign or ZMP -------------------------------------------------

def test_static_torque_fails_when_forces_do_not_sum_to_mg(samples, static):
    """With sum f_S = (M + 1 kg) g the gravity term no longer drops out of the joint rows."""
    f_wrong = [V.static_forces(samples.kin.mass + 1.0, p, c) for p, c in zip(samples.points_dart, samples.com_dart)]
    _, terms = static[0], static[2]
    c = C.check_static_gravity_free("x", samples.J_controller, f_wrong, terms, V.TOL_TAU)
    assert not c.passed


def test_static_torque_fails_on_a_flipped_sign_of_J_S(samples, static):
    f, _, terms = static
    assert not C.check_static_gravity_free("x", _flip_one(samples.J_controller), f, terms, V.TOL_TAU).passed


def test_static_equilibrium_fails_when_the_zmp_is_not_under_the_com(samples):
    """Forces summing to M g but centred 2 cm in front of the CoM leave a moment: the base tips."""
    res = []
    for x, p, c, J in zip(samples.states, samples.points_dart, samples.com_dart, samples.J_controller):
        f = distribute_contact_forces(samples.kin.mass * C.GRAVITY, np.asarray(c)[:2] + [0.02, 0.0], p)
        res.append(D.forward_dynamics(samples.robot, samples.feet, x, np.zeros_like(x), J.T @ f.ravel(), f))
    c = C.check_static_equilibrium("x", [r.accelerations for r in res], [r.mass_matrix for r in res], V.TOL_RESIDUAL)
    assert not c.passed


def _random_dynamics(samples, n=5):
    rng = np.random.default_rng(7)
    acc, forces = [], []
    for x in samples.states[:n]:
        f = rng.normal(0.0, 100.0, (8, 3))
        r = D.forward_dynamics(samples.robot, samples.feet, x, rng.normal(0, 1, len(x)), rng.normal(0, 20, len(x) - N_BASE), f)
        acc.append(r.com_acceleration)
        forces.append(f)
    return acc, forces


def test_newton_check_passes_and_fails_on_a_mass_or_the_reaction_sign(samples):
    acc, f = _random_dynamics(samples)
    m = samples.kin.mass
    assert C.check_newton("x", m, acc, f, V.TOL_FORCE).passed
    assert not C.check_newton("x", m * 1.01, acc, f, V.TOL_FORCE).passed
    assert not C.check_newton("x", m, acc, [-fi for fi in f], V.TOL_FORCE).passed  # f on the robot, not the ground


# --- distribution checks fail on the printed forms and wrong forces -----------------------------

def test_right_inverse_check_fails_on_the_printed_form(dist):
    A = [distribution_matrix(p) for p in dist.points]
    printed = lambda A: A.T @ np.linalg.inv(A.T @ A)  # eq. 10 as printed: shapes do not even match  # noqa: E731
    assert not C.check_right_inverse("x", A, printed, V.TOL_DIST).passed
    transposed = lambda A: np.linalg.inv(A.T @ A) @ A.T  # the left-inverse form: A^T A is singular  # noqa: E731
    assert not C.check_right_inverse("x", A, transposed, V.TOL_DIST).passed
    assert C.check_right_inverse("x", A, np.linalg.pinv, V.TOL_DIST).passed  # Moore-Penrose = A^T (A A^T)^-1


def _forces(dist):
    return [distribute_contact_forces(f, z, p) for f, z, p in zip(dist.gafs, dist.zmps, dist.points)]


def test_min_norm_check_fails_on_another_solution_of_eq_9(dist):
    """Adding a null-space vector of A_z keeps eq. 9 (sum and CoP) but is no longer minimum-norm."""
    forces = _forces(dist)
    qp = [V.qp_forces(p, f, z) for p, f, z in zip(dist.points, dist.gafs, dist.zmps)]
    assert C.check_min_norm("x", forces, qp, V.TOL_QP).passed
    A = distribution_matrix(dist.points[0])
    null = np.linalg.svd(A)[2][-1]  # A null = 0
    wrong = [f.copy() for f in forces]
    wrong[0][:, 2] += 10.0 * null
    assert np.allclose(A @ wrong[0][:, 2], A @ forces[0][:, 2])
    assert not C.check_min_norm("x", wrong, qp, V.TOL_QP).passed


def test_force_sum_check_fails_on_scaled_forces(dist):
    assert not C.check_force_sum("x", [1.001 * f for f in _forces(dist)], dist.gafs, V.TOL_DIST_FORCE).passed


def test_cop_check_fails_when_x_and_y_are_swapped(dist):
    forces = [distribute_contact_forces(f, z[::-1], p) for f, z, p in zip(dist.gafs, dist.zmps, dist.points)]
    assert not C.check_centre_of_pressure("x", forces, dist.points, dist.zmps, V.TOL_DIST).passed


def test_printed_form_check_fails_for_three_contact_points(dist):
    """With alpha = 3, A_z is square and A_z^T A_z is invertible: no erratum to show."""
    A = [distribution_matrix(p[:3]) for p in dist.points]
    c = C.check_printed_form_singular("x", A, V.TOL_SINGULAR)
    assert not c.passed
    c8 = C.check_printed_form_singular("x", [distribution_matrix(p) for p in dist.points], V.TOL_SINGULAR)
    assert c8.passed and "3/8" in c8.detail  # rank 3 of 8: singular


def test_B_right_inverse_fails_with_the_printed_ordering(dist):
    """Eq. 17 as printed swaps f_x and f_y of the last point; that B^# does not invert B."""
    B = [moment_matrix(p) for p in dist.points]
    wrong = []
    for p in dist.points:
        Bs = distribute_yaw_moment(1.0, p)
        Bs[-1] = Bs[-1, ::-1]
        wrong.append(Bs)
    assert not C.check_yaw_right_inverse("x", B, wrong, V.TOL_DIST).passed


def test_yaw_moment_check_fails_on_a_flipped_sign(dist):
    forces = [-distribute_yaw_moment(t, p) for t, p in zip(dist.yaw_targets, dist.points)]
    assert not C.check_yaw_moment("x", forces, dist.points, dist.yaw_targets, V.TOL_DIST).passed


# --- generic URDFs and errors ---------------------------------------------------------------------

GENERIC_URDF = """<?xml version="1.0"?>
<robot name="generic">
  <link name="base"><inertial><origin xyz="0.01 0 0.02"/><mass value="5"/>
    <inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0.1 0.2 -0.1" rpy="0.3 -0.2 0.5"/><axis xyz="0 1 1"/>
    <limit lower="-2" upper="2" effort="100" velocity="10"/></joint>
  <link name="l1"><inertial><origin xyz="0 0 -0.2"/><mass value="2"/>
    <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j2" type="prismatic"><parent link="l1"/><child link="left_foot"/>
    <origin xyz="0 0 -0.4" rpy="0 0.4 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.1" upper="0.1" effort="100" velocity="10"/></joint>
  <link name="left_foot"><inertial><origin xyz="0.02 0 -0.03"/><mass value="1"/>
    <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0.03 0.01 -0.05"/><geometry><box size="0.2 0.1 0.02"/></geometry></collision></link>
  <joint name="j3" type="fixed"><parent link="base"/><child link="mid"/><origin xyz="0 -0.2 0" rpy="0.1 0 -0.3"/></joint>
  <link name="mid"><inertial><origin xyz="0 0 0.1"/><mass value="0.5"/>
    <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j4" type="continuous"><parent link="mid"/><child link="right_foot"/>
    <origin xyz="0 0 -0.5" rpy="-0.2 0.1 0.2"/><axis xyz="1 0 0"/></joint>
  <link name="right_foot"><inertial><origin xyz="0 0 -0.03"/><mass value="1"/>
    <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.05"/><geometry><box size="0.15 0.1 0.01"/></geometry></collision></link>
</robot>
"""


def test_a_generic_urdf_with_rpy_prismatic_fixed_and_continuous_joints_matches_dart(tmp_path):
    path = tmp_path / "generic.urdf"
    path.write_text(GENERIC_URDF)
    robot = load_robot(path)
    kin = SymbolicKinematics.from_file(path, robot.joint_names)
    feet = D.contact_feet(robot, kin.contact_links)
    rng = np.random.default_rng(3)
    for _ in range(5):
        x = D.random_state(robot, rng, tilt=1.0)
        D.set_state(robot, x)
        q, (R, p) = x[N_BASE:], D.base_pose(x)
        np.testing.assert_allclose(kin.com(q, R, p), robot.com(), atol=1e-12)
        np.testing.assert_allclose(kin.contact_points(q, R, p), D.contact_points(robot, feet), atol=1e-12)
        np.testing.assert_allclose(kin.contact_jacobian(q, R, p), D.controller_contact_jacobian(robot, feet), atol=1e-9)


def test_a_broken_urdf_is_a_model_error_naming_the_file(tmp_path):
    path = tmp_path / "broken.urdf"
    path.write_text("<robot><link name='a'/><joint name='j' type='ball'><parent link='a'/><child link='b'/></joint></robot>")
    with pytest.raises(ModelError, match="broken.urdf"):
        parse_urdf(path)


# --- the command ----------------------------------------------------------------------------------

def test_repro_verify_writes_json_and_exits_0(tmp_path):
    out = tmp_path / "verify.json"
    res = CliRunner().invoke(app, ["verify", "--json", str(out), "--configs", "3"])
    assert res.exit_code == 0, res.output
    checks = json.loads(out.read_text())["checks"]
    assert len(checks) >= 8 and all(c["passed"] for c in checks)
    assert {"name", "equation", "max_error", "tolerance", "passed"} <= set(checks[0])


def test_repro_verify_exits_1_when_a_check_fails(monkeypatch, tmp_path):
    bad = [C.Check("jacobian.bad", "eq. 12", 1.0, 1e-9, False)]
    monkeypatch.setattr(V, "run_verification", lambda **kw: bad)
    res = CliRunner().invoke(app, ["verify", "--json", str(tmp_path / "v.json")])
    assert res.exit_code == 1
    assert json.loads((tmp_path / "v.json").read_text())["checks"][0]["passed"] is False
