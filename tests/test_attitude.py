"""Sign of the pelvis attitude hold: tau = -J_w^T M applies the moment M to the pelvis.

By virtual work: with a sole held still on the ground, any motion of the pelvis at angular
velocity w_p (the leg's joints moving to keep the sole still) takes power tau . q' = M . w_p
from the torques. A flipped sign gives -M . w_p.
"""
import numpy as np
import pytest

from repro.control.attitude import pelvis_attitude_torques
from repro.model.pose import stand
from repro.model.robot import N_BASE, load_robot


@pytest.mark.parametrize("seed", range(5))
def test_pelvis_moment_does_the_virtual_work_of_M(seed):
    rng = np.random.default_rng(seed)
    robot = load_robot("model_i")
    stand(robot, knee=0.9)
    skel, foot = robot.skel, robot.feet["left"]
    cols = N_BASE + robot.groups["left"]
    dq = np.zeros(skel.getNumDofs())
    dq[:3] = rng.normal(size=3)  # pelvis angular velocity (FreeJoint, pelvis frame = world when upright)
    dq[3:6] = rng.normal(size=3)  # and translation
    J = np.asarray(skel.getWorldJacobian(foot.body))
    dq[cols] = np.linalg.lstsq(J[:, cols], -J[:, :N_BASE] @ dq[:N_BASE], rcond=None)[0]
    assert np.abs(J @ dq).max() < 1e-9  # the sole is still
    skel.setVelocities(dq)
    w_pelvis = robot.angular_velocity(skel.getBodyNode(0))
    M = rng.normal(size=3) * 10.0  # N m
    J_feet = np.zeros((2, 6, robot.n_joints))
    J_feet[0] = robot.body_jacobian_joints(foot.body)
    tau = np.zeros(robot.n_joints)
    pelvis_attitude_torques(tau, J_feet, np.array([0]), np.zeros((4, 3)), 4, M, False, np.zeros((4, 3)),
                            np.zeros((2, 4, 4)))  # the left sole supports alone, unbounded
    power = float(tau @ dq[N_BASE:])
    assert power == pytest.approx(float(M @ w_pelvis), rel=1e-9, abs=1e-9)
    assert np.abs(tau[robot.groups["right"]]).max() == 0.0  # only the supporting leg acts


def _flat_sole(load: float, x: float = 0.025):
    """f_S, points and T of one flat sole at the origin (model I's corners: heel -0.05 m, toe +0.10 m, +-0.05 m
    sideways, 6 cm below the ankle), carrying ``load`` N with its centre of pressure at (x, 0) (heel and toe pairs
    weighted linearly)."""
    pts = np.array([[-0.05, -0.05, -0.06], [-0.05, 0.05, -0.06], [0.10, 0.05, -0.06], [0.10, -0.05, -0.06]])
    u = (x + 0.05) / 0.15  # the toe pair's share
    f = np.zeros((4, 3))
    f[:, 2] = -load / 2 * np.array([1 - u, 1 - u, u, u])  # f_S: the robot's push on the ground (down)
    return f, pts, np.eye(4)


def test_sole_room_keeps_the_asked_centre_of_pressure_on_the_sole():
    """``sole_room``: a pitch moment M_y on the pelvis asks the ground under the foot for d_x = -M_y / F_z (the ground's
    moment about the ankle, d x F_z e_z, is M); the share kept is the largest that leaves the centre of pressure on the
    sole's corners' box. Numbers from the sole's geometry: CoP at x = 0.025 m under 600 N, heel 0.075 m behind it and
    toe 0.075 m ahead."""
    from repro.control.attitude import sole_room
    f, pts, T = _flat_sole(600.0)
    assert sole_room(f, pts, T, 4, 0, 600.0, 0.0, 30.0) == pytest.approx(1.0)  # d_x = -0.05 m: on the sole
    assert sole_room(f, pts, T, 4, 0, 600.0, 0.0, 90.0) == pytest.approx(0.075 / 0.15)  # -0.15 m asked, 0.075 m room
    assert sole_room(f, pts, T, 4, 0, 600.0, 0.0, -90.0) == pytest.approx(0.075 / 0.15)  # toe side: the same room
    assert sole_room(f, pts, T, 4, 0, 600.0, 60.0, 0.0) == pytest.approx(0.05 / 0.1)  # roll: d_y = +0.1 m, 0.05 m room
    f, pts, T = _flat_sole(600.0, x=0.09)  # CoP near the toe: a toe-ward shift has 1 cm, a heel-ward one 14 cm
    assert sole_room(f, pts, T, 4, 0, 600.0, 0.0, -60.0) == pytest.approx(0.01 / 0.1)
    assert sole_room(f, pts, T, 4, 0, 600.0, 0.0, 60.0) == pytest.approx(1.0)
    assert sole_room(f, pts, T, 4, 0, 0.0, 0.0, 60.0) == 0.0  # an unloaded foot takes none
    # the sole turned 90 deg about z: its heel-toe axis is world y, so a roll moment now meets the long room
    R = np.eye(4)
    R[:3, :3] = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
    f, pts, _ = _flat_sole(600.0)
    pts_w = pts @ R[:3, :3].T
    assert sole_room(f, pts_w, R, 4, 0, 600.0, 60.0, 0.0) == pytest.approx(0.75)  # d = +0.1 m toe-ward, 0.075 m room
    assert sole_room(f, pts_w, R, 4, 0, 600.0, 60.0, 0.0) != sole_room(f, pts, T, 4, 0, 600.0, 60.0, 0.0)


