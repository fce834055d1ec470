"""Model I as the paper describes it (Sec. V-A) and the loader's errors."""
import numpy as np
import pytest

from repro.errors import ModelError
from repro.model.pose import stand
from repro.model.robot import load_robot


@pytest.fixture(scope="module")
def robot():
    return load_robot("model_i")


def test_masses_are_the_papers(robot):
    skel = robot.skel
    mass = {skel.getBodyNode(i).getName(): skel.getBodyNode(i).getMass() for i in range(skel.getNumBodyNodes())}
    for side in ("left", "right"):
        leg = sum(m for n, m in mass.items() if n.startswith(side + "_"))
        assert leg == pytest.approx(14.2)
    assert mass["pelvis"] == pytest.approx(7.5)
    assert sum(m for n, m in mass.items() if n.startswith("torso") or n == "hat") == pytest.approx(39.1)
    assert robot.mass == pytest.approx(75.0)


def test_seven_dof_legs_and_three_dof_torso(robot):
    assert len(robot.groups["left"]) == 7 and len(robot.groups["right"]) == 7
    assert len(robot.groups["torso"]) == 3
    assert robot.n_joints == 17


def test_ankle_group_is_the_three_ankle_joints_of_each_leg(robot):
    """groups["ankles"] is where sim.ankle_damping and the JointPD ankle gains act."""
    names = [robot.joint_names[i] for i in robot.groups["ankles"]]
    assert names == [f"{s}_ankle_{a}" for s in ("left", "right") for a in ("yaw", "pitch", "roll")]


def test_hip_height_and_sole(robot):
    stand(robot, knee=0.0)
    hip = np.asarray(robot.skel.getBodyNode("left_hip_yaw_link").getWorldTransform().translation())
    assert hip[2] == pytest.approx(0.70, abs=1e-9)
    f = robot.feet["left"]
    assert (f.length, f.width) == pytest.approx((0.15, 0.10))
    assert f.corners_local[:, 0].min() == pytest.approx(-0.05)  # ankle 0.05 m in front of the heel
    assert f.corners_local[:, 2] == pytest.approx(-0.06)  # bottom face


def test_knee_cannot_hyperextend(robot):
    j = robot.skel.getJoint("left_knee_pitch")
    assert j.getPositionLowerLimit(0) > 0 and j.areLimitsEnforced()


def test_broken_and_missing_files_fail_clearly(tmp_path):
    with pytest.raises(ModelError, match="not found"):
        load_robot(tmp_path / "nope.urdf")
    bad = tmp_path / "bad.urdf"
    bad.write_text((load_robot("model_i").path.read_text()).replace('<mass value="6.8"/>', '<mass value="5.8"/>'))
    with pytest.raises(ModelError, match="total mass"):
        load_robot(bad)
