"""Loads a humanoid URDF into DART and exposes what the controller needs, in the paper's terms.

The only module besides ``repro.sim`` that calls dartpy. Frames: every vector returned here is in
the world frame (x forward, y left, z up), positions in m, velocities in m/s.
"""
from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from pathlib import Path

import dartpy as dart
import numpy as np

from repro.control.rotations import body_point, body_point_velocity, body_points_into
from repro.errors import ModelError

MODEL_DIR = Path(__file__).parent
MODELS = {"model_i": MODEL_DIR / "model_i.urdf", "model_ii": MODEL_DIR / "model_ii.urdf"}
PAPER_MASSES = {"model_i": 75.0, "model_ii": 75.0}  # kg; model II: the paper gives none, kept at model I's (docs/model_ii.md)
SIDES = ("left", "right")
N_BASE = 6  # FreeJoint coordinates of the root (rotation vector, translation)


def skew(r: np.ndarray) -> np.ndarray:
    """The 3 x 3 matrix [r]x with [r]x v = r x v."""
    return np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])


# [r]x flattened row-major: entries 1, 2, 3, 5, 6, 7 are -r_z, r_y, r_z, -r_x, -r_y, r_x.
_SKEW_AT = np.array([1, 2, 3, 5, 6, 7])
_SKEW_FROM = np.array([2, 1, 2, 0, 1, 0])
_SKEW_SIGN = np.array([-1.0, 1.0, 1.0, -1.0, -1.0, 1.0])
_WORLD = dart.dynamics.Frame.World()
_CROSS_1 = np.array([1, 2, 0])  # a x b = a[1,2,0] * b[2,0,1] - a[2,0,1] * b[1,2,0]
_CROSS_2 = np.array([2, 0, 1])


