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
    from term_runs import FIG11_BEFORE_SPEED_KEEPING as BEFORE, simulate

    def tilt(bound):
        r = simulate("push_walking_stepping", "compiled", *BEFORE, f"controller.pelvis.sole_bound={bound}", duration=4.3)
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
    from term_runs import FIG11_BEFORE_SPEED_KEEPING as BEFORE, pelvis_roll_pitch, simulate

    def run(excess):
        r = simulate("push_walking_stepping", "compiled", *BEFORE, "controller.pelvis.sole_bound=true",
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


def _left_sole_alone(knee: float = 0.9, x: float = 0.025, load: float = 600.0):
    """Model I standing, its left sole supporting alone: (robot, J_feet, T_feet, points, f_S, ankles) with f_S carrying
    ``load`` N at a centre of pressure ``x`` m ahead of the sole's origin (its corners 0.05 m behind and 0.10 m ahead:
    0.025 m is the sole's centre; heel and toe pairs weighted linearly)."""
    from repro.control.controller import ankle_joints
    robot = load_robot("model_i")
    stand(robot, knee=knee)
    foot = robot.feet["left"]
    J_feet, T_feet = np.zeros((2, 6, robot.n_joints)), np.zeros((2, 4, 4))
    J_feet[0], T_feet[0] = robot.body_jacobian_joints(foot.body), robot.world_transform(foot.body)
    points = np.zeros((8, 3))
    points[:4] = robot.points_world(foot.body, foot.corners_local)
    local = foot.corners_local
    u = (x - local[:, 0].min()) / np.ptp(local[:, 0])  # the toe pair's share
    f_S = np.zeros((8, 3))
    f_S[:4, 2] = -load / 2 * np.where(local[:, 0] > local[:, 0].mean(), u, 1 - u)  # the robot's push on the ground
    ankles = np.array([ankle_joints(robot, s) for s in ("left", "right")], dtype=np.int64)
    return robot, J_feet, T_feet, points, f_S, ankles


def _sole_torques(robot, J_feet, T_feet, points, f_S):
    """The joint torques that put f_S on the ground through the left sole's corners, eq. 12's CoM term left out."""
    from repro.control.attitude import sole_force_torque
    return np.array([sole_force_torque(J_feet[0], T_feet[0], points, f_S, 0, 4, i) for i in range(robot.n_joints)])


def test_ankle_bound_keeps_the_ankles_centre_of_pressure_on_the_sole():
    """``ankle_sole_bound`` (controller.ankle_bound): the torques of f_S alone pass untouched; a pitch moment M_y on the
    pelvis through the stance leg (-J_w^T M, the pelvis hold's form) asks the ground for d_x = -M_y / F_z, and of
    90 N m under 600 N (0.15 m asked, 0.075 m of room either way from the sole's centre) half is kept, and with the
    centre of pressure 6 cm ahead of the centre 0.135 / 0.15 heel-ward and 0.015 / 0.15 toe-ward. The ankle's torque
    is then that of a centre of pressure on the sole's edge, and the rest is out of the whole leg (the hip and knee
    too), so the leg no longer puts it on the pelvis."""
    from repro.control.attitude import ankle_sole_bound
    robot, J_feet, T_feet, points, f_S, ankles = _left_sole_alone()
    support, w, dq = np.array([0]), np.zeros(3), np.zeros(robot.n_joints)
    tau_f = _sole_torques(robot, J_feet, T_feet, points, f_S)
    tau = tau_f.copy()
    assert ankle_sole_bound(tau, J_feet, support, f_S, 4, points, T_feet, ankles, 0.0, w, dq) == (0.0, 0.0)
    assert np.array_equal(tau, tau_f)
    Jw = J_feet[0, :3]
    for My, kept in ((30.0, 1.0), (90.0, 0.5), (-90.0, 0.5)):  # heel-ward room 0.075 m, toe-ward 0.075 m
        tau = tau_f - Jw.T @ np.array([0.0, My, 0.0])
        e0, e1 = ankle_sole_bound(tau, J_feet, support, f_S, 4, points, T_feet, ankles, 0.0, w, dq)
        assert e1 == pytest.approx((1 - kept) * My, rel=1e-9)
        assert e0 == pytest.approx(0.0, abs=1e-9)
        np.testing.assert_allclose(tau, tau_f - Jw.T @ np.array([0.0, kept * My, 0.0]), atol=1e-9)
    # the centre of pressure 6 cm ahead of the sole's centre: 0.135 m of room heel-ward, 0.015 m toe-ward
    robot, J_feet, T_feet, points, f_S, ankles = _left_sole_alone(x=0.085)
    tau_f = _sole_torques(robot, J_feet, T_feet, points, f_S)
    for My, kept in ((90.0, 0.135 / 0.15), (-90.0, 0.015 / 0.15)):
        tau = tau_f - Jw.T @ np.array([0.0, My, 0.0])
        e0, e1 = ankle_sole_bound(tau, J_feet, support, f_S, 4, points, T_feet, ankles, 0.0, w, dq)
        assert e1 == pytest.approx((1 - kept) * My, rel=1e-9)
        assert e0 == pytest.approx(0.0, abs=1e-9)
        np.testing.assert_allclose(tau, tau_f - Jw.T @ np.array([0.0, kept * My, 0.0]), atol=1e-9)
    # a roll moment meets the sideways room, 0.05 m of it: 60 N m asks d_y = +0.1 m
    tau = tau_f - Jw.T @ np.array([60.0, 0.0, 0.0])
    e0, e1 = ankle_sole_bound(tau, J_feet, support, f_S, 4, points, T_feet, ankles, 0.0, w, dq)
    assert e0 == pytest.approx(30.0, rel=1e-9)
    # an unloaded sole takes no moment: all of it out of the leg
    tau = -Jw.T @ np.array([0.0, 10.0, 0.0])
    ankle_sole_bound(tau, J_feet, support, np.zeros((8, 3)), 4, points, T_feet, ankles, 0.0, w, dq)
    np.testing.assert_allclose(tau, 0.0, atol=1e-9)


def test_yaw_bound_keeps_the_ankles_yaw_moment_within_the_soles_friction():
    """``ankle_yaw_bound`` (controller.yaw.sole_bound): the torques of f_S alone pass untouched; a yaw moment M_z on the
    pelvis through the stance leg asks the ground for M_z by friction. 600 N at the sole's centre on its four corners
    (0.15 x 0.10 m, each 0.0901 m from the centre) hold at most 4 x 0.0901 x mu x 150 N = 43.3 N m at mu = 0.8, and
    less when f_S already uses the corners' friction for a horizontal force (100 N forward per corner: sqrt(120^2 -
    100^2) = 66.3 N each, 23.9 N m). 20 N m passes; of 100 N m the room is kept and the rest is out of the whole leg,
    either sign; an unloaded sole takes none."""
    from repro.control.attitude import ankle_yaw_bound
    robot, J_feet, T_feet, points, f_S, ankles = _left_sole_alone()
    support, mu, w, dq = np.array([0]), 0.8, np.zeros(3), np.zeros(robot.n_joints)
    tau_f = _sole_torques(robot, J_feet, T_feet, points, f_S)
    tau = tau_f.copy()
    assert ankle_yaw_bound(tau, J_feet, support, f_S, 4, points, T_feet, ankles, mu, 0.0, w, dq) == 0.0
    assert np.array_equal(tau, tau_f)
    Jw = J_feet[0, :3]
    rho = np.hypot(*(points[:4, :2] - points[:4, :2].mean(axis=0)).T)
    np.testing.assert_allclose(rho, np.hypot(0.075, 0.05), rtol=1e-6)
    room = float(np.sum(rho * mu * 150.0))
    assert room == pytest.approx(43.27, abs=0.01)
    for Mz, kept in ((20.0, 20.0), (100.0, room), (-100.0, -room)):
        tau = tau_f - Jw.T @ np.array([0.0, 0.0, Mz])
        e2 = ankle_yaw_bound(tau, J_feet, support, f_S, 4, points, T_feet, ankles, mu, 0.0, w, dq)
        assert e2 == pytest.approx(Mz - kept, abs=1e-9)
        np.testing.assert_allclose(tau, tau_f - Jw.T @ np.array([0.0, 0.0, kept]), atol=1e-9)
    # f_S's own horizontal forces use part of each corner's friction
    pushed = f_S.copy()
    pushed[:4, 0] = 100.0
    tau_f = _sole_torques(robot, J_feet, T_feet, points, pushed)
    tau = tau_f - Jw.T @ np.array([0.0, 0.0, 100.0])
    e2 = ankle_yaw_bound(tau, J_feet, support, pushed, 4, points, T_feet, ankles, mu, 0.0, w, dq)
    room = float(np.sum(rho * np.sqrt((mu * 150.0) ** 2 - 100.0 ** 2)))
    assert room == pytest.approx(23.9, abs=0.05)
    assert e2 == pytest.approx(100.0 - room, rel=1e-9)
    # an unloaded sole takes no yaw moment: all of it out of the leg
    tau = -Jw.T @ np.array([0.0, 0.0, 10.0])
    assert ankle_yaw_bound(tau, J_feet, support, np.zeros((8, 3)), 4, points, T_feet, ankles, mu, 0.0, w, dq) == pytest.approx(10.0)
    np.testing.assert_allclose(tau, 0.0, atol=1e-9)


def test_ankle_bound_counts_the_dampers_torque_at_the_rates_that_hold_the_sole_still():
    """With ``damper`` b the bound counts the passive ankle damper's -b q'_hold, q'_hold the ankle rates that hold the
    sole still while the rest of the robot moves (-adj(J_a) w_s / det J_a, ``shank_rate``): here the pelvis turns, the left sole stays still,
    and those rates are the ankles' own. Commanded torques that cancel the damper (+b q'_hold, the feed-forward's) put
    no moment on the sole, so counted they pass untouched; not counted (b = 0) they read as a moment off the sole and
    are cut."""
    from repro.control.attitude import ankle_sole_bound
    from repro.control.torque import ankle_adjugate, shank_rate
    robot, J_feet, T_feet, points, f_S, ankles = _left_sole_alone()
    skel, foot = robot.skel, robot.feet["left"]
    rng = np.random.default_rng(0)
    v = np.zeros(skel.getNumDofs())
    v[:3] = rng.normal(size=3) * 3.0  # rad/s, the pelvis turning
    J = np.asarray(skel.getWorldJacobian(foot.body))
    cols = N_BASE + robot.groups["left"]
    v[cols] = np.linalg.lstsq(J[:, cols], -J[:, :N_BASE] @ v[:N_BASE], rcond=None)[0]
    assert np.abs(J @ v).max() < 1e-9  # the sole is still
    skel.setVelocities(v)
    w, dq = robot.angular_velocity(skel.getBodyNode(0)), v[N_BASE:]
    a = ankles[0]
    *adj, det = ankle_adjugate(J_feet[0], a[0], a[1], a[2])
    hold = -np.reshape(adj, (3, 3)) @ np.array(shank_rate(w, J_feet[0], a[0], a[1], a[2], dq)) / det
    np.testing.assert_allclose(hold, dq[a], rtol=1e-9, atol=1e-12)
    b = 200.0  # N m s/rad: large, so that the damper's torque alone is off the sole
    tau_f = _sole_torques(robot, J_feet, T_feet, points, f_S)
    tau0 = tau_f.copy()
    tau0[a] += b * dq[a]
    tau = tau0.copy()
    assert ankle_sole_bound(tau, J_feet, np.array([0]), f_S, 4, points, T_feet, ankles, b, w, dq) == (0.0, 0.0)
    np.testing.assert_allclose(tau, tau0, atol=1e-9)
    tau = tau0.copy()
    e0, e1 = ankle_sole_bound(tau, J_feet, np.array([0]), f_S, 4, points, T_feet, ankles, 0.0, w, dq)
    assert np.hypot(e0, e1) > 1.0  # N m cut
    # the yaw bound (controller.yaw.sole_bound) counts the same damper: the feed-forward's yaw passes, not counted it
    # reads as a yaw moment off the sole (0.8 x 600 N over the corners holds 43 N m; b q'_hold here asks more)
    from repro.control.attitude import ankle_yaw_bound
    tau = tau0.copy()
    assert ankle_yaw_bound(tau, J_feet, np.array([0]), f_S, 4, points, T_feet, ankles, 0.8, b, w, dq) == 0.0
    np.testing.assert_allclose(tau, tau0, atol=1e-9)
    tau = tau0.copy()
    assert abs(ankle_yaw_bound(tau, J_feet, np.array([0]), f_S, 4, points, T_feet, ankles, 0.8, 0.0, w, dq)) > 1.0


def _max_contact_tilt(trace, t0, t1):
    """rad: the largest tilt (angle of the normal from the vertical) of a sole in contact over [t0, t1] s."""
    d = trace[(trace.t >= t0) & (trace.t <= t1)]
    worst = 0.0
    for f in ("lfoot", "rfoot"):
        on = d[f + "_contact"] > 0
        worst = max(worst, float(np.hypot(d[f + "_roll"], d[f + "_pitch"])[on].max()))
    return worst


def test_ankle_bound_on_the_robot_keeps_the_stance_sole_from_tipping_after_fig11_push():
    """controller.ankle_bound on push_walking_stepping, Fig. 11's first push (1500 N from the front at 4.0 s): without
    it the stance ankle asks the ground for a centre of pressure off the sole and the sole tips (measured 0.81 rad in
    contact within 0.3 s); with every supporting ankle held to its sole's room it stays within half of that (measured
    0.27 rad)."""
    from term_runs import FIG11_BEFORE_SPEED_KEEPING as BEFORE, simulate
    on = simulate("push_walking_stepping", "compiled", *BEFORE, "controller.ankle_bound.enabled=true", duration=4.3)
    off = simulate("push_walking_stepping", "compiled", *BEFORE, "controller.pelvis.sole_bound=false", duration=4.3)
    assert on.status == "ok" and off.status == "ok"
    tilt_on, tilt_off = _max_contact_tilt(on.trace, 4.0, 4.3), _max_contact_tilt(off.trace, 4.0, 4.3)
    assert tilt_off > 0.6  # rad: the sole tips
    assert tilt_on < 0.5 * tilt_off


FEEDFORWARD_ALL = ("scenario.speed=0.85", "scenario.pushes.0.start=4.02", "controller.damping.ankle_model=20",
                   "controller.damping.ankle_feedforward=all")  # 0.85 m/s, a push instant and speed of no evaluation


def test_ankle_bound_on_the_robot_with_the_dampers_feedforward_holds_the_stance_sole_through_fig12_push():
    """With the ankles' damper fed forward on every sole (controller.damping.ankle_feedforward: all) the stepping gait's
    stance sole tips in Fig. 12's push (speed_walking_stepping at 0.85 m/s, pushed at 4.02 s; measured 0.83 rad in
    contact by 4.4 s, its ankle at the 250 N m effort). The bound, counting the damper at the rates that hold the sole
    still (controller.ankle_bound.damper), keeps it within half of that (measured 0.21 rad), and the run goes on."""
    from term_runs import simulate
    on = simulate("speed_walking_stepping", "compiled", *FEEDFORWARD_ALL, "controller.ankle_bound.enabled=true",
                  "controller.ankle_bound.damper=20", duration=4.4)
    off = simulate("speed_walking_stepping", "compiled", *FEEDFORWARD_ALL, duration=4.4)
    assert on.status == "ok"
    tilt_on, tilt_off = _max_contact_tilt(on.trace, 4.0, 4.4), _max_contact_tilt(off.trace, 4.0, 4.4)
    assert tilt_off > 0.6
    assert tilt_on < 0.5 * tilt_off


def test_ankle_bound_with_the_feedforward_on_every_sole_needs_the_damper_counted():
    """The feed-forward on the supporting soles cancels the damper; a bound that does not count the damper reads it as
    a moment off the sole (the gait then falls, measured at 1.68 s unpushed), so load_config refuses it, naming the
    file and the field."""
    from repro.config import load_config
    from repro.errors import ConfigError
    from repro.run import REPO_ROOT
    path = REPO_ROOT / "configs" / "speed_walking_stepping.yaml"
    ff = ["controller.damping.ankle_model=20", "controller.damping.ankle_feedforward=all", "controller.ankle_bound.enabled=true"]
    with pytest.raises(ConfigError, match=rf"^{path}: controller\.ankle_bound\.damper = 0: with controller\.damping\."
                                          r"ankle_feedforward = all needs 20"):
        load_config(path, ff)
    with pytest.raises(ConfigError, match=rf"^{path}: controller\.ankle_bound\.damper = 0: with controller\.damping\."):
        load_config(path, ff[:2] + ["controller.yaw.sole_bound=true"])  # the yaw bound counts the same damper
    assert load_config(path, ff + ["controller.ankle_bound.damper=20"]).controller.ankle_bound.damper == 20.0


@pytest.mark.parametrize("loop", ["python", "compiled"])
def test_yaw_bound_on_the_robot_keeps_the_soles_from_spinning_under_the_pelvis_holds_yaw(loop):
    """Standing (stand_push unpushed) turned by 0.1 rad, with eq. 19 off and the pelvis hold on yaw too (axes [1, 1, 1],
    1000 N m/rad): the hold asks 100 N m of yaw of the two soles through the legs, and their friction holds about
    2 x 0.8 x 368 N x 0.09 m = 53 N m. Without controller.yaw.sole_bound the soles spin, up to 0.15 rad within 0.5 s
    (measured, both loops); with every ankle's yaw held within its sole's friction they stay within 0.02 rad (measured
    0.012 rad at most, 0.004 rad at the end), while the pelvis turns back all the same (to within 0.002 rad of the
    reference, measured both ways)."""
    from term_runs import YAW_OFFSET, simulate

    def slip(on):
        d = simulate("stand_push", loop, "scenario.push_force=0", "controller.yaw.heading=false",
                     "controller.pelvis.axes=[1,1,1]", f"controller.yaw.sole_bound={str(on).lower()}", duration=0.5,
                     perturb="yaw_offset").trace
        assert (d.lfoot_contact > 0).all() and (d.rfoot_contact > 0).all()
        assert abs(float(d.base_yaw.iloc[-1])) < 0.01  # rad: the pelvis is turned back either way
        return max(float((d[f + "_yaw"] - YAW_OFFSET).abs().max()) for f in ("lfoot", "rfoot"))

    assert slip(False) > 0.1  # rad: the soles spin
    assert slip(True) < 0.02


def test_torso_yaw_held_to_the_pelvis_turns_the_base_less_after_fig11_push():
    """controller.attitude.yaw: pelvis (eq. 24's yaw as a local feedback, the HAT's yaw held to the pelvis's) on
    push_walking_stepping after Fig. 11's first push (4.0-4.6 s). Holding the HAT at world yaw zero leaves the push's
    yaw impulse to the pelvis and legs alone: the base turns 1.30 rad and the torso yaw joint reaches its 1.0 rad limit
    (measured). With the HAT turning with the pelvis the whole robot's yaw inertia takes it: the base turns within
    half of that (measured 0.40 rad) and the torso yaw joint stays near zero (measured 0.10 rad)."""
    from term_runs import FIG11_BEFORE_SPEED_KEEPING as BEFORE, simulate

    def run(yaw):
        r = simulate("push_walking_stepping", "compiled", *BEFORE, f"controller.attitude.yaw={yaw}", duration=4.6)
        d = r.trace[(r.trace.t >= 4.0) & (r.trace.t <= 4.6)]
        return r.status, float(d.base_yaw.abs().max()), float(d.q_torso_yaw.abs().max())

    (status, base_p, joint_p), (status_w, base_w, joint_w) = run("pelvis"), run("world")
    assert status == "ok" and status_w == "ok"
    assert base_w > 1.0  # rad
    assert base_p < 0.5 * base_w
    assert joint_p < 0.5 * joint_w


def test_passivity_book_reads_eq24s_yaw_reference_as_the_controller_does():
    """With controller.attitude.yaw: pelvis the trace's torso_yaw_des is the scenario's (zero); the passivity book
    (``repro.passivity.Terms.torso_ref``) adds the base's yaw, as the controller does, so that eq. 24's storage
    1/2 K_PA |e|^2 is the controller's. After Fig. 11's first push the HAT stays within 0.1 rad of the pelvis's yaw
    while both turn about 0.4 rad (measured): the yaw part of the book's error e stays below half of the one against
    the world's reference (a book that ignored the field would give the two equal)."""
    from repro.config import load_config
    from repro.passivity import Terms, rotation_vectors
    from repro.run import REPO_ROOT
    from term_runs import FIG11_BEFORE_SPEED_KEEPING as BEFORE, simulate
    r = simulate("push_walking_stepping", "compiled", *BEFORE, "controller.attitude.yaw=pelvis", duration=4.6)
    cfg = load_config(REPO_ROOT / "configs" / "push_walking_stepping.yaml",
                      [*BEFORE, "controller.attitude.yaw=pelvis"]).model_dump()
    d = r.trace[(r.trace.t >= 4.0) & (r.trace.t <= 4.6)].reset_index(drop=True)
    world_cfg = {**cfg, "controller": {**cfg["controller"], "attitude": {**cfg["controller"]["attitude"], "yaw": "world"}}}
    pelvis, world = Terms(cfg, "model_i", d), Terms(world_cfg, "model_i", d)
    e_p = np.abs(rotation_vectors(pelvis.torso_state(), pelvis.torso_ref())[:, 2]).max()
    e_w = np.abs(rotation_vectors(world.torso_state(), world.torso_ref())[:, 2]).max()
    assert e_w > 0.3  # rad: the HAT turns with the pelvis, away from world yaw zero
    assert e_p < 0.5 * e_w


def test_torso_reference_turns_with_the_pelvis_when_the_robot_turns_as_one_body():
    """``torso_reference`` with the pelvis reading: model I standing, turned 0.3 rad about the vertical and turning
    rigidly at 1.5 rad/s (joints still), so that the HAT keeps the pelvis's yaw and yaw rate. Eq. 24's yaw moment
    (``attitude_moment`` on DART's HAT rotation and rate) is then zero, while against the world's reference it is
    about K_PA 0.3 + K_DA 1.5 (a reference that added the pelvis's rate with the wrong sign would leave K_DA 3)."""
    from repro.control.attitude import attitude_moment
    from repro.control.controller import torso_reference
    robot = load_robot("model_i")
    stand(robot, knee=0.9)
    skel = robot.skel
    q, v = robot.positions().copy(), np.zeros(skel.getNumDofs())
    q[2] += 0.3  # rad: the FreeJoint's rotation vector, z (upright: a yaw)
    v[2] = 1.5  # rad/s: the pelvis's rate about its z, the world's vertical when upright
    skel.setPositions(q)
    skel.setVelocities(v)
    pel, hat = skel.getBodyNode(0), skel.getBodyNode("hat")
    R_pel, w_pel = robot.rotation(pel), robot.angular_velocity(pel)
    R_hat, w_hat = robot.rotation(hat), robot.angular_velocity(hat)
    zero = np.zeros(3)
    kp, kd = 1000.0, 10.0
    rpy, rate = torso_reference(zero, zero, R_pel, w_pel, True)
    assert rpy[2] == pytest.approx(0.3, abs=1e-9) and rate[2] == pytest.approx(1.5, abs=1e-9)
    M = attitude_moment(R_hat, w_hat, rpy, rate, kp, kd, (1.0, 1.0, 1.0))
    assert abs(M[2]) < 1e-6  # N m
    rpy, rate = torso_reference(zero, zero, R_pel, w_pel, False)
    M_world = attitude_moment(R_hat, w_hat, rpy, rate, kp, kd, (1.0, 1.0, 1.0))
    assert M_world[2] == pytest.approx(-(kp * 0.3 + kd * 1.5), rel=0.02)


def test_sole_attitude_holds_the_swing_sole_at_its_yaw_reference():
    """``sole_attitude_torques``: a level sole turned by 0.3 rad gets the yaw moment -kp 0.3 against a reference of zero
    (the world's heading) and none against a reference of 0.3 rad (the pelvis's, stepping.sole_heading: pelvis)."""
    from repro.control.swing import sole_attitude_torques
    psi, kp = 0.3, 250.0
    T = np.eye(4)
    T[:2, :2] = [[np.cos(psi), -np.sin(psi)], [np.sin(psi), np.cos(psi)]]
    J = np.zeros((6, 3))
    J[:3, :3] = np.eye(3)  # three ankle joints about the world's axes
    joints = np.array([0, 1, 2])
    tau = np.zeros(3)
    sole_attitude_torques(tau, T, np.zeros(6), J, joints, kp, 0.0, 0.0)
    np.testing.assert_allclose(tau, [0.0, 0.0, -kp * psi], atol=1e-9)
    tau = np.zeros(3)
    sole_attitude_torques(tau, T, np.zeros(6), J, joints, kp, 0.0, psi)
    np.testing.assert_allclose(tau, 0.0, atol=1e-9)


def test_sole_heading_on_the_robot_twists_the_hips_less_after_fig11_push():
    """scenario.stepping.sole_heading: pelvis on push_walking_stepping through Fig. 11's first push (1500 N from the
    front at 4.0 s, which turns the base by up to 0.7 rad): with the swing sole held at the world's zero yaw the steps
    land twisted under the turned pelvis and a hip's yaw joint reaches 0.82 rad within the second after the push
    (measured); with the sole turned with the pelvis's heading it stays within 0.85 of that (measured 0.59 rad)."""
    from term_runs import FIG11_BEFORE_OUTWARD, simulate

    def hip_yaw(heading):
        r = simulate("push_walking_stepping", "compiled", *FIG11_BEFORE_OUTWARD,
                     f"scenario.stepping.sole_heading={heading}", duration=5.0)
        assert r.status == "ok"
        d = r.trace[(r.trace.t >= 4.0) & (r.trace.t <= 5.0)]
        return float(d[["q_left_hip_yaw", "q_right_hip_yaw"]].abs().to_numpy().max())

    world, pelvis = hip_yaw("world"), hip_yaw("pelvis")
    assert world > 0.75  # rad: the legs twisted under the turned pelvis
    assert pelvis < 0.85 * world

