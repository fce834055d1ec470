"""Forward kinematics of a DART skeleton, compiled with numba (issue 9): no dartpy call per tick.

From the generalized positions q and velocities dq, ordered and defined as DART's
``skel.getPositions() / getVelocities()``, :func:`kinematics` computes, all in the world frame
(m, rad, m/s, rad/s):

* ``T[b]`` (4 x 4): body b's world transform, DART's ``body.getTransform().matrix()``;
* ``J[b]`` (6 x n): its world Jacobian at its origin, rows [angular; linear],
  ``skel.getWorldJacobian(body)``;
* ``V[b]`` (6): its spatial velocity [w; v of the origin] = J[b] dq,
  ``body.getSpatialVelocity(Frame.World(), Frame.World())``;
* ``com``, ``com_vel`` (3), ``J_com`` (3 x n): ``skel.getCOM()``, ``getCOMLinearVelocity()``,
  ``getCOMLinearJacobian()``.

Joints: RevoluteJoint (one angle about ``getAxis()``, in the joint frame), WeldJoint, and
FreeJoint without joint offsets: q = rotation vector and translation of the body in its parent's
frame, dq = [w; v of the body origin] in the parent's axes (the world's for the pelvis), since
DART 6.20's world Jacobian of that joint is blockdiag(R_parent, R_parent), not a body-frame one
(with offsets it is that times Ad(T_cj); tree_from_skeleton refuses those).
DART is the reference: tests/test_compiled_kinematics.py holds every output to it.
"""
from __future__ import annotations

from typing import NamedTuple

from repro.jit import njit
import numpy as np

from repro.errors import ModelError

WELD, REVOLUTE, FREE = 0, 1, 2  # joint type codes
NDOF = (0, 1, 6)  # number of dofs, by joint type code
_CODE = {"WeldJoint": WELD, "RevoluteJoint": REVOLUTE, "FreeJoint": FREE}


class Tree(NamedTuple):
    """A skeleton's constant data, one row per body (parent before child), in DART's body order."""

    parent: np.ndarray  # (nb,) int64, -1 for a root
    dof: np.ndarray  # (nb,) int64, index of the joint's first dof, -1 if it has none
    jtype: np.ndarray  # (nb,) int64, WELD / REVOLUTE / FREE
    T_pj: np.ndarray  # (nb, 4, 4) parent body -> joint frame
    T_cj_inv: np.ndarray  # (nb, 4, 4) joint frame -> child body (inverse of DART's child -> joint)
    axis: np.ndarray  # (nb, 3) revolute axis in the joint frame (zeros otherwise)
    mass: np.ndarray  # (nb,) kg
    com_local: np.ndarray  # (nb, 3) centre of mass in the body frame, m
    col_ptr: np.ndarray  # (nb + 1,) int64: body b's Jacobian columns are cols[col_ptr[b]:col_ptr[b + 1]]
    cols: np.ndarray  # int64, per body the dofs of its own joint and its ancestors' (the others' columns are 0)


def tree_from_skeleton(skel) -> Tree:
    """Reads a Tree from a dartpy Skeleton; ModelError names the first unsupported joint."""
    nb = skel.getNumBodyNodes()
    parent, dof, jtype = (np.full(nb, -1, np.int64) for _ in range(3))
    T_pj, T_cj_inv = np.zeros((nb, 4, 4)), np.zeros((nb, 4, 4))
    axis, mass, com_local = np.zeros((nb, 3)), np.zeros(nb), np.zeros((nb, 3))
    for b in range(nb):
        body = skel.getBodyNode(b)
        joint = body.getParentJoint()
        if joint.getType() not in _CODE:
            raise ModelError(f"joint {joint.getName()!r} (body {body.getName()!r}) is a "
                             f"{joint.getType()}; compiled kinematics supports {', '.join(_CODE)}")
        jtype[b] = _CODE[joint.getType()]
        up = body.getParentBodyNode()
        if up is not None:
            parent[b] = up.getIndexInSkeleton()
        if NDOF[jtype[b]]:
            dof[b] = joint.getIndexInSkeleton(0)
        T_pj[b] = joint.getTransformFromParentBodyNode().matrix()
        T_cj_inv[b] = np.linalg.inv(joint.getTransformFromChildBodyNode().matrix())
        if jtype[b] == FREE and not (np.array_equal(T_pj[b], np.eye(4)) and
                                     np.array_equal(T_cj_inv[b], np.eye(4))):
            raise ModelError(f"FreeJoint {joint.getName()!r} (body {body.getName()!r}) has joint "
                             "offsets; compiled kinematics supports free joints without them")
        if jtype[b] == REVOLUTE:
            axis[b] = joint.getAxis()
        mass[b], com_local[b] = body.getMass(), body.getLocalCOM()
    col_ptr, cols = ancestor_columns(parent, dof, jtype)
    return Tree(parent, dof, jtype, T_pj, T_cj_inv, axis, mass, com_local, col_ptr, cols)


