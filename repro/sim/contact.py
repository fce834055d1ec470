"""The paper's ground contact: unilateral spring-dampers at the four corners of each sole.

Sec. V-A: "the ground contact is modeled as unilateral virtual springs and dampers attached to
each corner of the sole". Normal force per corner f_n = max(0, k d - c v_z) for penetration
d > 0 (ground at z = 0), never pulling. Tangentially, a spring-damper to an anchor point set at
touchdown, limited by Coulomb friction |f_t| <= mu f_n: when the limit is reached the anchor
slides so that the spring stays at the limit (the paper's "slip" of the supporting foot).
"""
from __future__ import annotations

from dataclasses import dataclass

import dartpy as dart
import numpy as np

from repro.schema import ContactCfg
from repro.model.robot import cross_rows
from repro.sim.ground import GROUND_Z

_WORLD = dart.dynamics.Frame.World()


@dataclass
class ContactState:
    """Per-corner result of one evaluation, world frame."""

    points: np.ndarray  # (n_feet*4) x 3 corner positions, m
    forces: np.ndarray  # (n_feet*4) x 3 forces of the ground on the robot, N
    active: np.ndarray  # bool per corner
    origins: np.ndarray | None = None  # n_feet x 3 foot body origins at evaluation, m (None: ask DART)
    velocities: np.ndarray | None = None  # (n_feet*4) x 3 corner velocities at evaluation, m/s (None: not known)


class CornerSprings:
    """Corner spring-dampers for a list of feet; forces are applied as external forces.

    Hot path, once per physics step (docs/performance.md): per foot one world transform and one
    spatial velocity from DART, numpy on the (n_feet*4) x 3 corner arrays, and one force plus
    one moment per foot. The arithmetic is that of the per-corner formulas of the module
    docstring, element by element and in the same order, so the results are bit-identical to a
    per-corner implementation (tests/test_fast_kinematics.py).
    """

    def __init__(self, robot, cfg: ContactCfg, ground_z: float = GROUND_Z):
        self.robot, self.cfg, self.ground_z = robot, cfg, ground_z
        self.feet = [robot.feet[s] for s in ("left", "right")]
        n = 4 * len(self.feet)
        # Spring rest points per corner, world frame: the tangential anchor (x, y; NaN when the
        # corner is in the air) and the ground height z. ``anchor`` is a view of its x, y.
        self._rest = np.column_stack([np.full((n, 2), np.nan), np.full(n, float(ground_z))])
        self.anchor = self._rest[:, :2]
        # f = -K (p - rest) - C v per corner, K = diag(k_t, k_t, k), C = diag(c_t, c_t, c):
        # the normal row is k d - c v_z with d = ground_z - p_z (the same floating-point result).
        self._minus_K = -np.array([cfg.tangential_stiffness, cfg.tangential_stiffness, cfg.stiffness])
        self._C = np.array([cfg.tangential_damping, cfg.tangential_damping, cfg.damping])
        self._zero3 = np.zeros(3)  # offset of the applied force: the body origin
        self._bodies = [f.body for f in self.feet]
        self._corners_local = np.array([f.corners_local for f in self.feet])  # n_feet x 4 x 3, m

    def _corners(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """World positions and velocities of all corners ((n_feet*4) x 3, m and m/s) and origins.

        p = R c + o and v = v_o + w x (p - o), the operations of ``Robot.points_world`` and
        ``Robot.points_velocity``, for all feet at once: one transform and one spatial velocity
        (world frame, [w; v_o]) per foot from DART.
        """
        T = np.array([b.getTransform().matrix() for b in self._bodies])  # n_feet x 4 x 4
        O = T[:, :3, 3]
        o = O[:, None]
        P = self._corners_local @ T[:, :3, :3].transpose(0, 2, 1) + o
        V6 = np.array([b.getSpatialVelocity(_WORLD, _WORLD) for b in self._bodies])[:, None]
        V = V6[..., 3:] + cross_rows(V6[..., :3], P - o)
        return P.reshape(-1, 3), V.reshape(-1, 3), O

    def corner_velocities(self) -> np.ndarray:
        """Velocities of all corners now ((n_feet*4) x 3, m/s, world), as ``evaluate`` records them."""
        return self._corners()[1]

    def evaluate(self) -> ContactState:
        """Corner forces of the ground on the robot for the current state (module docstring)."""
        c = self.cfg
        P, V, O = self._corners()
        active = P[:, 2] < self.ground_z  # penetration d = ground_z - p_z > 0
        act = active.tolist()
        anchor = self.anchor
        new = active & np.isnan(anchor[:, 0])
        if any(new.tolist()):
            anchor[new] = P[new, :2]
        if not all(act):
            anchor[~active] = np.nan
        # rows of corners in the air are NaN here (their anchor is NaN); they are zeroed below
        F = self._minus_K * (P - self._rest) - self._C * V  # [f_t (spring to anchor), k d - c v_z]
        fn = np.maximum(F[:, 2], 0.0, out=F[:, 2])  # unilateral: never pulling (in the air: zeroed below)
        if any(act):
            ft = F[:, :2]
            norm = np.sqrt(np.add.reduce(ft * ft, axis=1))  # np.linalg.norm(ft, axis=1)
            limit = c.friction * fn
            slip = norm > limit  # False in the air (NaN)
            if any(slip.tolist()):
                # scale slipping corners to the friction limit (the others by exactly 1) and slide
                # their anchors so that the spring alone sits at the limit
                ft *= np.where(slip, limit / np.where(slip, norm, 1.0), 1.0)[:, None]
                anchor[:] = np.where(slip[:, None], P[:, :2] + ft / c.tangential_stiffness, anchor)
        if not all(act):
            F[~active] = 0.0
        return ContactState(P, F, active, O, V)

    def apply(self, state: ContactState) -> None:
        """Add the corner forces to the feet as one force and one moment per foot (world frame).

        Per foot: F = sum_i f_i at the body origin o and M = sum_i (p_i - o) x f_i, o the origin
        when the state was evaluated (the current one if the state does not record it).
        """
        n = len(self.feet)
        act = state.active.tolist()
        touching = [k for k in range(n) if any(act[4 * k:4 * k + 4])]
        if not touching:
            return
        O = state.origins
        if O is None:
            O = np.array([self.robot.world_transform(b)[:3, 3] for b in self._bodies])
        F = state.forces.reshape(n, 4, 3)
        total = F.sum(axis=1)
        moment = cross_rows(state.points.reshape(n, 4, 3) - O[:, None], F).sum(axis=1)
        for k in touching:
            body = self._bodies[k]
            body.addExtForce(total[k], self._zero3, False, True)
            body.addExtTorque(moment[k], False)
