"""Continuous hopping in place on both feet, model I (Sec. V-C: "We have also achieved ... continuous hopping").

The paper shows no hopping run and gives no law for it; this is a reading of its framework
(docs/hopping.md). Two phases, switched on the measured contact and on the push eq. 23 asks:

- **Stance** (the soles that touch the ground support): eq. 23's CoM height spring about a rest
  height z0 with gravity compensation (eq. 13), the horizontal CoM held over the soles' centre,
  ``controller.gaf.fz_min = 0`` so the GAF can fall to no push. With M r_C'' = f_u the vertical
  motion is the oscillator m z'' = -K_PC (z - z0) - K_DC (z' - z'_ref), whose energy
  E = m z'^2 / 2 + K_PC (z - z0)^2 / 2 a hop carries over its flight (take-off and landing happen at
  the height z0 + m g / K_PC where the push m g - K_PC (z - z0) reaches zero). The energy rule
  (Sec. II, S2: "retrieve (and inject as necessary) dissipativity") sets eq. 23's reference velocity
  z'_ref = (1 - s) z', s = clip((E - E*) / (band E*), -1, 1), so that eq. 23's damping term is
  -K_DC s z': negative damping (energy in) below the target energy E*, positive above.
  E* = m (g T/2)^2 / 2 + (m g)^2 / (2 K_PC) is the energy of a hop whose flight lasts T.
- **Flight** (from the tick eq. 23 asks no push on the way up, until a sole touches on the way down
  and eq. 23 asks a push again): no support (alpha = 0: the controller's flight branch distributes
  nothing), and eq. 12's tau_a (``repro.control.posture``) holds the leg joints, and with
  ``flight_torso: joints`` the torso joints with eq. 24 off, at their take-off angles: the robot
  flies as one rigid body, so the soles land where they left, below the CoM.

Differs from the paper: the energy rule, the flight hold and the stiffer height spring of
``configs/hopping.yaml`` (K_PC; with the paper's 5000 N/m the push reaches zero only 0.147 m above
the spring's rest) are ours.
"""
from __future__ import annotations

from typing import Literal

import numpy as np

from repro.control.controller import References, frozen
from repro.control.rotations import body_point
from repro.control.posture import posture_torques
from repro.metrics import hopping_metrics
from repro.model.robot import SIDES
from repro.plots.hopping import figures_hopping
from repro.scenarios.base import Scenario, ScenarioEntry
from repro.schema import F, Section

G = 9.81  # m/s^2


def hop_energy_target(mass: float, k: float, flight_time: float) -> float:
    """E* (J): the stance energy m v^2 / 2 + K (m g / K)^2 / 2 at take-off of a hop whose flight lasts
    ``flight_time`` s (take-off speed v = g T / 2), on a height spring of stiffness ``k`` N/m."""
    return 0.5 * mass * (G * flight_time / 2) ** 2 + (mass * G) ** 2 / (2 * k)


_ZERO3, _NAN3 = frozen(np.zeros(3)), frozen(np.full(3, np.nan))


# the soles in contact (refs.support's order) by whether the left and the right one touch (the loops' sensed bools)
_TOUCHING = {(left, right): tuple(side for side, on in zip(SIDES, (left, right)) if on)
             for left in (False, True) for right in (False, True)}


def _references(com, com_velocity, support=SIDES, torso_rpy=_ZERO3, joint_torque=None) -> References:
    """A hopping tick's ``References``: zero CoM acceleration, torso rate and yaw, no floating targets. The constant
    vectors are shared and read-only (``frozen``) instead of made anew by the dataclass's factories and the branches:
    0.4 us a tick instead of 0.7 (stance), 1.0 (before ``start_time``) and 1.5 us (flight)."""
    return References(com=com, com_velocity=com_velocity, com_acceleration=_ZERO3, torso_rpy=torso_rpy,
                      torso_rate=_ZERO3, support=support, floating=[], joint_torque=joint_torque)


class HoppingScenario(Section):
    """Continuous hopping in place on both feet (Sec. V-C's text claim), model I (repro.scenarios.hopping):
    eq. 23's height spring with an energy rule on its reference velocity in stance, a joint hold (eq. 12's tau_a) in flight."""

    type: Literal["hopping"] = "hopping"
    rest_drop: float = F(0.03, "m, the height spring's rest z0 below the initial CoM height (the first fall into the spring starts the hop)", gt=0, lt=0.15)
    flight_time: float = F(0.1, "s, target flight time; sets the target hop energy E* = m (g T/2)^2 / 2 + (m g)^2 / (2 K_PC)", gt=0, le=0.5)
    energy_rule: bool = F(True, "stance: eq. 23's reference velocity set by the energy rule (off: z'_ref = 0, the plain damped spring)")
    energy_band: float = F(0.2, "1, the energy rule saturates at |E - E*| = this x E*", gt=0, le=2)
    takeoff_force: float = F(0.0, "N, flight starts when eq. 23's vertical push is at most this on the upward stroke", ge=0)
    flight_torso: Literal["attitude", "joints"] = F("joints", "flight: the torso joints held at their take-off angles with eq. 24 off (joints), or eq. 24 on as in stance (attitude)")
    flight_kp: float = F(300.0, "N m/rad, flight: the held hip, knee (and torso) joints' stiffness (eq. 12's tau_a)", ge=0)
    flight_kd: float = F(10.0, "N m s/rad, flight: the held joints' rate damping", ge=0)
    flight_ankle_kp: float = F(20.0, "N m/rad, flight: the ankle joints' stiffness (they move only the soles)", ge=0)
    flight_ankle_kd: float = F(0.3, "N m s/rad, flight: the ankle joints' rate damping (kd dt / I < 2 for a sole's ~3e-3 kg m^2)", ge=0)
    start_time: float = F(0.5, "s, standing still before the spring's rest drops to z0", ge=0)