def test_pelvis_hold_within_the_sole_keeps_the_stance_sole_from_tipping_after_fig11_push():
    """controller.pelvis.sole_bound on the robot (push_walking_stepping, Fig. 11's first push, 1500 N from the front at
    4.0 s): unbounded, the hold's pitch moment reaches the stance ankle at 5-10 times what the sole's centre of pressure
    holds and the stance sole tips (measured 0.81 rad within 0.3 s); bounded to the sole's room it stays within half of
    that (measured 0.27 rad)."""
    from term_runs import simulate

    def tilt(bound):
        r = simulate("push_walking_stepping", "compiled", f"controller.pelvis.sole_bound={bound}", duration=4.3)
        d = r.trace[(r.trace.t >= 4.0) & (r.trace.t <= 4.3)]
        worst = 0.0
        for f in ("lfoot", "rfoot"):
            on = d[f + "_contact"] > 0
            worst = max(worst, float(np.hypot(d[f + "_roll"], d[f + "_pitch"])[on].max()))
        return r.status, worst

    (status, on), (status_off, off) = tilt("true"), tilt("false")
    assert status == "ok" and status_off == "ok"
    assert off > 0.6  # rad: the sole tips, unbounded
    assert on < 0.5 * off


def test_pelvis_hold_excess_through_the_torso_pitches_the_pelvis_less_after_fig11_push():
    """controller.pelvis.excess: torso (with sole_bound): the hold's moment that the soles cannot take goes to the pelvis
    through the torso joints, the HAT taking the reaction. After Fig. 11's first push (push_walking_stepping, 4.0-4.6 s)
    the bound alone lets the pelvis pitch (measured 0.98 rad); with the excess it stays within three quarters of that
    (measured 0.60 rad) while the HAT turns more (measured 0.88 against 0.35 rad)."""
    from term_runs import pelvis_roll_pitch, simulate

    def run(excess):
        r = simulate("push_walking_stepping", "compiled", "controller.pelvis.sole_bound=true",
                     f"controller.pelvis.excess={excess}", duration=4.6)
        d = r.trace[(r.trace.t >= 4.0) & (r.trace.t <= 4.6)]
        return r.status, float(np.abs(pelvis_roll_pitch(d)[1]).max()), float(d.torso_pitch.abs().max())

    (status, pelvis_on, hat_on), (status_off, pelvis_off, hat_off) = run("torso"), run("none")
    assert status == "ok" and status_off == "ok"
    assert pelvis_off > 0.6  # rad: the pelvis pitches with the bound alone
    assert pelvis_on < 0.75 * pelvis_off
    assert hat_on > hat_off  # the HAT takes the reaction


def test_pelvis_excess_without_the_bound_is_refused_naming_the_file_and_field():
    """excess is what the sole bound leaves out: without the bound load_config refuses it, naming the file and field."""
    from repro.config import load_config
    from repro.errors import ConfigError
    from repro.run import REPO_ROOT
    path = REPO_ROOT / "configs" / "push_walking_stepping.yaml"
    with pytest.raises(ConfigError, match=rf"^{path}: controller\.pelvis\.excess = torso: needs controller\.pelvis\.sole_bound"):
        load_config(path, ["controller.pelvis.excess=torso"])
    assert load_config(path, ["controller.pelvis.excess=torso", "controller.pelvis.sole_bound=true"]).controller.pelvis.excess == "torso"
