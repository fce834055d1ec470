"""World positions of a robot's bodies for a logged configuration (forward kinematics only).

A trace row (shared/CONTRACT.md) holds the root pose ``base_x, base_y, base_z, base_qw, base_qx,
base_qy, base_qz`` and one ``q_<joint>`` column per actuated joint. This module turns those into
DART generalized coordinates, sets them on the skeleton, and reads back world-frame positions
(x forward, y left, z up, m). It is the only dartpy the plotting layer needs, kept here because
only ``repro.model`` and ``repro.sim`` may import dartpy.
"""
from __future__ import annotations

from typing import Mapping

import numpy as np

from repro.errors import ModelError
from repro.model.robot import SIDES, Robot


def rotation_vector_from_quaternion(quat) -> np.ndarray:
    """Rotation vector (axis times angle, rad) of a unit quaternion (w, x, y, z).

    w >= 0 is enforced first (q and -q are the same rotation), so the angle lies in [0, pi].
    """
    w, x, y, z = np.asarray(quat, dtype=float) / np.linalg.norm(quat)
    v = np.array([x, y, z])
    if w < 0.0:
        w, v = -w, -v
    s = np.linalg.norm(v)
    if s < 1e-12:
        return 2.0 * v  # first order: angle = 2 |v|
    return v * (2.0 * np.arctan2(s, w) / s)


def free_joint_positions(base_pose) -> np.ndarray:
    """The six FreeJoint coordinates of a root pose (x, y, z, qw, qx, qy, qz).

    DART's FreeJoint stores a rotation vector in coordinates 0:3 and the translation in 3:6 (see
    DART_NOTES.md); with the root link's joint frames at its origin (as the URDF loader builds
    them) these reproduce the pelvis's world transform.
    """
    pose = np.asarray(base_pose, dtype=float)
    return np.concatenate([rotation_vector_from_quaternion(pose[3:7]), pose[0:3]])


def set_configuration(robot: Robot, base_pose, q) -> None:
    """Put the skeleton in the configuration (base_pose, q); velocities are left untouched.

    ``base_pose``: (x, y, z, qw, qx, qy, qz) of the root link, m and unit quaternion.
    ``q``: joint angles in rad, either an array in ``robot.joint_names`` order or a mapping from
    joint name to angle (every actuated joint must be present).
    """
    if isinstance(q, Mapping):
        missing = [n for n in robot.joint_names if n not in q]
        if missing:
            raise ModelError(f"{robot.path}: no angle given for joints {missing[:4]}")
        q = [q[n] for n in robot.joint_names]
    q = np.asarray(q, dtype=float)
    if q.shape != (robot.n_joints,):
        raise ModelError(f"{robot.path}: {q.shape[0]} joint angles given, the model has {robot.n_joints}")
    robot.skel.setPositions(np.concatenate([free_joint_positions(base_pose), q]))


def _tip_local(body) -> np.ndarray | None:
    """End point (body frame, m) of a leaf body's stick: twice its local centre of mass.

    A leaf link (the HAT, a hand) has no child joint to end its segment at; reflecting the joint
    through the link's CoM gives a length that scales with the link (0.6 m for model I's HAT).
    """
    c = np.asarray(body.getLocalCOM())
    return 2.0 * c if np.linalg.norm(c) > 1e-6 else None


TIP_BODIES = ("hat",)  # bodies whose stick ends at their tip even with children (model II's arms hang from the HAT)


def _has_tip(body) -> bool:
    """Whether a body's stick runs to a tip: leaf bodies other than the feet, and TIP_BODIES."""
    name = body.getName()
    return (body.getNumChildBodyNodes() == 0 and not name.endswith("_foot")) or name in TIP_BODIES


def body_positions(robot: Robot, base_pose, q) -> dict[str, np.ndarray]:
    """World positions (m) of every body origin and of the points a stick figure draws.

    Keys:
      ``<body name>``          origin of each body (the joint it hangs from), shape (3,)
      ``<body name>_tip``      end of a leaf body other than the feet (see ``_tip_local``), (3,)
      ``<side>_sole``          sole centre (bottom face), (3,) -- the trace's ``lfoot_*``/``rfoot_*``
      ``<side>_sole_corners``  the 4 sole corners, heel-right, heel-left, toe-left, toe-right, (4, 3)
      ``com``                  whole-body centre of mass, (3,)
    """
    set_configuration(robot, base_pose, q)
    skel = robot.skel
    out: dict[str, np.ndarray] = {}
    for i in range(skel.getNumBodyNodes()):
        body = skel.getBodyNode(i)
        name = body.getName()
        T = body.getWorldTransform()
        out[name] = np.asarray(T.translation()).copy()
        if _has_tip(body):
            tip = _tip_local(body)
            if tip is not None:
                out[name + "_tip"] = robot.points_world(body, tip[None])[0]
    for side in SIDES:
        foot = robot.feet[side]
        out[f"{side}_sole"] = robot.points_world(foot.body, foot.centre_local[None])[0]
        out[f"{side}_sole_corners"] = robot.points_world(foot.body, foot.corners_local)
    out["com"] = robot.com()
    return out


def skeleton_segments(robot: Robot) -> list[tuple[str, str]]:
    """The (parent, child) body-name pairs of the kinematic tree, plus (leaf, leaf_tip) pairs.

    Segments of zero length (the massless links between the axes of a multi-axis joint) are kept;
    a renderer draws them as points. Keys match ``body_positions``.
    """
    skel = robot.skel
    pairs = []
    for i in range(skel.getNumBodyNodes()):
        body = skel.getBodyNode(i)
        parent = body.getParentBodyNode()
        if parent is not None:
            pairs.append((parent.getName(), body.getName()))
        if _has_tip(body) and _tip_local(body) is not None:
            pairs.append((body.getName(), body.getName() + "_tip"))
    return pairs


__all__ = ["body_positions", "free_joint_positions", "rotation_vector_from_quaternion",
           "set_configuration", "skeleton_segments"]
