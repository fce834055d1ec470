"""Symmetric walking (Sec. IV, V-C): externally driven (Fig. 11) and speed-controlled (Fig. 12).

The balancing layer is off horizontally (f_xu = f_yu = 0) unless ``speed`` is set, in which case
eq. 23 acts on the forward CoM velocity only (x position not controlled, y left free so the
lateral oscillation of the gait is not damped). The CoM height is held constant. The swing sole
follows eq. 22 (``repro.control.swc``) through its four corners as floating points (eq. 14),
flat and with zero yaw; the base heading by eq. 19, the swing yaw moment by eq. 20.
Start: both soles on the ground, ``initial.com_velocity`` given to the whole robot, the support
on ``first_stance``.
"""
from __future__ import annotations

import numpy as np

from repro.control.controller import References
from repro.control.support import convex_hull, project_to_polygon
from repro.control.swc import SupportExchange, mirror_target
from repro.control.swing import FloatingTarget
from repro.scenarios.base import Scenario


class Walking(Scenario):
    figure = "Figs. 11-12"
    extra_columns = ("stance", "touchdowns", "d_xy")

    def start(self) -> None:
        super().start()
        p = self.params
        self.exchange = SupportExchange(p.first_stance, p.stride, p.min_swing_time)
        self._target = np.full(3, np.nan)
        self.d_xy = np.nan
        self.last_zmp = None

    def _stance_zmp(self, r_C: np.ndarray, last_zmp) -> np.ndarray:
        """r_P for the mirror: the truncated ZMP of the last tick, or the stance sole's centre."""
        foot = self.robot.feet[self.exchange.stance]
        if self.params.mirror == "sole":
            return self.robot.points_world(foot.body, foot.centre_local[None])[0][:2]
        hull = convex_hull(self.robot.points_world(foot.body, foot.corners_local))
        if last_zmp is not None:
            return project_to_polygon(last_zmp, hull)  # after an exchange: onto the new sole
        return project_to_polygon(r_C[:2], hull)

    def _target_of(self, swing: str, r_C, v_C, r_P):
        p = self.params
        if p.distance == "target":
            return mirror_target(r_C, v_C, r_P, p.stride, p.clearance)
        foot = self.robot.feet[swing]
        c = foot.centre_local[None]
        return mirror_target(r_C, v_C, r_P, p.stride, p.clearance,
                             self.robot.points_world(foot.body, c)[0], self.robot.points_velocity(foot.body, c)[0])

    def references(self, t: float, sensed=None, last=None) -> References:
        p = self.params
        r, ex = self.robot, self.exchange
        r_C, v_C = r.com(), r.com_velocity()
        last_zmp = None if last is None else last.zmp_balance
        r_P = self._stance_zmp(r_C, last_zmp)
        target, vel, d = self._target_of(ex.swing, r_C, v_C, r_P)
        if ex.update(t, d, bool(sensed and sensed[ex.swing])):
            r_P = self._stance_zmp(r_C, None)
            target, vel, d = self._target_of(ex.swing, r_C, v_C, r_P)
        self.d_xy = d
        self._target = target
        sw = r.feet[ex.swing]
        local = sw.corners_local if self.cfg.controller.swing.points == "corners" else sw.centre_local[None]
        offsets = local - sw.centre_local
        ft = FloatingTarget(f"{ex.swing}_foot", local, target + offsets, np.tile(vel, (len(local), 1)), flat=True)
        com = np.array([np.nan, np.nan, p.com_height])
        vdes = np.array([np.nan if p.speed is None else p.speed, np.nan, 0.0])
        return References(com=com, com_velocity=vdes, support=(ex.stance,), floating=[ft])

    def push(self, t: float) -> np.ndarray:
        f = np.zeros(3)
        for push in self.params.pushes:
            if push.start <= t < push.start + push.duration:
                f += np.asarray(push.force)
        return f

    def swing_target(self) -> np.ndarray:
        return self._target

    def extra_values(self) -> list[float]:
        return [0.0 if self.exchange.stance == "left" else 1.0, float(self.exchange.touchdowns), self.d_xy]
