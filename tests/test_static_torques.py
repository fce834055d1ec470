"""Eq. 12 with eq. 13: tau = J_S^T f_S holds a robot at rest under the distributed ground forces.

With the CoM as base coordinate gravity drops out of the joint equations (shared/paper/NOTES.md):
applying the reactions -f_S of a distribution whose ZMP lies under the CoM, and the torques
J_S^T f_S, the joints do not accelerate. With the torque sign flipped they do, strongly.
"""
import numpy as np
import pytest

from repro.control.distribution import distribute_contact_forces
from repro.control.gaf import GRAVITY
from repro.model.pose import stand
from repro.model.robot import N_BASE, load_robot


def _joint_accelerations(sign: float, knee: float, torso_pitch: float) -> np.ndarray:
    robot = load_robot("model_i")
    stand(robot, knee)
    skel = robot.skel
    q = skel.getPositions()
    q[N_BASE + robot.joint_index("torso_pitch")] = torso_pitch
    skel.setPositions(q)
    feet = [robot.feet[s] for s in ("left", "right")]
    pts = np.vstack([robot.points_world(f.body, f.corners_local) for f in feet])
    r_C = robot.com()
    f_P = robot.mass * GRAVITY  # at rest: the weight pressing on the ground
    f_S = distribute_contact_forces(f_P, r_C[:2], pts)  # ZMP under the CoM
    J_S = np.vstack([robot.points_jacobian(f.body, f.corners_local) for f in feet])
    tau = sign * (J_S.T @ f_S.reshape(-1))
    for k, f in enumerate(feet):
        for c_local, F in zip(f.corners_local, f_S[4 * k:4 * k + 4]):
            f.body.addExtForce(-F, c_local, False, True)  # ground reaction on the robot
    forces = np.zeros(skel.getNumDofs())
    forces[N_BASE:] = tau
    skel.setForces(forces)
    skel.computeForwardDynamics()
    return np.asarray(skel.getAccelerations())


@pytest.mark.parametrize("knee,torso_pitch", [(0.6, 0.0), (1.1, 0.3), (1.5, -0.2)])
def test_joints_do_not_accelerate_under_static_torques(knee, torso_pitch):
    acc = _joint_accelerations(+1.0, knee, torso_pitch)
    assert np.abs(acc).max() < 1e-8  # rad/s^2 (and the base: zero wrench about the CoM)


def test_flipped_torque_sign_accelerates_the_joints():
    acc = _joint_accelerations(-1.0, 1.1, 0.0)
    assert np.abs(acc[N_BASE:]).max() > 10.0