class Hopping(Scenario):
    figure = "Sec. V-C (text)"
    extra_columns = ("flight", "hops", "hop_energy", "hop_energy_des")

    def start(self) -> None:
        super().start()
        p, r = self.params, self.robot
        self.K, self.kd = self.cfg.controller.com.kp_z, self.cfg.controller.com.kd_z
        self.z0 = float(self.com0[2]) - p.rest_drop
        self.E_star = hop_energy_target(r.mass, self.K, p.flight_time)
        self.flight, self.hops, self.E = False, 0, np.nan
        g = r.groups
        self.held = np.r_[g["legs"], g["torso"]] if p.flight_torso == "joints" else g["legs"]
        self.q_hold = np.full(r.n_joints, np.nan)
        # the ankles carry only the ~1.5 kg soles: their own, softer pair keeps the hold stable at the control period
        self.hold_kp, self.hold_kd = np.full(r.n_joints, p.flight_kp), np.full(r.n_joints, p.flight_kd)
        self.hold_kp[g["ankles"]], self.hold_kd[g["ankles"]] = p.flight_ankle_kp, p.flight_ankle_kd
        self.soles = [(r.feet[side].body, r.feet[side].centre_local) for side in SIDES]  # (body, centre) per sole
        self.com_hold = frozen(self.com0)  # the CoM reference before start_time
        self.flight_rpy = _NAN3 if p.flight_torso == "joints" else _ZERO3  # NaN: eq. 24 off

    def references(self, t: float, sensed=None, last=None) -> References:
        """This tick's phase (stance or flight, the module's docstring) and its references.

        Every tick of a run (2 physics steps at configs/hopping.yaml's 0.5 ms step): in the compiled loop 3.9 us
        before ``start_time``, 9.6 us in stance, 8.2 us in flight (2 s runs; 4.8, 10.9 and 17 us with a fresh
        References per tick and the boolean-indexed hold). DART's reads are 7.6 of stance's 9.6 us: the CoM, its
        velocity and the soles' two transforms."""
        p, r = self.params, self.robot
        r_C, v_C = r.com(), r.com_velocity()
        vz, dz = float(v_C[2]), float(r_C[2]) - self.z0
        self.E = 0.5 * r.mass * vz * vz + 0.5 * self.K * dz * dz
        if t < p.start_time:
            return _references(self.com_hold, _ZERO3)
        # np.clip's min(max(x, -1), 1) on Python floats (the same value; a NaN energy stays NaN)
        s = min(max((self.E - self.E_star) / (p.energy_band * self.E_star), -1.0), 1.0) if p.energy_rule else 1.0
        push = r.mass * G - self.K * dz - self.kd * s * vz  # the vertical ground force eq. 23 asks (N)
        touching = _TOUCHING[sensed["left"], sensed["right"]] if sensed else ()
        if not self.flight and vz > 0.0 and push <= p.takeoff_force:
            self.flight, self.hops = True, self.hops + 1  # take-off: hold the joints as they are
            self.q_hold[:] = np.nan
            self.q_hold[self.held] = r.positions()[6:][self.held]
        elif self.flight and touching and vz < 0.0 and push > p.takeoff_force:
            self.flight = False  # touchdown
        if self.flight:
            tau_a = posture_torques(r.positions()[6:], r.velocities()[6:], self.q_hold, self.hold_kp, self.hold_kd)
            return _references(_NAN3, _NAN3, (), self.flight_rpy, tau_a)
        # the soles' mean centre: np.mean's (a + b) / 2 per axis on Python floats, the same bits; each centre numpy's
        # one-row product of ``Robot.points_world`` (``body_point``'s bits)
        (left, c_left), (right, c_right) = self.soles
        (ax, ay, _), (bx, by, _) = body_point(r.world_transform(left), c_left), body_point(r.world_transform(right), c_right)
        return _references(np.array([(ax + bx) / 2, (ay + by) / 2, self.z0]), np.array([0.0, 0.0, (1.0 - s) * vz]),
                           touching)

    def extra_values(self) -> list[float]:
        return [1.0 if self.flight else 0.0, float(self.hops), self.E, self.E_star]


ENTRY = ScenarioEntry(HoppingScenario, Hopping, hopping_metrics.scenario_metrics, {"hopping": figures_hopping})
