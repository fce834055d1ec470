"""Initial configurations: standing on both soles with bent knees."""
from __future__ import annotations

import numpy as np

from repro.model.robot import N_BASE, Robot


def stand(robot: Robot, knee: float, sink: float = 0.0, com_velocity=(0.0, 0.0, 0.0)) -> None:
    """Put the robot upright on flat soles, knees bent by ``knee`` rad, feet centred at the origin.

    Hip pitch -knee/2 and ankle pitch -knee/2 keep the thigh and shank symmetric and the sole
    flat. The soles' bottoms end ``sink`` m below z = 0 (about the static spring deflection).
    The whole robot is given the linear velocity ``com_velocity`` (m/s, world frame).
    """
    skel = robot.skel
    q = np.zeros(skel.getNumDofs())
    for side in ("left", "right"):
        q[N_BASE + robot.joint_index(f"{side}_hip_pitch")] = -knee / 2
        q[N_BASE + robot.joint_index(f"{side}_knee_pitch")] = knee
        q[N_BASE + robot.joint_index(f"{side}_ankle_pitch")] = -knee / 2
    skel.setPositions(q)
    soles = np.array([robot.points_world(robot.feet[s].body, robot.feet[s].centre_local[None])[0] for s in ("left", "right")])
    mid = soles.mean(axis=0)
    q[3:6] = -mid + np.array([0.0, 0.0, -sink])
    skel.setPositions(q)
    dq = np.zeros(skel.getNumDofs())
    dq[3:6] = com_velocity  # FreeJoint linear velocity (pelvis frame = world frame when upright)
    skel.setVelocities(dq)
