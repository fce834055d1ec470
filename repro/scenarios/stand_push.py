"""Standing still and one push on the pelvis: the test bed of the distribution study (docs/qp.md).

Not a paper figure; it isolates the balancing of Sec. III-B (the GAF of eq. 23 with gravity
compensation, eq. 13, distributed by eqs. 10-11 or by the QP of ``repro.control.qp``) from the
gaits of Figs. 11-12, with the push of Fig. 11 (a force on the base link for 0.1 s).

CoM reference: the initial CoM, held (x, y and z controlled); torso upright. With
``support: left`` or ``right`` the robot first stands on that foot: the horizontal CoM reference
moves over the support sole's centre during ``shift_time``, then the other sole becomes floating
points (eq. 14, its four corners) whose target rises by ``lift_height`` during ``lift_time`` and
is held. The push, a constant horizontal world-frame force of ``push_force`` N pointing at
``push_direction`` degrees from +x towards +y (the keys of the walking push study), acts on the
pelvis during [push_start, push_start + push_duration).
"""
from __future__ import annotations

from typing import Literal

import numpy as np

from repro.control.controller import References
from repro.control.swing import FloatingTarget
from repro.metrics import stand_push_metrics
from repro.scenarios.base import Scenario, ScenarioEntry, smoothstep
from repro.schema import F, Section


class StandPushScenario(Section):
    """Standing still (both feet, or one after a shift and lift) and one push on the pelvis."""

    type: Literal["stand_push"] = "stand_push"
    support: Literal["both", "left", "right"] = F("both", "feet that stand")
    push_force: float = F(100.0, "N, magnitude of the horizontal push on the pelvis", ge=0)
    push_direction: float = F(0.0, "deg, direction the push points in the ground plane (0: +x forward, 90: +y left)")
    push_start: float = F(1.0, "s, time the push begins", ge=0)
    push_duration: float = F(0.1, "s, how long the push lasts", ge=0)
    shift_time: float = F(1.5, "s, one foot: CoM moved over the support sole", gt=0)
    path: Literal["quintic", "linear"] = F("quintic", "swing path: quintic from the sole's state to rest at landing, or SWC's constant-speed target with a triangular clearance")
    landing_phase: float = F(0.85, "1, with path: linear, the fraction of the step at which the target reaches the landing point", gt=0.3, le=1)
    lift_time: float = F(0.5, "s, one foot: the other sole rises", gt=0)
    lift_height: float = F(0.05, "m, one foot: the other sole's height above its start", ge=0)


class StandPush(Scenario):
    figure = "push recovery standing (Fig. 11's push, no gait)"

    def start(self) -> None:
        super().start()
        p, r = self.params, self.robot
        self.stance = None if p.support == "both" else p.support
        self._target = np.full(3, np.nan)
        if self.stance is None:
            return
        self.swing = "right" if self.stance == "left" else "left"
        st, sw = r.feet[self.stance], r.feet[self.swing]
        self.stance_centre = r.points_world(st.body, st.centre_local[None])[0]
        self.swing_points0 = r.points_world(sw.body, sw.corners_local)
        self.swing_centre0 = r.points_world(sw.body, sw.centre_local[None])[0]

    def references(self, t: float, sensed=None, last=None) -> References:
        if self.stance is None:
            return References(com=self.com0.copy(), com_velocity=np.zeros(3))
        p = self.params
        s, ds = smoothstep(t, p.shift_time)
        com = self.com0.copy()
        com[:2] += s * (self.stance_centre[:2] - self.com0[:2])
        vcom = np.zeros(3)
        vcom[:2] = ds * (self.stance_centre[:2] - self.com0[:2])
        if t < p.shift_time:
            self._target = np.full(3, np.nan)
            return References(com=com, com_velocity=vcom)
        h, dh = smoothstep(t - p.shift_time, p.lift_time)
        up = np.array([0.0, 0.0, p.lift_height])
        self._target = self.swing_centre0 + h * up
        ft = FloatingTarget(f"{self.swing}_foot", self.robot.feet[self.swing].corners_local,
                            self.swing_points0 + h * up, np.tile(dh * up, (4, 1)))
        return References(com=com, com_velocity=vcom, support=(self.stance,), floating=[ft])

    def push(self, t: float) -> np.ndarray:
        p = self.params
        if p.push_start <= t < p.push_start + p.push_duration:
            a = np.radians(p.push_direction)
            return p.push_force * np.array([np.cos(a), np.sin(a), 0.0])
        return np.zeros(3)

    def swing_target(self) -> np.ndarray:
        return self._target


ENTRY = ScenarioEntry(StandPushScenario, StandPush, stand_push_metrics.scenario_metrics, {})