def cross_rows(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a x b row by row (k x 3, or a single 3-vector against k x 3), the products of np.cross."""
    a, b = np.asarray(a), np.asarray(b)
    return a.take(_CROSS_1, -1) * b.take(_CROSS_2, -1) - a.take(_CROSS_2, -1) * b.take(_CROSS_1, -1)


def cross3(a, b) -> tuple[float, float, float]:
    """a x b of two 3-sequences of floats, on Python floats: the products and differences of ``cross_rows`` and
    np.cross in the same order, the same bits (tests/test_stepping.py)."""
    a0, a1, a2 = a
    b0, b1, b2 = b
    return a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0


@dataclass
class Foot:
    """One sole: its body, its 4 corners and centre (bottom face) in the body frame, m."""

    side: str
    body: object
    corners_local: np.ndarray  # 4 x 3: heel-right, heel-left, toe-left, toe-right (counter-clockwise)
    centre_local: np.ndarray  # 3
    length: float
    width: float


@dataclass
class Robot:
    """A loaded humanoid: the DART skeleton plus index sets the controller layers use."""

    name: str
    path: Path
    skel: object
    mass: float
    joint_names: list[str]  # actuated joints in DOF order (one DOF each)
    feet: dict[str, Foot]
    groups: dict[str, np.ndarray] = field(default_factory=dict)  # joint-index sets (into joint_names)

    @property
    def n_joints(self) -> int:
        return len(self.joint_names)

    def joint_index(self, name: str) -> int:
        return self.joint_names.index(name)

    def sha256(self) -> str:
        return hashlib.sha256(self.path.read_bytes()).hexdigest()

    # --- kinematics used by the controller (world frame) -------------------------------------
    # Hot path (docs/performance.md): each method makes the fewest dartpy calls it can (a body's
    # 4 x 4 world transform is one call) and works on all points at once. The floating-point
    # operations are those of the straightforward per-point versions, in the same order and
    # through the same numpy kernels, so results (and traces) are bit-identical to them;
    # tests/test_fast_kinematics.py checks this.
    def com(self) -> np.ndarray:
        return np.asarray(self.skel.getCOM())

    def com_velocity(self) -> np.ndarray:
        return np.asarray(self.skel.getCOMLinearVelocity())

    def com_jacobian_joints(self) -> np.ndarray:
        """d r_C / d q for the joint coordinates only (base held fixed), 3 x n."""
        return np.asarray(self.skel.getCOMLinearJacobian())[:, N_BASE:]

    def body_jacobian_joints(self, body) -> np.ndarray:
        """World-frame 6 x n Jacobian [angular; linear] of a body's origin, joint columns only."""
        return np.asarray(self.skel.getWorldJacobian(body))[:, N_BASE:]

    def world_transform(self, body) -> np.ndarray:
        """The body's 4 x 4 homogeneous transform in the world frame (m)."""
        return np.asarray(body.getTransform().matrix())  # same values as getWorldTransform(), half the cost

    def points_world(self, body, points_local: np.ndarray, T: np.ndarray | None = None) -> np.ndarray:
        """World positions (k x 3) of points given in a body's frame (k x 3); ``T`` the body's world transform when
        already read this state (``world_transform``).

        numpy's ``points_local @ T[:3, :3].T + T[:3, 3]``, computed by the kernels that give its bits
        (``body_points_into`` for two or more rows, ``body_point`` for one on DART's column-major T; a quarter of the
        time, tests/test_swc.py), or by numpy itself for other layouts."""
        if T is None:
            T = self.world_transform(body)
        n = len(points_local)
        if points_local.dtype == np.float64 and points_local.flags.c_contiguous:
            if n >= 2:
                out = np.empty((n, 3))
                body_points_into(T, points_local, n, out)
                return out
            if n == 1 and T.flags.f_contiguous:
                out = np.empty((1, 3))
                out[0] = body_point(T, points_local[0])
                return out
        return points_local @ T[:3, :3].T + T[:3, 3]

    def points_jacobian(self, body, points_local: np.ndarray, J_body=None) -> np.ndarray:
        """Stacked (3k x n) Jacobian of the given body points relative to the CoM, base fixed.

        J_S = d(r_S - r_C)/dq, the Jacobian of eq. 12 (r_S runs from the CoM, Sec. III-B), built
        from one body Jacobian: J_v(p) = J_v(o) - [p - o]x J_w, for all k points in one product
        of the stacked skew matrices (3k x 3) with J_w (3 x n).
        """
        if J_body is None:
            J_body = self.body_jacobian_joints(body)
        Jw, Jv = J_body[:3], J_body[3:]
        T = self.world_transform(body)
        o = T[:3, 3]
        r = (points_local @ T[:3, :3].T + o) - o  # k x 3, p - o as in points_world
        k = len(r)
        S = np.zeros((k, 9))
        S[:, _SKEW_AT] = r.take(_SKEW_FROM, axis=1) * _SKEW_SIGN  # rows of [r]x, row-major
        Jc = self.com_jacobian_joints()
        SJw = (S.reshape(3 * k, 3) @ Jw).reshape(k, 3, -1)
        return ((Jv - SJw) - Jc).reshape(3 * k, -1)

    def points_velocity(self, body, points_local: np.ndarray) -> np.ndarray:
        """World velocities (k x 3) of body points, m/s: v_o + w x (p - o) (``velocities_at``)."""
        T = self.world_transform(body)
        return np.array(self.velocities_at(body, self.points_world(body, points_local, T), T)).reshape(-1, 3)

    def velocities_at(self, body, p: np.ndarray, T: np.ndarray) -> list:
        """World velocities (k lists of 3 floats, m/s) of a body's points at world positions ``p`` (k x 3, m:
        ``points_world`` on the body's transform ``T``, read this state): v_o + w x (p - o) (``body_point_velocity``),
        the bits of numpy's ``V[3:] + cross_rows(V[:3], p - o)`` (tests/test_stepping.py)."""
        V = self.spatial_velocity(body)
        return [list(body_point_velocity(T, V, row)) for row in p]

    def spatial_velocity(self, body) -> np.ndarray:
        """The body's spatial velocity [w; v_o] (rad/s, m/s) in the world frame, v_o its origin's velocity."""
        return np.asarray(body.getSpatialVelocity(_WORLD, _WORLD))

    def rotation(self, body) -> np.ndarray:
        """World orientation (3 x 3) of a body."""
        return np.asarray(body.getTransform().rotation())

    def angular_velocity(self, body) -> np.ndarray:
        """World-frame angular velocity of a body, rad/s."""
        return np.asarray(body.getAngularVelocity(_WORLD, _WORLD))

    def positions(self) -> np.ndarray:
        return np.asarray(self.skel.getPositions())

    def velocities(self) -> np.ndarray:
        return np.asarray(self.skel.getVelocities())


def _foot_from_body(side: str, body) -> Foot:
    """The sole of a foot body, read from its box collision shape (bottom face)."""
    boxes = [sn for sn in body.getShapeNodes() if isinstance(sn.getShape(), dart.dynamics.BoxShape)]
    if not boxes:
        raise ModelError(f"{body.getName()}: no box collision shape to define the sole")
    sn = boxes[0]
    size = np.asarray(sn.getShape().getSize())
    centre = np.asarray(sn.getRelativeTransform().translation()).copy()
    centre[2] -= size[2] / 2
    L, W = float(size[0]), float(size[1])
    signs = np.array([[-1, -1], [-1, 1], [1, 1], [1, -1]], dtype=float)
    corners = np.column_stack([centre[0] + signs[:, 0] * L / 2, centre[1] + signs[:, 1] * W / 2, np.full(4, centre[2])])
    return Foot(side, body, corners, centre, L, W)


def load_robot(name_or_path: str | Path) -> Robot:
    """Load a model by name (``model_i``) or URDF path; checks the paper's total mass.

    Raises ModelError with the file named when the file is missing, unparsable, lacks a
    required link, or its total mass differs from the paper's by more than 1 g.
    """
    name = str(name_or_path)
    path = MODELS.get(name, Path(name))
    key = name if name in MODELS else path.stem
    if not path.is_file():
        raise ModelError(f"{path}: model file not found (known models: {', '.join(MODELS)})")
    loader = dart.utils.DartLoader()
    opts = loader.getOptions()
    opts.mDefaultRootJointType = dart.utils.DartLoaderRootJointType.FLOATING
    loader.setOptions(opts)
    skel = loader.parseSkeleton(dart.common.Uri("file://" + str(path.resolve())))
    if skel is None:
        raise ModelError(f"{path}: DART could not parse this URDF")
    key = skel.getName() or key  # the <robot name=...> decides which paper model it claims to be
    mass = float(skel.getMass())
    expected = PAPER_MASSES.get(key)
    if expected is not None and abs(mass - expected) > 1e-3:
        raise ModelError(f"{path}: total mass {mass:.4f} kg, the paper's model has {expected} kg")
    feet = {}
    for side in SIDES:
        body = skel.getBodyNode(f"{side}_foot")
        if body is None:
            raise ModelError(f"{path}: link '{side}_foot' is missing")
        feet[side] = _foot_from_body(side, body)
    names = [skel.getDof(i).getName() for i in range(N_BASE, skel.getNumDofs())]
    for i in range(1, skel.getNumJoints()):
        j = skel.getJoint(i)
        j.setLimitEnforcement(True)
    def indices(prefix: str, parts: tuple[str, ...]) -> np.ndarray:
        return np.array([i for i, n in enumerate(names) if n.startswith(prefix) and any(k in n for k in parts)], dtype=int)

    groups = {side: indices(side + "_", ("hip", "knee", "ankle")) for side in SIDES}
    groups["torso"] = np.array([i for i, n in enumerate(names) if n.startswith("torso_")])
    groups["legs"] = np.concatenate([groups["left"], groups["right"]])
    groups["ankles"] = np.array([i for i, n in enumerate(names) if "ankle" in n], dtype=int)  # yaw, pitch, roll of each leg
    for side in SIDES:
        groups[side + "_arm"] = indices(side + "_", ("shoulder", "elbow", "wrist"))
    groups["arms"] = np.concatenate([groups["left_arm"], groups["right_arm"]])
    return Robot(key, path, skel, mass, names, feet, groups)
