"""Running (Sec. V-C: "We have also achieved even 2 m/s walking (running)"), model I: a best attempt.

The paper shows no running run and gives no law for it. The reading here combines two layers of the
project, without changing either: symmetric walking control (``repro.scenarios.walking``: eq. 22's
swing sole, the support exchange, eq. 23 on the forward velocity, the walking fields of the config)
and hopping's vertical law (``repro.scenarios.hopping``: eq. 23's height spring about
``com_height`` with the energy rule on its reference velocity, so the stance leg bounces the CoM
into a flight). On the stance leg:

- **stance**: the walking references, with the height reference replaced by the spring's rest and
  the energy rule's reference velocity;
- **flight** (eq. 23 asks no push on the way up): no support (the controller's flight branch), the
  stance leg's joints held at their take-off angles (eq. 12's tau_a), the swing sole still
  following eq. 22; it lands, the walking exchange makes it the stance sole, and stance resumes when
  eq. 23 asks a push again.

Differs from the paper: everything above is a reading; docs/hopping.md measures how close it came.
"""
from __future__ import annotations

from typing import Literal

import numpy as np

from repro.control.controller import References
from repro.control.posture import posture_torques
from repro.metrics import running_metrics
from repro.plots.running import figures_running
from repro.scenarios.base import ScenarioEntry
from repro.scenarios.hopping import G, hop_energy_target
from repro.scenarios.walking import Walking, WalkingScenario
from repro.schema import F


class RunningScenario(WalkingScenario):
    """Running (Sec. V-C's "2 m/s walking (running)"), model I (repro.scenarios.running): symmetric walking control
    (eq. 22, the walking fields) with hopping's stance energy rule and flight on the stance leg, at a speed of eq. 23."""

    type: Literal["running"] = "running"
    flight_time: float = F(0.08, "s, target flight time; sets the stance energy E* as hopping's (repro.scenarios.hopping)", gt=0, le=0.5)
    energy_band: float = F(0.2, "1, the energy rule saturates at |E - E*| = this x E*", gt=0, le=2)
    takeoff_force: float = F(0.0, "N, flight starts when eq. 23's vertical push is at most this on the upward stroke", ge=0)
    flight_kp: float = F(300.0, "N m/rad, flight: the stance leg's hip and knee joints held at their take-off angles (eq. 12's tau_a)", ge=0)
    flight_kd: float = F(10.0, "N m s/rad", ge=0)
    flight_ankle_kp: float = F(20.0, "N m/rad, flight: the stance leg's ankle joints", ge=0)
    flight_ankle_kd: float = F(0.3, "N m s/rad", ge=0)


class Running(Walking):
    figure = "Sec. V-C (text)"
    extra_columns = Walking.extra_columns + ("flight", "hops", "hop_energy", "hop_energy_des")

    def start(self) -> None:
        super().start()
        p, r = self.params, self.robot
        self.K, self.kd = self.cfg.controller.com.kp_z, self.cfg.controller.com.kd_z
        self.z0 = p.com_height
        self.E_star = hop_energy_target(r.mass, self.K, p.flight_time)
        self.flight, self.hops, self.E = False, 0, np.nan
        self.q_hold = np.full(r.n_joints, np.nan)
        self.kp_hold, self.kd_hold = np.full(r.n_joints, p.flight_kp), np.full(r.n_joints, p.flight_kd)
        ankles = r.groups["ankles"]
        self.kp_hold[ankles], self.kd_hold[ankles] = p.flight_ankle_kp, p.flight_ankle_kd

    def references(self, t: float, sensed=None, last=None) -> References:
        p, r = self.params, self.robot
        refs = super().references(t, sensed, last)  # eq. 22, the exchange, eq. 23 on the forward speed
        r_C, v_C = self.com_state or (r.com(), r.com_velocity())  # the walking layer's read of this state
        vz, dz = float(v_C[2]), float(r_C[2]) - self.z0
        self.E = 0.5 * r.mass * vz * vz + 0.5 * self.K * dz * dz
        s = min(max((self.E - self.E_star) / (p.energy_band * self.E_star), -1.0), 1.0)  # np.clip's value, 2 us less
        push = r.mass * G - self.K * dz - self.kd * s * vz  # the vertical ground force eq. 23 asks (N)
        touching = bool(sensed and any(sensed.values()))
        if not self.flight and vz > 0.0 and push <= p.takeoff_force:
            self.flight, self.hops = True, self.hops + 1
            held = np.r_[r.groups[self.stance], r.groups["torso"]]  # the stance leg and the torso
            self.q_hold[:] = np.nan
            self.q_hold[held] = r.positions()[6:][held]
        elif self.flight and touching and vz < 0.0 and push > p.takeoff_force:
            self.flight = False
        if self.flight:
            tau_a = posture_torques(r.positions()[6:], r.velocities()[6:], self.q_hold, self.kp_hold, self.kd_hold)
            nan3 = np.full(3, np.nan)  # eq. 24 off: the torso joints are held (hopping's flight)
            return References(com=nan3, com_velocity=nan3.copy(), torso_rpy=nan3.copy(), support=(),
                              floating=refs.floating, joint_torque=tau_a, yaw=refs.yaw)
        refs.com = np.array([refs.com[0], refs.com[1], self.z0])
        refs.com_velocity = np.array([refs.com_velocity[0], refs.com_velocity[1], (1.0 - s) * vz])
        return refs

    def extra_values(self) -> list[float]:
        return super().extra_values() + [1.0 if self.flight else 0.0, float(self.hops), self.E, self.E_star]


ENTRY = ScenarioEntry(RunningScenario, Running, running_metrics.scenario_metrics, {"running": figures_running})
