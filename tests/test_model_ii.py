"""Model II (Sec. V-A, Fig. 1(c)): model I's legs and trunk with two 7-DOF arms on the HAT."""
import numpy as np
import pytest

from repro.model import build_urdf
from repro.model.pose import stand
from repro.model.robot import load_robot

ARM_PARTS = ("shoulder", "elbow", "upper_arm", "forearm", "wrist", "hand")


@pytest.fixture(scope="module")
def robot():
    return load_robot("model_ii")


def _masses(robot) -> dict[str, float]:
    skel = robot.skel
    return {skel.getBodyNode(i).getName(): skel.getBodyNode(i).getMass() for i in range(skel.getNumBodyNodes())}


def test_mass_split_keeps_75_kg_with_the_arms_taken_from_the_hat(robot):
    mass = _masses(robot)
    for side in ("left", "right"):
        leg = sum(m for n, m in mass.items() if n.startswith(side + "_") and not any(k in n for k in ARM_PARTS))
        arm = sum(m for n, m in mass.items() if n.startswith(side + "_") and any(k in n for k in ARM_PARTS))
        assert leg == pytest.approx(14.2)
        assert arm == pytest.approx(3.75)  # upper arm 2.1 + forearm 1.2 + hand 0.45 kg
    assert mass["pelvis"] == pytest.approx(7.5)
    assert sum(m for n, m in mass.items() if n.startswith("torso") or n == "hat") == pytest.approx(39.1 - 7.5)
    assert robot.mass == pytest.approx(75.0)


def test_seven_dof_legs_and_arms_three_dof_trunk(robot):
    g = robot.groups
    assert [len(g[k]) for k in ("left", "right", "left_arm", "right_arm", "torso")] == [7, 7, 7, 7, 3]
    assert robot.n_joints == 31
    for side in ("left", "right"):
        arm = [robot.joint_names[i] for i in g[side + "_arm"]]
        assert [sum(k in n for n in arm) for k in ("shoulder", "elbow", "wrist")] == [3, 1, 3]


def test_arms_hang_from_the_hat(robot):
    skel = robot.skel
    for side in ("left", "right"):
        assert skel.getBodyNode(f"{side}_shoulder_pitch_link").getParentBodyNode().getName() == "hat"


def test_standing_com_equals_model_i(robot):
    """HAT + hanging arms keep model I's upper-body CoM (HAT CoM height rounded to 0.1 mm)."""
    model_i = load_robot("model_i")
    stand(model_i, knee=0.6)
    stand(robot, knee=0.6)
    # the rounding moves 31.5 kg by <= 0.05 mm: <= 2.1e-5 m of the whole-body CoM
    assert np.allclose(robot.com(), model_i.com(), atol=2.5e-5)


def test_arms_mirror_each_other_and_hang_straight(robot):
    stand(robot, knee=0.6)
    left = robot.points_world(robot.skel.getBodyNode("left_hand"), np.zeros((1, 3)))[0]
    right = robot.points_world(robot.skel.getBodyNode("right_hand"), np.zeros((1, 3)))[0]
    shoulder = robot.points_world(robot.skel.getBodyNode("left_shoulder_pitch_link"), np.zeros((1, 3)))[0]
    assert left[[0, 2]] == pytest.approx(right[[0, 2]], abs=1e-12) and left[1] == pytest.approx(-right[1], abs=1e-12)
    assert shoulder[2] - left[2] == pytest.approx(build_urdf.UPPER_ARM + build_urdf.FOREARM, abs=1e-12)


def test_arm_torques_hold_the_arms_against_gravity(robot):
    """tau = J_S^T f_S with J_S relative to the CoM loads the arm joints (Sec. V-B: "the contact
    forces are distributed to whole-body including the arms"): with the shoulders raised forward the
    shoulder-pitch torque of the gravity-compensating GAF equals the arm's static gravity torque."""
    from repro.model.robot import N_BASE

    stand(robot, knee=0.6)
    skel = robot.skel
    q = skel.getPositions()
    i = N_BASE + robot.joint_index("left_shoulder_pitch")
    q[i] = -0.8  # rad, arm raised forward
    skel.setPositions(q)
    feet = [robot.feet[s] for s in ("left", "right")]
    J_S = np.vstack([robot.points_jacobian(f.body, f.corners_local) for f in feet])
    f_S = np.tile([0.0, 0.0, -robot.mass * 9.81 / 8], 8)  # force on the ground, N, equal corners
    tau = J_S.T @ f_S
    # gravity torque of the arm about the shoulder-pitch axis: (r_arm - r_shoulder) x m_arm g, y part
    arm = [skel.getBodyNode(n) for n in ("left_shoulder_pitch_link", "left_shoulder_roll_link", "left_upper_arm",
                                         "left_forearm", "left_wrist_yaw_link", "left_wrist_pitch_link", "left_hand")]
    m = sum(b.getMass() for b in arm)
    c = sum(b.getMass() * np.asarray(b.getCOM()) for b in arm) / m
    o = np.asarray(arm[0].getWorldTransform().translation())
    gravity_moment = np.cross(c - o, [0.0, 0.0, -m * 9.81])[1]
    assert tau[i - N_BASE] == pytest.approx(-gravity_moment, rel=1e-9)
    assert abs(gravity_moment) > 5.0  # N m: the check is not trivially zero


def test_urdf_files_are_what_the_builder_writes():
    assert build_urdf.MODEL_II_PATH.read_text() == build_urdf.model_ii_urdf()
    assert build_urdf.MODEL_I_PATH.read_text() == build_urdf.model_i_urdf()


def _damping_eigenvalue(robot, cfg) -> float:
    """Largest real part of the eigenvalues of dt M^-1 D (joint block), the explicit joint damping's
    step factor: v+ = (1 - dt M^-1 D) v is stable only below 2."""
    from repro.model.robot import N_BASE

    d = np.zeros(robot.n_joints)
    g, c = robot.groups, cfg.controller.damping
    d[g["legs"]], d[g["torso"]], d[g["arms"]] = c.legs, c.torso, c.arms
    M_inv = np.linalg.inv(np.asarray(robot.skel.getMassMatrix()))[N_BASE:, N_BASE:]
    return float(np.linalg.eigvals(cfg.sim.control_period * M_inv @ np.diag(d)).real.max())


def test_shipped_arm_damping_is_stable_at_the_control_period(robot):
    """configs/squat_full_body.yaml: the hand about the forearm axis (2.2e-4 kg m^2) bounds the arm damping."""
    from pathlib import Path

    from repro.config import load_config

    path = Path(__file__).resolve().parent.parent / "configs" / "squat_full_body.yaml"
    stand(robot, knee=1.1)
    assert _damping_eigenvalue(robot, load_config(path)) < 2.0
    assert _damping_eigenvalue(robot, load_config(path, ["controller.damping.arms=2.0"])) > 2.0  # why not 2.0
