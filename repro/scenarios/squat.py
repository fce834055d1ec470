"""Balanced squat with torso swinging (Figs. 6-7, Sec. V-B).

"We use x_C = y_C = 0 and give some reference trajectory for z_C in (23)"; the CoM height and
the torso pitch follow sinusoids (amplitudes and frequencies: the paper does not state them; the
config does), both feet support, no feed-forward (the reference acceleration is given to the controller, which
uses it only with the departure ``controller.com.feedforward``).
"""
from __future__ import annotations

import numpy as np

from repro.control.controller import References
from repro.scenarios.base import Scenario, smoothstep, smoothstep_accel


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
