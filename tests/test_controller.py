"""The controller's one tick (``repro.control.controller``) at posed states: what its outputs must satisfy.

Each test states a property of the paper's laws on the Command of one tick at a seeded, perturbed
state of model I (or model II for the hands): the distributed forces sum to the GAF and press at
the desired ZMP (eqs. 9-11), the yaw forces are a pure couple of the commanded moment (eq. 21),
eq. 15 subtracts every floating point's force, eq. 12 without contact is -D q' + tau_a, the sole
attitude acts through the swing ankle only. Tolerances are rounding level: 1e-9 relative to the
quantity (N, N m, m), far below a wrong term's size (1e-3 or more in these states).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from repro.config import load_config
from repro.control.controller import MAX_FLOATING, Controller, References
from repro.control.distribution import centre_of_pressure, distribute_contact_forces
from repro.control.support import convex_hull, inside_polygon
from repro.control.swing import FloatingTarget
from repro.model.pose import stand
from repro.model.robot import load_robot
from repro.scenarios import SCENARIOS

CONFIGS = Path(__file__).resolve().parent.parent / "configs"
TOL = 1e-9


def _posed(config: str, overrides=(), seed: int = 0):
    """(robot, scenario, controller) of ``configs/<config>.yaml`` at its initial pose, q and q' perturbed (seeded)."""
    cfg = load_config(CONFIGS / f"{config}.yaml", list(overrides))
    robot = load_robot(cfg.model)
    c = cfg.sim.contact
    stand(robot, cfg.initial.knee, sink=robot.mass * 9.81 / (8 * c.stiffness), feet_y=cfg.initial.feet_y,
          feet_x=tuple(cfg.initial.feet_x))
    scenario = SCENARIOS[cfg.scenario.type](cfg, robot)
    scenario.start()
    rng = np.random.default_rng(seed)
    q, dq = robot.positions(), robot.velocities()
    robot.skel.setPositions(q + rng.normal(0.0, 0.02, q.size))
    robot.skel.setVelocities(dq + rng.normal(0.0, 0.2, dq.size))
    return robot, scenario, Controller(robot, cfg.controller)


def _yaw(f, points):
    """Yaw moment (N m) of forces f (alpha x 3) at points about their centroid."""
    r = points[:, :2] - points[:, :2].mean(axis=0)
    return float(np.sum(r[:, 0] * f[:, 1] - r[:, 1] * f[:, 0]))


@pytest.mark.parametrize("t", [0.4, 1.7, 3.3])
def test_distributed_forces_sum_to_the_gaf_and_press_at_the_desired_zmp(t):
    """Eqs. 9-11 on the squat: sum f_S = f_P and the CoP of f_S is the (truncated) desired ZMP."""
    robot, squat, ctrl = _posed("squat", seed=int(10 * t))
    cmd = ctrl.compute(squat.references(t))
    assert len(cmd.f_S) == 8 and cmd.tau_z == 0.0
    np.testing.assert_allclose(cmd.f_S.sum(axis=0), cmd.f_P, rtol=0, atol=TOL * np.abs(cmd.f_P).max())
    np.testing.assert_allclose(centre_of_pressure(cmd.f_S, cmd.support_points), cmd.zmp_des, rtol=0, atol=1e-12)


def test_truncated_zmp_lies_on_the_support_polygon_and_the_gaf_line_passes_through_it():
    """Footnote 2: a CoM reference 2 m ahead asks for a ZMP far behind the soles; the truncated ZMP is in the
    support polygon, nearer to the raw one than any corner, and f_P's line through the CoM meets the ground there."""
    robot, squat, ctrl = _posed("squat", seed=3)
    cmd = ctrl.compute(References(com=squat.com0 + [2.0, 0.0, 0.0]))
    hull = convex_hull(cmd.support_points)
    assert cmd.zmp_raw[0] < cmd.support_points[:, 0].min() - 0.1  # m: far behind (the force on the ground points back)
    assert inside_polygon(cmd.zmp_des, hull, tol=1e-12) and not inside_polygon(cmd.zmp_raw, hull)
    d = np.linalg.norm(cmd.zmp_raw - cmd.zmp_des)
    assert d <= np.linalg.norm(hull - cmd.zmp_raw, axis=1).min() + 1e-12
    r_C = robot.com()
    np.testing.assert_allclose(r_C[:2] + r_C[2] * cmd.f_P[:2] / -cmd.f_P[2], cmd.zmp_des, rtol=0, atol=1e-12)


