"""The paper's ground contact: unilateral spring-dampers at the four corners of each sole.

Sec. V-A: "the ground contact is modeled as unilateral virtual springs and dampers attached to
each corner of the sole". Normal force per corner f_n = max(0, k d - c v_z) for penetration
d > 0 (ground at z = 0), never pulling. Tangentially, a spring-damper to an anchor point set at
touchdown, limited by Coulomb friction |f_t| <= mu f_n: when the limit is reached the anchor
slides so that the spring stays at the limit (the paper's "slip" of the supporting foot).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from repro.config import ContactCfg


@dataclass
class ContactState:
    """Per-corner result of one evaluation, world frame."""

    points: np.ndarray  # (n_feet*4) x 3 corner positions, m
    forces: np.ndarray  # (n_feet*4) x 3 forces of the ground on the robot, N
    active: np.ndarray  # bool per corner


class CornerSprings:
    """Corner spring-dampers for a list of feet; forces are applied as external forces."""

    def __init__(self, robot, cfg: ContactCfg, ground_z: float = 0.0):
        self.robot, self.cfg, self.ground_z = robot, cfg, ground_z
        self.feet = [robot.feet[s] for s in ("left", "right")]
        n = 4 * len(self.feet)
        self.anchor = np.full((n, 2), np.nan)

    def evaluate(self) -> ContactState:
        c = self.cfg
        P = np.vstack([self.robot.points_world(f.body, f.corners_local) for f in self.feet])
        V = np.vstack([self.robot.points_velocity(f.body, f.corners_local) for f in self.feet])
        depth = self.ground_z - P[:, 2]
        fn = np.where(depth > 0, c.stiffness * depth - c.damping * V[:, 2], 0.0)
        fn = np.maximum(fn, 0.0)
        active = depth > 0
        new = active & np.isnan(self.anchor[:, 0])
        self.anchor[new] = P[new, :2]
        self.anchor[~active] = np.nan
        ft = np.zeros((len(P), 2))
        if active.any():
            a = active
            ft[a] = -c.tangential_stiffness * (P[a, :2] - self.anchor[a]) - c.tangential_damping * V[a, :2]
            norm = np.linalg.norm(ft[a], axis=1)
            limit = c.friction * fn[a]
            slip = norm > limit
            if slip.any():
                idx = np.flatnonzero(a)[slip]
                scale = limit[slip] / norm[slip]
                ft[idx] *= scale[:, None]
                # slide the anchor so the spring alone sits at the friction limit
                self.anchor[idx] = P[idx, :2] + ft[idx] / c.tangential_stiffness
        F = np.column_stack([ft, fn])
        return ContactState(P, F, active)

    def apply(self, state: ContactState) -> None:
        """Add the corner forces to the feet as one force and one moment per foot (world frame)."""
        for k, f in enumerate(self.feet):
            sl = slice(4 * k, 4 * k + 4)
            if not state.active[sl].any():
                continue
            Fk = state.forces[sl]
            o = np.asarray(f.body.getWorldTransform().translation())
            total = Fk.sum(axis=0)
            moment = np.cross(state.points[sl] - o, Fk).sum(axis=0)
            f.body.addExtForce(total, np.zeros(3), False, True)
            f.body.addExtTorque(moment, False)
