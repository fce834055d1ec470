"""Balanced squat with torso swinging (Figs. 6-7, Sec. V-B).

"We use x_C = y_C = 0 and give some reference trajectory for z_C in (23)"; the CoM height and
the torso pitch follow sinusoids (amplitudes and frequencies: the paper does not state them; the
config does), both feet support, no feed-forward (the reference acceleration is given to the controller, which
uses it only with the departure ``controller.com.feedforward``).
"""
from __future__ import annotations

from typing import Literal

import numpy as np

from repro.control.controller import References
from repro.metrics import squat_metrics
from repro.plots.fig8 import figures_squat_full_body
from repro.plots.squat import figures_squat
from repro.scenarios.base import Scenario, ScenarioEntry, smoothstep, smoothstep_accel
from repro.schema import F, Section


class SquatScenario(Section):
    """Balanced squat with torso swinging, Figs. 6-7."""

    type: Literal["squat"] = "squat"
    z_amplitude: float = F(0.05, "m, amplitude of the CoM height reference", gt=0, lt=0.2)
    z_frequency: float = F(0.5, "Hz", gt=0, le=5)
    pitch_amplitude: float = F(0.2, "rad, amplitude of the torso pitch reference", ge=0, lt=0.8)
    pitch_frequency: float = F(0.25, "Hz", gt=0, le=5)
    ramp: float = F(1.0, "s, the references fade in over this time", ge=0)


class Squat(Scenario):
    figure = "Figs. 6-7"

    def references(self, t: float, sensed=None, last=None) -> References:
        p = self.params
        s, ds = smoothstep(t, p.ramp)
        wz, wp = 2 * np.pi * p.z_frequency, 2 * np.pi * p.pitch_frequency
        sz, cz, sp = np.sin(wz * t), np.cos(wz * t), np.sin(wp * t)  # each once (the compiled loop's tick budget)
        z = p.z_amplitude * s * sz
        dz = p.z_amplitude * (ds * sz + s * wz * cz)
        ddz = p.z_amplitude * (smoothstep_accel(t, p.ramp) * sz + 2 * ds * wz * cz - s * wz * wz * sz)
        pitch = p.pitch_amplitude * s * sp
        dpitch = p.pitch_amplitude * (ds * sp + s * wp * np.cos(wp * t))
        com = np.array([0.0, 0.0, self.com0[2] + z])  # origin: the centre of the feet
        return References(com=com, com_velocity=np.array([0.0, 0.0, dz]), com_acceleration=np.array([0.0, 0.0, ddz]),
                          torso_rpy=np.array([0.0, pitch, 0.0]), torso_rate=np.array([0.0, dpitch, 0.0]))


ENTRY = ScenarioEntry(SquatScenario, Squat, squat_metrics.scenario_metrics,
                      {"squat": figures_squat, "squat_full_body": figures_squat_full_body})  # Figs. 6-7; Fig. 8 (model II)