def test_heading_couple_is_pure_and_gives_the_commanded_yaw_moment():
    """Eqs. 19 and 21: with a heading error the added forces sum to zero and their yaw moment on the ground
    is -tau_z (the ground puts +tau_z on the robot); tau_z opposes the error."""
    robot, squat, ctrl = _posed("squat", ["controller.yaw.heading=true"], seed=4)
    refs = squat.references(1.0)
    refs.yaw = 0.2  # rad: the base is to turn left
    cmd = ctrl.compute(refs)
    plain = distribute_contact_forces(cmd.f_P, cmd.zmp_des, cmd.support_points)
    added = cmd.f_S - plain
    assert cmd.tau_z > 10.0  # N m, towards the reference (measured 2e2 N m)
    np.testing.assert_allclose(added.sum(axis=0), 0.0, atol=TOL * abs(cmd.tau_z))
    assert _yaw(added, cmd.support_points) == pytest.approx(-cmd.tau_z, rel=1e-9)


def test_eq15_subtracts_every_floating_point_of_every_body():
    """Model II's reach with both hands (Fig. 4(b): one sole and two hands, beta = 12): all twelve forces of eq. 14
    are taken out of the GAF (eq. 15), and eq. 20's moment is theirs about the desired ZMP."""
    robot, scen, ctrl = _posed("reach_hands", seed=5)
    refs = scen.references(3.0)
    assert [ft.body_name for ft in refs.floating] == ["right_foot", "left_hand", "right_hand"]
    for ft in refs.floating[1:]:
        ft.position = ft.position + [0.05, 0.0, 0.03]  # the hands pulled away from their points
    cmd = ctrl.compute(refs)
    assert cmd.f_F.shape == (12, 3) and np.abs(cmd.f_F[4:]).max() > 10.0  # N at the hands
    cfg = ctrl.cfg
    ctrl_off = Controller(robot, cfg.model_copy(update={"swing": cfg.swing.model_copy(update={"compensate": False})}))
    off = ctrl_off.compute(refs)
    np.testing.assert_allclose(off.f_F, cmd.f_F, rtol=0, atol=0)  # eq. 14 does not depend on eq. 15
    # before the truncation the vertical GAF is not recomputed: it differs by exactly the floating forces' sum
    assert cmd.f_P[2] == pytest.approx(min(off.f_P[2] - cmd.f_F[:, 2].sum(), -cfg.gaf.fz_min), rel=1e-12)
    assert abs(cmd.f_P[2] - off.f_P[2]) > 1.0  # N: the hands' vertical forces moved it


def test_without_support_eq12_is_the_damping_plus_tau_a():
    """The flight branch: no sole in contact and no torso reference, eq. 12 reduces to -D q' + tau_a."""
    robot, _, ctrl = _posed("hopping", seed=6)
    tau_a = np.random.default_rng(7).normal(0.0, 20.0, robot.n_joints)
    nan3 = np.full(3, np.nan)
    cmd = ctrl.compute(References(com=nan3, com_velocity=nan3.copy(), torso_rpy=nan3.copy(), support=(),
                                  joint_torque=tau_a))
    assert len(cmd.f_S) == 0 and not cmd.f_P.any() and np.isnan(cmd.zmp_des).all()
    np.testing.assert_allclose(cmd.tau, -ctrl.fixed[2] * robot.velocities()[6:] + tau_a, rtol=0, atol=1e-12)


def test_sole_attitude_acts_through_the_swing_ankle_only():
    """A flat swing sole with the attitude gains against without: the torques differ at the right ankle only."""
    robot, reach, ctrl = _posed("reach", seed=8)
    with_gains = Controller(robot, load_config(CONFIGS / "reach.yaml", ["controller.swing.attitude_kp=50",
                                                                          "controller.swing.attitude_kd=2"]).controller)
    refs = reach.references(5.0)
    (ft,) = refs.floating
    refs.floating = [FloatingTarget(**{**vars(ft), "flat": True})]
    d = with_gains.compute(refs).tau - ctrl.compute(refs).tau
    ankle = [robot.joint_index(f"right_ankle_{a}") for a in ("yaw", "pitch", "roll")]
    assert np.abs(d[ankle]).max() > 1e-3 and np.abs(np.delete(d, ankle)).max() == 0.0


def test_singular_distribution_raises_linalg_error():
    """All corners at one point: A_z A_z^T is singular; eqs. 10-11 raise LinAlgError (the loops report a divergence)."""
    with pytest.raises(np.linalg.LinAlgError):
        distribute_contact_forces(np.array([0.0, 0.0, -700.0]), np.zeros(2), np.zeros((4, 3)))


def test_floating_targets_the_tick_cannot_take_are_refused():
    robot, _, ctrl = _posed("squat", seed=9)
    z = np.zeros((4, 3))
    too_many = [FloatingTarget("left_foot", z, z, z)] * (MAX_FLOATING + 1)
    with pytest.raises(ValueError, match=f"floating points on {MAX_FLOATING + 1} bodies"):
        ctrl.compute(References(support=("right",), floating=too_many))
    with pytest.raises(ValueError, match="no such body"):
        ctrl.compute(References(floating=[FloatingTarget("tail", z, z, z)]))
    with pytest.raises(ValueError, match="a flat floating body hat"):
        ctrl.compute(References(floating=[FloatingTarget("hat", z, z, z, flat=True)]))
