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
    pelvis_attitude_torques(tau, J_feet, np.array([0]), np.zeros((4, 3)), 4, M)  # the left sole supports alone
    power = float(tau @ dq[N_BASE:])
    assert power == pytest.approx(float(M @ w_pelvis), rel=1e-9, abs=1e-9)
    assert np.abs(tau[robot.groups["right"]]).max() == 0.0  # only the supporting leg acts
