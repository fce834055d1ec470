"""Initial configurations: standing on both soles with bent knees."""
from __future__ import annotations

import numpy as np

from repro.model.robot import N_BASE, Robot


def stand(robot: Robot, knee: float, sink: float = 0.0, com_velocity=(0.0, 0.0, 0.0), feet_y: float | None = None) -> None:
    """Put the robot upright on flat soles, knees bent by ``knee`` rad, feet centred at the origin.

    Hip pitch -knee/2 and ankle pitch -knee/2 keep the thigh and shank symmetric and the sole
    flat. ``feet_y`` (m): the lateral distance of each sole centre from the mid-line; None keeps
    the legs vertical (the hips' spacing); otherwise equal and opposite hip and ankle roll angles
    bring the soles in (or out), still flat. The soles' bottoms end ``sink`` m below z = 0 (about the static spring deflection).
    The pelvis (and the upper body with it) is given the linear velocity ``com_velocity`` (m/s,
    world frame) while the soles stay at rest: each leg's joint rates are the minimum-norm
    solution of J_foot dq = 0 with the base velocity given, so the state is consistent with
    both soles on the ground.
    """
    skel = robot.skel
    q = np.zeros(skel.getNumDofs())
    for side in ("left", "right"):
        q[N_BASE + robot.joint_index(f"{side}_hip_pitch")] = -knee / 2
        q[N_BASE + robot.joint_index(f"{side}_knee_pitch")] = knee
        q[N_BASE + robot.joint_index(f"{side}_ankle_pitch")] = -knee / 2
    skel.setPositions(q)
    if feet_y is not None:
        for side, sign in (("left", 1.0), ("right", -1.0)):
            f = robot.feet[side]
            hip = np.asarray(skel.getBodyNode(f"{side}_hip_roll_link").getWorldTransform().translation())
            ankle = np.asarray(skel.getBodyNode(f"{side}_ankle_pitch_link").getWorldTransform().translation())
            length = hip[2] - ankle[2]
            phi = np.arcsin(np.clip((abs(hip[1]) - feet_y) / length, -1.0, 1.0))
            q[N_BASE + robot.joint_index(f"{side}_hip_roll")] = -sign * phi
            q[N_BASE + robot.joint_index(f"{side}_ankle_roll")] = sign * phi
        skel.setPositions(q)
    soles = np.array([robot.points_world(robot.feet[s].body, robot.feet[s].centre_local[None])[0] for s in ("left", "right")])
    mid = soles.mean(axis=0)
    q[3:6] = -mid + np.array([0.0, 0.0, -sink])
    skel.setPositions(q)
    dq = np.zeros(skel.getNumDofs())
    dq[3:6] = com_velocity  # FreeJoint linear velocity (pelvis frame = world frame when upright)
    for side in ("left", "right"):
        cols = N_BASE + robot.groups[side]
        J = np.asarray(skel.getWorldJacobian(robot.feet[side].body))
        dq[cols] = np.linalg.lstsq(J[:, cols], -J[:, :N_BASE] @ dq[:N_BASE], rcond=None)[0]
    skel.setVelocities(dq)
