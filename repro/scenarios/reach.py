"""Continuous reaching with one leg while balancing on the other (Figs. 9-10, Sec. V-B).

Phases: (1) double support while the CoM reference moves over the support sole's centre;
(2) the support is the one foot, the other becomes floating points (eq. 14) whose target rises to
the start of the sinusoid; (3) the swing sole's target follows 0.2 Hz sinusoids in x, y, z.
"The CoM height z_C is not controlled but largely damped with the same derivative gain K_DC";
"the horizontal position of CoM x_C, y_C is regulated to the center of the foot". The sole is
kept flat by using its four corners as floating points (Fig. 4(b)), all with the same target
offset; the base heading by eq. 19, the swing foot's yaw moment by eq. 20 (config switches).
"""
from __future__ import annotations

from typing import Literal

import numpy as np

from repro.control.controller import References
from repro.control.swing import FloatingTarget
from repro.metrics import reach_metrics
from repro.plots.reach import figures_reach
from repro.scenarios.base import Scenario, ScenarioEntry, smoothstep
from repro.schema import F, Section


class ReachScenario(Section):
    """Continuous reaching with one leg, balancing on the other, Figs. 9-10."""

    type: Literal["reach"] = "reach"
    support: Literal["left", "right"] = F("left", "the supporting foot")
    shift_time: float = F(1.5, "s, CoM moved over the support sole in double support", gt=0)
    path: Literal["quintic", "linear"] = F("quintic", "swing path: quintic from the sole's state to rest at landing, or SWC's constant-speed target with a triangular clearance")
    landing_phase: float = F(0.85, "1, with path: linear, the fraction of the step at which the target reaches the landing point", gt=0.3, le=1)
    lift_time: float = F(0.5, "s, the swing sole rises to the start of the sinusoid", gt=0)
    frequency: float = F(0.2, "Hz, of the swing-foot targets (paper: 0.2 Hz)", gt=0, le=2)
    amplitude: list[float] = F([0.10, 0.05, 0.04], "m, x y z amplitudes of the swing-sole target", min_length=3, max_length=3)
    phase: list[float] = F([0.0, 1.5708, 0.0], "rad, x y z phases", min_length=3, max_length=3)
    offset: list[float] = F([0.0, 0.04, 0.10], "m, sinusoid centre from the initial swing sole (y outward)", min_length=3, max_length=3)


class Reach(Scenario):
    figure = "Figs. 9-10"

    def start(self) -> None:
        super().start()
        p = self.params
        self.stance = p.support
        self.swing = "right" if p.support == "left" else "left"
        r = self.robot
        st, sw = r.feet[self.stance], r.feet[self.swing]
        self.stance_centre = r.points_world(st.body, st.centre_local[None])[0]
        self.swing_centre0 = r.points_world(sw.body, sw.centre_local[None])[0]
        out = np.sign(self.swing_centre0[1] - self.stance_centre[1])  # +1 when the swing foot is on the left
        self.centre = self.swing_centre0 + np.array([p.offset[0], out * p.offset[1], p.offset[2]])
        self.sign = np.array([1.0, out, 1.0])
        if self.cfg.controller.swing.points == "corners":
            self.local = sw.corners_local
        else:
            self.local = sw.centre_local[None]
        self.local_offsets = self.local - sw.centre_local  # sole-frame offsets of the points from the centre
        self.t_lift = p.shift_time
        self.t_reach = p.shift_time + p.lift_time
        self._target = np.full(3, np.nan)

    def _sinusoid(self, t: float):
        p = self.params
        w = 2 * np.pi * p.frequency
        tt = t - self.t_reach
        A, ph = np.asarray(p.amplitude) * self.sign, np.asarray(p.phase)
        return self.centre + A * np.sin(w * tt + ph), A * w * np.cos(w * tt + ph)

    def swing_centre_target(self, t: float):
        """World target (m) and velocity (m/s) of the swing sole's centre."""
        if t < self.t_lift:
            return self.swing_centre0.copy(), np.zeros(3)
        start, _ = self._sinusoid(self.t_reach)
        if t < self.t_reach:
            s, ds = smoothstep(t - self.t_lift, self.params.lift_time)
            return self.swing_centre0 + s * (start - self.swing_centre0), ds * (start - self.swing_centre0)
        return self._sinusoid(t)

    def references(self, t: float, sensed=None, last=None) -> References:
        s, ds = smoothstep(t, self.params.shift_time)
        com = self.com0 + s * (self.stance_centre - self.com0)
        vcom = ds * (self.stance_centre - self.com0)
        com[2], vcom[2] = np.nan, 0.0  # height not controlled, only damped by K_DC
        if t < self.t_lift:
            self._target = np.full(3, np.nan)
            return References(com=com, com_velocity=vcom)
        c, v = self.swing_centre_target(t)
        self._target = c
        ft = FloatingTarget(f"{self.swing}_foot", self.local, c + self.local_offsets, np.tile(v, (len(self.local), 1)))
        return References(com=com, com_velocity=vcom, support=(self.stance,), floating=[ft])

    def swing_target(self) -> np.ndarray:
        return self._target


ENTRY = ScenarioEntry(ReachScenario, Reach, reach_metrics.scenario_metrics, {"reach": figures_reach})
