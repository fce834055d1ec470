"""Reaching with the swing sole and both hands while balancing on one foot: Fig. 4(b), model II.

Sec. III-D: floating points are "for controlling the swinging legs or hands for reaching tasks or
force interaction tasks"; Fig. 4(b) draws one sole in contact (alpha = 4) and the other sole and
both hands floating (beta = 12). The swing sole does what it does in the leg reach of Figs. 9-10
(``repro.scenarios.reach``: CoM over the support sole's centre, height only damped, the sole's 4
corners following 0.2 Hz sinusoids). Each hand is 4 floating points of eq. 14 (so beta = 4 + 2 x 4
= 12 as in Fig. 4(b)): the corners of the rectangle through the hand box's mid-plane (x +-0.04 m,
top and bottom of the 0.15 m box, hand frame), all with the same target offset, so the hand's
position follows its target and its orientation is held by the spread of the points. Their forces
enter the GAF by eq. 15 and the yaw moment by eq. 20, summed over all 12 points with the sole's
(``repro.control.controller``, unchanged).

The hand targets are held at the initial hand positions in double support, move to the start of
their sinusoids while the swing sole lifts, then follow 0.2 Hz sinusoids in x, y, z around a centre
``hand_offset`` from the initial hand (y outward: the hands move mirror-symmetrically).

Differs from the paper: the paper shows no hand-reaching run; the hand points, amplitudes, phases
and offsets are ours (the paper gives none).
"""
from __future__ import annotations

from typing import Literal

import numpy as np

from repro.control.controller import References
from repro.control.swing import FloatingTarget
from repro.metrics import reach_hands_metrics
from repro.plots.reach_hands import figures_reach_hands
from repro.scenarios.base import ScenarioEntry, smoothstep
from repro.scenarios.reach import Reach, ReachScenario
from repro.schema import F

HAND_CENTRE = np.array([0.0, 0.0, -0.075])  # m, hand frame: the centre of the hand's box (model_ii.urdf)
HAND_POINTS = HAND_CENTRE + np.array([[-0.04, 0.0, 0.075], [0.04, 0.0, 0.075], [0.04, 0.0, -0.075], [-0.04, 0.0, -0.075]])
SIDES = (("left", "lhand"), ("right", "rhand"))


class ReachHandsScenario(ReachScenario):
    """Reach with the swing sole and both hands as floating points on one foot, Fig. 4(b) (model II)."""

    type: Literal["reach_hands"] = "reach_hands"
    hand_frequency: float = F(0.2, "Hz, of the hand targets (as the swing sole's, paper: 0.2 Hz)", gt=0, le=2)
    hand_amplitude: list[float] = F([0.10, 0.05, 0.05], "m, x y z amplitudes of each hand's target (y outward)", min_length=3, max_length=3)
    hand_phase: list[float] = F([0.0, 1.5708, 0.0], "rad, x y z phases of the hand targets", min_length=3, max_length=3)
    hand_offset: list[float] = F([0.15, 0.0, 0.15], "m, hand sinusoid centre from each hand's initial position (y outward)", min_length=3, max_length=3)


class ReachHands(Reach):
    figure = "Fig. 4(b)"
    extra_columns = tuple(f"{pre}_{a}{suffix}" for _, pre in SIDES for suffix in ("", "_des") for a in "xyz")

    def start(self) -> None:
        super().start()
        r, p = self.robot, self.params
        self.hands = {}
        for side, pre in SIDES:
            body = r.skel.getBodyNode(f"{side}_hand")
            if body is None:
                from repro.errors import ConfigError
                raise ConfigError(f"scenario.type = reach_hands needs a model with hands (link '{side}_hand'); "
                                  f"{r.path} has none (use model: model_ii)")
            pts = r.points_world(body, HAND_POINTS)
            c0 = r.points_world(body, HAND_CENTRE[None])[0]
            out = 1.0 if side == "left" else -1.0
            sign = np.array([1.0, out, 1.0])
            self.hands[side] = {
                "body": body, "pre": pre, "c0": c0, "offsets": pts - c0, "sign": sign,
                "centre": c0 + sign * np.asarray(p.hand_offset), "target": np.full(3, np.nan),
            }

    def _hand_sinusoid(self, h: dict, t: float):
        p = self.params
        w = 2 * np.pi * p.hand_frequency
        tt = t - self.t_reach
        A, ph = np.asarray(p.hand_amplitude) * h["sign"], np.asarray(p.hand_phase)
        return h["centre"] + A * np.sin(w * tt + ph), A * w * np.cos(w * tt + ph)

    def hand_target(self, side: str, t: float):
        """World target (m) and velocity (m/s) of one hand's centre."""
        h = self.hands[side]
        if t < self.t_lift:
            return h["c0"].copy(), np.zeros(3)
        start, _ = self._hand_sinusoid(h, self.t_reach)
        if t < self.t_reach:
            s, ds = smoothstep(t - self.t_lift, self.params.lift_time)
            return h["c0"] + s * (start - h["c0"]), ds * (start - h["c0"])
        return self._hand_sinusoid(h, t)

    def references(self, t: float, sensed=None, last=None) -> References:
        refs = super().references(t, sensed, last)
        for side, h in self.hands.items():
            c, v = self.hand_target(side, t)
            h["target"] = c
            k = len(h["offsets"])
            refs.floating.append(FloatingTarget(f"{side}_hand", HAND_POINTS, c + h["offsets"], np.tile(v, (k, 1))))
        return refs

    def extra_values(self) -> list[float]:
        vals = []
        for side, h in self.hands.items():
            c = self.robot.points_world(h["body"], HAND_CENTRE[None])[0]
            vals += [*c, *h["target"]]
        return vals


ENTRY = ScenarioEntry(ReachHandsScenario, ReachHands, reach_hands_metrics.scenario_metrics,
                      {"reach_hands": figures_reach_hands})
