"""Symbolic kinematics in CasADi, built from a URDF: r_C(q), the sole corners r_S(q), and J_S.

J_S = d(r_S - r_C)/dq (eq. 12: "the contact Jacobian from CoM to supporting contact points"),
by CasADi's automatic differentiation, with the floating base pose held fixed: the base enters
as a parameter (R_base 3 x 3, p_base 3, world frame), not as a coordinate. World frame
throughout, lengths in m, angles in rad.

Written over any tree URDF with a floating root link (revolute, continuous, prismatic and fixed
joints), so a model II file works without code changes.
"""
from __future__ import annotations

import casadi as ca
import numpy as np

from repro.errors import ModelError
from repro.symbolic.urdf import UrdfModel, parse_urdf

# sole corners in the order of repro.model.robot.Foot: heel-right, heel-left, toe-left, toe-right
CORNER_SIGNS = np.array([[-1, -1], [-1, 1], [1, 1], [1, -1]], dtype=float)


def skew(r) -> np.ndarray:
    return np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])


def axis_rotation(axis: np.ndarray, angle):
    """Rodrigues: R = I + sin(a) K + (1 - cos(a)) K^2 with K = [axis]x (axis a unit vector)."""
    K = ca.DM(skew(axis))
    return ca.DM.eye(3) + ca.sin(angle) * K + (1 - ca.cos(angle)) * (K @ K)


def base_from_free_joint(x6) -> tuple[np.ndarray, np.ndarray]:
    """World pose (R 3 x 3, p 3) of the root link from DART's FreeJoint coordinates.

    x6 = [w (rotation vector, rad), p (m)]: R = exp([w]x), evaluated in numpy (the base is a
    parameter of the symbolic model, so the w = 0 singularity of Rodrigues never meets AD).
    """
    x6 = np.asarray(x6, dtype=float)
    w, p = x6[:3], x6[3:6]
    theta = float(np.linalg.norm(w))
    K = skew(w)
    if theta < 1e-8:
        R = np.eye(3) + K + 0.5 * K @ K
    else:
        R = np.eye(3) + np.sin(theta) / theta * K + (1 - np.cos(theta)) / theta**2 * K @ K
    return R, p.copy()


def sole_corners(model: UrdfModel, link: str) -> np.ndarray:
    """The 4 corners (4 x 3, link frame, m) of the bottom face of a link's first collision box.

    The bottom face is the box's -z face, in its own frame, carried into the link frame by the
    collision origin (xyz and rpy), so a rotated box is handled too.
    """
    if link not in model.links or not model.links[link].boxes:
        raise ModelError(f"{model.path}: link {link!r} has no box collision shape to define the sole")
    box = model.links[link].boxes[0]
    L, W, H = box.size
    local = np.column_stack([CORNER_SIGNS[:, 0] * L / 2, CORNER_SIGNS[:, 1] * W / 2, np.full(4, -H / 2)])
    return local @ box.origin.R.T + box.origin.xyz


class SymbolicKinematics:
    """CoM, contact points and J_S of a URDF model as CasADi functions of (q, R_base, p_base).

    ``joint_order`` fixes the order of q (default: the movable joints in file order); it must
    name every movable joint once. ``contact_links`` are the links whose sole corners are the
    contact points r_S, stacked link by link, 4 corners each (alpha = 4 * len(contact_links)).
    """

    def __init__(self, model: UrdfModel, joint_order=None, contact_links=("left_foot", "right_foot")):
        self.model = model
        self.joint_names = list(joint_order) if joint_order is not None else model.movable_joints
        if sorted(self.joint_names) != sorted(model.movable_joints):
            raise ModelError(f"{model.path}: joint order {self.joint_names} does not match the movable joints "
                             f"{model.movable_joints}")
        self.contact_links = tuple(contact_links)
        self.corners_local = {link: sole_corners(model, link) for link in self.contact_links}
        n = len(self.joint_names)
        q, R_b, p_b = ca.SX.sym("q", n), ca.SX.sym("R_base", 3, 3), ca.SX.sym("p_base", 3)
        index = {name: i for i, name in enumerate(self.joint_names)}
        frames = {model.root: (R_b, p_b)}  # link -> (R, p) in the world
        stack = [model.root]
        while stack:
            parent = stack.pop()
            R_p, p_p = frames[parent]
            for j in model.children[parent]:
                R_j = R_p @ ca.DM(j.origin.R)
                p_j = p_p + R_p @ ca.DM(j.origin.xyz)
                if j.type in ("revolute", "continuous"):
                    frames[j.child] = (R_j @ axis_rotation(j.axis, q[index[j.name]]), p_j)
                elif j.type == "prismatic":
                    frames[j.child] = (R_j, p_j + R_j @ ca.DM(j.axis) * q[index[j.name]])
                else:
                    frames[j.child] = (R_j, p_j)
                stack.append(j.child)
        self.symbols = (q, R_b, p_b)
        self.frames = frames  # link -> (R, p) in the world, CasADi expressions of the symbols
        self.mass = model.mass
        if self.mass <= 0:
            raise ModelError(f"{model.path}: total mass {self.mass} kg must be > 0")
        r_C = sum(link.mass * (frames[name][1] + frames[name][0] @ ca.DM(link.com))
                  for name, link in model.links.items()) / self.mass
        points = []
        for link in self.contact_links:
            R, p = frames[link]
            for c in self.corners_local[link]:
                points.append(p + R @ ca.DM(c))
        r_S = ca.vertcat(*points)  # 3 alpha, world
        rel = r_S - ca.repmat(r_C, len(points), 1)  # r_S - r_C, stacked per point
        args = [q, R_b, p_b]
        self._com = ca.Function("r_C", args, [r_C])
        self._J_C = ca.Function("J_C", args, [ca.jacobian(r_C, q)])
        self._points = ca.Function("r_S", args, [r_S])
        self._rel = ca.Function("r_S_minus_r_C", args, [rel])
        self._J_S = ca.Function("J_S", args, [ca.jacobian(rel, q)])

    @classmethod
    def from_file(cls, path, joint_order=None, contact_links=("left_foot", "right_foot")) -> "SymbolicKinematics":
        return cls(parse_urdf(path), joint_order, contact_links)

    @property
    def n_joints(self) -> int:
        return len(self.joint_names)

    def com(self, q, R_base, p_base) -> np.ndarray:
        """r_C (3, world, m)."""
        return np.asarray(self._com(q, R_base, p_base)).ravel()

    def com_jacobian(self, q, R_base, p_base) -> np.ndarray:
        """d r_C / dq (3 x n), base fixed."""
        return np.asarray(self._J_C(q, R_base, p_base))

    def contact_points(self, q, R_base, p_base) -> np.ndarray:
        """r_S in the world (alpha x 3, m), link by link, 4 corners each."""
        return np.asarray(self._points(q, R_base, p_base)).reshape(-1, 3)

    def relative_points(self, q, R_base, p_base) -> np.ndarray:
        """r_S - r_C stacked (3 alpha, m)."""
        return np.asarray(self._rel(q, R_base, p_base)).ravel()

    def contact_jacobian(self, q, R_base, p_base) -> np.ndarray:
        """J_S = d(r_S - r_C)/dq (3 alpha x n) by automatic differentiation, base fixed."""
        return np.asarray(self._J_S(q, R_base, p_base))