def ancestor_columns(parent: np.ndarray, dof: np.ndarray, jtype: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per body (parent before child), the dofs that move it: its own joint's and its ancestors', ascending.

    Returns (col_ptr, cols), body b's at ``cols[col_ptr[b]:col_ptr[b + 1]]``. Every other column of its
    Jacobian is 0 (exactly +0.0 through the recursion of ``kinematics``, which therefore leaves them unwritten).
    """
    own = [list(range(d, d + NDOF[t])) if d >= 0 else [] for d, t in zip(dof, jtype)]
    per_body: list[list[int]] = []
    for b, p in enumerate(parent):
        per_body.append(sorted((per_body[p] if p >= 0 else []) + own[b]))
    col_ptr = np.concatenate([[0], np.cumsum([len(c) for c in per_body])]).astype(np.int64)
    cols = np.array([c for cs in per_body for c in cs], dtype=np.int64)
    return col_ptr, cols


def jacobian_bodies(parent: np.ndarray, bodies) -> np.ndarray:
    """(nb,) int64 flags: the given bodies and their ancestors, whose Jacobians ``kinematics`` computes on
    every call (``full`` False computes only these)."""
    flags = np.zeros(len(parent), dtype=np.int64)
    for b in bodies:
        while b >= 0 and not flags[b]:
            flags[b] = 1
            b = parent[b]
    return flags


@njit(error_model="python")
def _rot(A, x0, x1, x2):
    """The rotation part of the transform A applied to x: A[:3, :3] x, as 3 floats."""
    return (A[0, 0] * x0 + A[0, 1] * x1 + A[0, 2] * x2, A[1, 0] * x0 + A[1, 1] * x1 + A[1, 2] * x2,
            A[2, 0] * x0 + A[2, 1] * x1 + A[2, 2] * x2)


@njit(error_model="python")
def _rmul(A, B):
    """A <- A B for rigid 4 x 4 transforms (last rows [0 0 0 1]), in place, row by row."""
    for r in range(3):
        x0, x1, x2, x3 = A[r, 0], A[r, 1], A[r, 2], A[r, 3]
        for c in range(4):
            A[r, c] = x0 * B[0, c] + x1 * B[1, c] + x2 * B[2, c]
        A[r, 3] += x3


@njit(error_model="python")
def _rmul_exp(A, w0, w1, w2, t0, t1, t2):
    """A <- A [exp([w]x) t; 0 1] in place, exp by Rodrigues: I + a [w]x + b [w]x^2 with
    a = sin(th)/th, b = (1 - cos(th))/th^2, th = |w|, and a = 1, b = 1/2 below th = 1e-6
    (the neglected terms are th^3/6 < 2e-19)."""
    th = np.sqrt(w0 * w0 + w1 * w1 + w2 * w2)
    a, b = (1.0, 0.5) if th < 1e-6 else (np.sin(th) / th, (1.0 - np.cos(th)) / (th * th))
    s = th * th
    R00, R11, R22 = 1.0 + b * (w0 * w0 - s), 1.0 + b * (w1 * w1 - s), 1.0 + b * (w2 * w2 - s)
    R01, R10 = b * w0 * w1 - a * w2, b * w0 * w1 + a * w2
    R02, R20 = b * w0 * w2 + a * w1, b * w0 * w2 - a * w1
    R12, R21 = b * w1 * w2 - a * w0, b * w1 * w2 + a * w0
    for r in range(3):
        x0, x1, x2 = A[r, 0], A[r, 1], A[r, 2]
        A[r, 3] += x0 * t0 + x1 * t1 + x2 * t2
        A[r, 0] = x0 * R00 + x1 * R10 + x2 * R20
        A[r, 1] = x0 * R01 + x1 * R11 + x2 * R21
        A[r, 2] = x0 * R02 + x1 * R12 + x2 * R22


@njit(error_model="python")
def _own_column(T, p, jt, k, c, a0, a1, a2, o0, o1, o2):
    """Row k of the c-th own column of a joint (jt REVOLUTE: [a; a x o], c = 0; FREE: [R_p e_c; 0] for c < 3,
    [0; R_p e_(c-3)] after, R_p = T[p]'s rotation, I for a root p < 0)."""
    if jt == REVOLUTE:
        if k == 0:
            return a0
        if k == 1:
            return a1
        if k == 2:
            return a2
        if k == 3:
            return a1 * o2 - a2 * o1
        if k == 4:
            return a2 * o0 - a0 * o2
        return a0 * o1 - a1 * o0
    if (k < 3) != (c < 3):
        return 0.0
    i, r = c % 3, k % 3
    return (1.0 if r == i else 0.0) if p < 0 else T[p, r, i]


@njit(error_model="python")
def kinematics(parent, dof, jtype, T_pj, T_cj_inv, axis, mass, com_local, col_ptr, cols, q, dq, T, J, V, com,
               com_vel, J_com, jac, full):
    """Fills T (nb,4,4), V (nb,6) and J (nb,6,n) from q, dq (n); with ``full`` also com (3), com_vel (3), J_com (3,n).

    J[b] is computed for the bodies flagged in ``jac`` (an ancestor-closed set, ``jacobian_bodies``), every
    body's with ``full``; of each, only the columns ``cols[col_ptr[b]:col_ptr[b + 1]]`` (``ancestor_columns``)
    are written: the others are 0 and must be so in the J and J_com passed in (zeroed buffers).

    Body b, parent p (T_p = I, R_p = I, V_p = 0, J_p = 0 for a root): T_b = T_p T_pj X(q) T_cj_inv
    with X = Rot(axis, q_i) (revolute), [exp([q_0:3]x) q_3:6; 0 1] (free), I (weld). With
    s = p_b - p_p, J_b = J_p with (linear += angular x s), then its own columns: revolute
    [a; a x (p_b - p_j)], a = R_j axis, j the joint frame T_p T_pj; free [R_p e_k; 0], [0; R_p e_k].
    V_b = V_p with (v += w x s) plus the own columns times dq. CoM: r_b = R_b c_b,
    com = sum m_b (p_b + r_b) / M, com_vel = sum m_b (v_b + w_b x r_b) / M,
    J_com = sum m_b (J_lin + J_ang x r_b) / M.
    """
    nb, n = parent.shape[0], q.shape[0]
    M = 0.0
    if full:
        for k in range(3):
            com[k] = com_vel[k] = 0.0
            for c in range(n):
                J_com[k, c] = 0.0
    for b in range(nb):
        p, d, jt = parent[b], dof[b], jtype[b]
        own = NDOF[jt]
        with_J = full or jac[b] != 0
        Tb = T[b]
        for r in range(4):
            for c in range(4):
                Tb[r, c] = T_pj[b, r, c] if p < 0 else T[p, r, c]
        if p >= 0:
            _rmul(Tb, T_pj[b])
        a0, a1, a2 = _rot(Tb, axis[b, 0], axis[b, 1], axis[b, 2])
        j0, j1, j2 = Tb[0, 3], Tb[1, 3], Tb[2, 3]
        if jt == REVOLUTE:
            _rmul_exp(Tb, q[d] * axis[b, 0], q[d] * axis[b, 1], q[d] * axis[b, 2], 0.0, 0.0, 0.0)
        elif jt == FREE:
            _rmul_exp(Tb, q[d], q[d + 1], q[d + 2], q[d + 3], q[d + 4], q[d + 5])
        _rmul(Tb, T_cj_inv[b])
        if p < 0:
            for k in range(6):
                V[b, k] = 0.0
        else:
            s0, s1, s2 = Tb[0, 3] - T[p, 0, 3], Tb[1, 3] - T[p, 1, 3], Tb[2, 3] - T[p, 2, 3]
            if with_J:
                for i in range(col_ptr[b], col_ptr[b + 1]):
                    c = cols[i]
                    if d <= c < d + own:
                        continue
                    w0, w1, w2 = J[p, 0, c], J[p, 1, c], J[p, 2, c]
                    J[b, 0, c], J[b, 1, c], J[b, 2, c] = w0, w1, w2
                    J[b, 3, c] = J[p, 3, c] + w1 * s2 - w2 * s1
                    J[b, 4, c] = J[p, 4, c] + w2 * s0 - w0 * s2
                    J[b, 5, c] = J[p, 5, c] + w0 * s1 - w1 * s0
            w0, w1, w2 = V[p, 0], V[p, 1], V[p, 2]
            V[b, 0], V[b, 1], V[b, 2] = w0, w1, w2
            V[b, 3] = V[p, 3] + w1 * s2 - w2 * s1
            V[b, 4] = V[p, 4] + w2 * s0 - w0 * s2
            V[b, 5] = V[p, 5] + w0 * s1 - w1 * s0
        o0, o1, o2 = Tb[0, 3] - j0, Tb[1, 3] - j1, Tb[2, 3] - j2
        for c in range(own):
            for k in range(6):
                x = _own_column(T, p, jt, k, c, a0, a1, a2, o0, o1, o2)
                if with_J:
                    J[b, k, d + c] = x
                V[b, k] += x * dq[d + c]
        if not full:
            continue
        m = mass[b]
        M += m
        r0, r1, r2 = _rot(Tb, com_local[b, 0], com_local[b, 1], com_local[b, 2])
        com[0] += m * (Tb[0, 3] + r0)
        com[1] += m * (Tb[1, 3] + r1)
        com[2] += m * (Tb[2, 3] + r2)
        com_vel[0] += m * (V[b, 3] + V[b, 1] * r2 - V[b, 2] * r1)
        com_vel[1] += m * (V[b, 4] + V[b, 2] * r0 - V[b, 0] * r2)
        com_vel[2] += m * (V[b, 5] + V[b, 0] * r1 - V[b, 1] * r0)
        for i in range(col_ptr[b], col_ptr[b + 1]):
            c = cols[i]
            J_com[0, c] += m * (J[b, 3, c] + J[b, 1, c] * r2 - J[b, 2, c] * r1)
            J_com[1, c] += m * (J[b, 4, c] + J[b, 2, c] * r0 - J[b, 0, c] * r2)
            J_com[2, c] += m * (J[b, 5, c] + J[b, 0, c] * r1 - J[b, 1, c] * r0)
    if full:
        for k in range(3):
            com[k] /= M
            com_vel[k] /= M
            for c in range(n):
                J_com[k, c] /= M


class Kinematics:
    """The output buffers of :func:`kinematics` for one Tree; ``update(q, dq)`` refills them."""

    def __init__(self, tree: Tree):
        nb = tree.parent.shape[0]
        n_dofs = max(d + NDOF[t] for d, t in zip(tree.dof, tree.jtype))
        self.tree = tree
        self.T, self.J, self.V = np.zeros((nb, 4, 4)), np.zeros((nb, 6, n_dofs)), np.zeros((nb, 6))
        self.com, self.com_vel, self.J_com = np.zeros(3), np.zeros(3), np.zeros((3, n_dofs))
        self._all = np.ones(nb, dtype=np.int64)

    def update(self, q: np.ndarray, dq: np.ndarray) -> None:
        """Recomputes every buffer from q, dq (float64, length n_dofs)."""
        kinematics(*self.tree, q, dq, self.T, self.J, self.V, self.com, self.com_vel, self.J_com, self._all, True)
