"""Symmetric walking (Sec. IV, V-C): externally driven (Fig. 11) and speed-controlled (Fig. 12).

The balancing layer is off horizontally (f_xu = f_yu = 0) unless ``speed`` is set, in which case
eq. 23 acts on the forward CoM velocity only (x position not controlled, y left free so the
lateral oscillation of the gait is not damped). The CoM height is held constant. The swing sole
follows eq. 22 (``repro.control.swc``) through its four corners as floating points (eq. 14),
flat and with zero yaw; the base heading by eq. 19, the swing yaw moment by eq. 20.
Start: both soles on the ground and at rest (``initial.feet_x`` staggers them: the shipped
configs start at SWC's symmetric exchange instant), the CoM moving at ``initial.com_velocity``,
the support on ``first_stance``.

Differs from the paper: each of the following is a field of ``WalkingScenario`` whose default is
the printed behaviour, switched on in the shipped configs and measured in docs/walking.md:
``mirror: sole`` (the stance sole's centre instead of the ZMP), ``stride_axes: heading``,
``landing`` < 1 (clearance zero before the stride), ``touchdown_height``, ``lead_time`` with
``lead_fade``, ``land_on_stride``, ``lateral_velocity_gain``, ``step_width``,
``stride_per_speed`` (footnote 5) and ``speed_ramp``; eq. 22's r_P is the ZMP of the balance
layer (before eq. 15) of the previous control tick.

Beyond the paper: ``stepping`` (null by default) replaces SWC's exchange rule and mirror target by
the stepping layer of ``repro.control.stepping`` (DCM placement and timing, a planned swing path,
double support; docs/walking.md, "The stepping layer"). With it the SWC fields above are unused.
With ``stepping.balance: dcm`` the layer also sets the horizontal GAF: the reference CoM acceleration
omega^2 (r_C - ZMP) of its DCM tracking law (``controller.com.feedforward`` must be on), eq. 23 then
acting on the height only; ``stepping.torso_counter`` shifts eq. 24's reference so that the HAT
counter-rotates against the swing force's moment about the CoM.
"""
from __future__ import annotations

import math
from typing import Literal

import numpy as np

from repro.control import swc
from repro.control.controller import References, frozen
from repro.control.stepping import Stepper
from repro.control.swing import FloatingTarget, translated_targets_into
from repro.model.robot import SIDES, cross3
from repro.metrics import walking_metrics
from repro.plots.walking import (figures_push_walking, figures_push_walking_printed, figures_push_walking_stepping,
                                 figures_speed_walking, figures_speed_walking_printed, figures_speed_walking_stepping)
from repro.scenarios.base import Scenario, ScenarioEntry
from repro.schema import F, PushCfg, Section, SteppingCfg


class WalkingScenario(Section):
    """Symmetric walking control, Sec. IV and V-C: push walking (Fig. 11), speed walking (Fig. 12)."""

    type: Literal["walking"] = "walking"
    com_height: float = F(0.74, "m, constant CoM height reference (paper: 0.8 m on its model)", gt=0.3, lt=1.2)
    stride: float = F(0.15, "m, switching stride dbar_xy of eq. 22 (paper: 0.15 m)", gt=0.02, lt=0.6)
    clearance: float = F(0.05, "m, swing-sole clearance at d_xy = 0 (paper: not stated)", gt=0, le=1.0)
    mirror: Literal["zmp", "sole"] = F("zmp", "what the swing sole mirrors through the CoM (eq. 22: the ZMP)")
    distance: Literal["foot", "target"] = F("foot", "d_xy measured on the actual swing sole (eq. 22) or on its target")
    landing: float = F(1.0, "1, the clearance reaches zero at landing x stride (1: as printed)", gt=0.3, le=1.0)
    stride_axes: Literal["xy", "heading"] = F("xy", "d_xy over both axes (eq. 22) or along the CoM heading only")
    touchdown_height: float = F(0.0, "m, the swing sole counts as down when its lowest corner is below this (0: contact only)", ge=0, le=0.05)
    lateral_velocity_gain: float = F(0.0, "1, swing target moved by k v_y / omega laterally (0: as printed)", ge=0, le=3)
    stride_per_speed: float = F(0.0, "s, footnote 5: stride = max(stride, this x |v_C|) (0: fixed stride)", ge=0, le=1)
    lead_time: float = F(0.0, "s, mirror through the CoM predicted this far ahead (0: as printed)", ge=0, le=0.2)
    lead_fade: float = F(0.0, "1, the lead fades in over this fraction of the stride past the stance sole (0: no fade)", ge=0, le=1)
    land_on_stride: bool = F(False, "past the stride the swing target stays at distance dbar from r_P (lands at rest; departure)")
    step_width: list[float] | None = F(None, "m, [min, max] lateral distance of the swing target from the stance sole (null: as printed)", min_length=2, max_length=2)
    first_stance: Literal["left", "right"] = F("left", "the supporting foot at t = 0")
    min_swing_time: float = F(0.1, "s, least time between two exchanges (a reading: what counts as touchdown)", ge=0)
    speed: float | None = F(None, "m/s, desired forward CoM velocity through eq. 23 (null: f_xu = 0)")
    speed_ramp: float = F(0.0, "s, the speed reference ramps from the initial speed over this time (0: a step)", ge=0)
    pushes: list[PushCfg] = F([], "external pushes on the base link")
    stepping: SteppingCfg | None = F(None, "the stepping layer (repro.control.stepping; null: SWC's exchange rule, as printed)")


NAN3 = (np.nan, np.nan, np.nan)  # no swing target
# the constant references, shared by the ticks (``frozen``): zero (CoM acceleration, torso attitude and rate), and the
# CoM velocity of eq. 23 on the height only
ZERO3, HEIGHT_RATE = frozen(np.zeros(3)), frozen([np.nan, np.nan, 0.0])
FOOT_BODIES = {"left": "left_foot", "right": "right_foot"}  # the swing sole's body, the floating target's


class Walking(Scenario):
    figure = "Figs. 11-12"
    extra_columns = ("stance", "touchdowns", "d_xy", "swing_fx", "swing_fy", "swing_fz", "zmp_balance_x", "zmp_balance_y",
                     "yaw_moment")
    reads_last_command = True  # eq. 22 mirrors the last tick's truncated ZMP; its swing force and yaw moment are logged

    def start(self) -> None:
        super().start()
        p = self.params
        self.stance, self.touchdowns = p.first_stance, 0  # the supporting sole, the exchanges so far
        self._target = NAN3
        self.d_xy = np.nan
        self.last_zmp = None
        sw = self.cfg.controller.swing
        n_pts = 4 if sw.points == "corners" else 1
        self.stepper = None if p.stepping is None else Stepper(p.stepping.for_speed(p.speed), p, self.cfg.sim.contact,
                                                               sw.kp, n_pts, sw.kd)
        self._v0 = float(self.cfg.initial.com_velocity[0])
        # per side, fixed for the run: the swing sole's floating points (eq. 14), their offsets from its centre, and the
        # FloatingTarget handed to the controller, whose targets each tick rewrites (``_swing_target``)
        self._offsets, self._floating = {}, {}
        heading = p.stepping is not None and p.stepping.sole_heading == "pelvis"
        for side, foot in self.robot.feet.items():
            local = foot.corners_local if sw.points == "corners" else foot.centre_local[None]
            self._offsets[side] = local - foot.centre_local
            self._floating[side] = FloatingTarget(FOOT_BODIES[side], local, np.zeros(local.shape),
                                                  np.zeros(local.shape), flat=True, heading=heading)
        self._turned = {side: off.copy() for side, off in self._offsets.items()}  # sole_heading: pelvis's buffers
        self._pelvis = self.robot.skel.getBodyNode(0)  # the root link, whose heading sole_heading: pelvis follows
        self._com_ref = frozen([np.nan, np.nan, p.com_height])  # m, eq. 23's CoM reference: the height only
        # swc.swc_tick's fixed inputs and buffers: the soles (left, right) in their frames, the fields it reads,
        # the exchange's state, the hull's buffers, its outputs
        feet = [self.robot.feet[s] for s in SIDES]
        self._bodies = [f.body for f in feet]
        self._corners = np.array([f.corners_local for f in feet])
        self._sole_centres = np.array([f.centre_local for f in feet])
        w_min, w_max = p.step_width or (0.0, 0.0)
        self._par = np.array([(p.stride, p.stride_per_speed, p.landing, p.clearance, p.lead_time, p.lead_fade,
                               p.touchdown_height, p.lateral_velocity_gain, p.com_height, w_min, w_max, p.min_swing_time,
                               p.mirror == "sole", p.distance == "target", p.stride_axes == "heading", p.land_on_stride,
                               p.step_width is not None)], dtype=swc.SWC_PAR)
        self._state = np.array([(SIDES.index(p.first_stance), False, 0, 0.0)], dtype=swc.SWC_STATE)
        nc = self._corners.shape[1]
        self._buffers = np.zeros((nc, 3)), np.zeros((nc, 2)), np.zeros((nc, 2)), np.zeros((2 * nc, 2))
        self._no_zmp, self._no_velocity = np.zeros(2), np.zeros(6)
        # per push its start and end (s) and force (N), and the force between pushes (``push``)
        self._pushes = [(q.start, q.start + q.duration, np.asarray(q.force, dtype=float)) for q in p.pushes]
        self._no_push = np.zeros(3)
        lim = p.stepping.torso_counter_limit if p.stepping is not None else None
        self._counter_limit = math.inf if lim is None else lim  # N m, stepping.torso_counter_limit (inf: unbounded)

    def _speed_reference(self, t: float) -> float:
        """m/s, eq. 23's forward velocity reference (NaN: f_xu = 0), ramped over speed_ramp s from the initial speed."""
        p = self.params
        if p.speed is None:
            return np.nan
        v0 = self._v0
        return p.speed if p.speed_ramp <= 0 else v0 + (p.speed - v0) * min(1.0, t / p.speed_ramp)

    def _stepping_references(self, t: float, sensed, last) -> References:
        """References from the stepping layer (repro.control.stepping), a departure."""
        p, r = self.params, self.robot
        self._last = last
        v_ref = self._speed_reference(t)
        support, swing, target, vel = self.stepper.update(t, r, sensed, None if math.isnan(v_ref) else v_ref)
        pl = self.stepper.plan
        self.stance, self.touchdowns = pl.stance, pl.touchdowns
        floating = []
        st = self.stepper
        if swing is not None:
            floating = [self._swing_target(swing, target, vel)]
            # the sole centres as one-point products (Robot.points_world's) on the transforms the layer read this tick
            self._sole_xyz = st.centres[swing]
            (cx, cy, _), (sx, sy, _) = self._sole_xyz.tolist(), st.centres[pl.stance].tolist()
            dx, dy = cx - sx, cy - sy
            self.d_xy = math.sqrt(dx * dx + dy * dy)  # np.linalg.norm of the 2-vector, the same bits
            self._target = target
        else:
            self.d_xy, self._target = np.nan, NAN3
        com = self._com_ref
        if p.stepping.balance == "dcm":
            # departure: the horizontal GAF M omega^2 (r_C - ZMP) of the DCM law's ZMP (controller.com.feedforward
            # adds M r_C,des''; eq. 23 acts on the height only)
            zmp = st.zmp_ref.tolist()
            w2 = st.omega ** 2
            r_C = st.com.tolist()  # the CoM the layer read this tick
            acc = np.array([w2 * (r_C[0] - zmp[0]), w2 * (r_C[1] - zmp[1]), 0.0])
            rpy = ZERO3
            k = p.stepping.torso_counter
            if k and swing is not None and last is not None and len(last.f_F):
                # departure: the HAT counter-rotates against the swing force's moment about the CoM (eq. 24's
                # reference shifted by -k M / K_PA), so that less of the swing leg's reaction reaches the stance sole;
                # on floats: the swing force summed from 0.0 in order (np.sum over the points, the same bits: a signed
                # zero too, tests/test_stepping.py), the CoM the layer read
                f0 = f1 = f2 = 0.0
                for x, y, z in np.asarray(last.f_F).tolist():
                    f0, f1, f2 = f0 + x, f1 + y, f2 + z
                a0, a1, a2 = self._sole_xyz.tolist()
                m = cross3((a0 - r_C[0], a1 - r_C[1], a2 - r_C[2]), (f0, f1, f2))
                kp = self.cfg.controller.attitude.kp
                # departure (torso_counter_limit): the counter moment k M held within +-lim per axis; unbounded, the
                # clip is the identity and -(k M) / K_PA has the bits of (-k) M / K_PA
                lim = self._counter_limit
                m0, m1 = min(max(k * m[0], -lim), lim), min(max(k * m[1], -lim), lim)
                rpy = np.array([-m0 / kp, -m1 / kp, 0.0])
            return References(com=com, com_velocity=HEIGHT_RATE, com_acceleration=acc, torso_rpy=rpy, torso_rate=ZERO3,
                              support=support, floating=floating)
        return References(com=com, com_velocity=np.array([v_ref, np.nan, 0.0]), com_acceleration=ZERO3, torso_rpy=ZERO3,
                          torso_rate=ZERO3, support=support, floating=floating)

    def references(self, t: float, sensed=None, last=None) -> References:
        """This tick's references: eq. 22's swing target, the exchange, eq. 23's speed (module docstring).

        The tick's arithmetic is one compiled call (``swc.swc_tick``) on what is read here from DART: the CoM and
        its velocity, the soles' transforms and spatial velocities. Its operations are those of the numpy
        formulation in the same order, the sole points numpy's products included (``body_points_into``), so the
        same bits (docs/performance.md).
        """
        p = self.params
        if self.stepper is not None:
            self.com_state = None
            return self._stepping_references(t, sensed, last)
        r = self.robot
        self.com_state = c, v = r.com(), r.com_velocity()  # this tick's CoM and its velocity (m, m/s), for a subclass
        bl, br = self._bodies
        Tl, Tr = r.world_transform(bl), r.world_transform(br)
        on_sole = p.distance == "foot"  # eq. 22's d_xy on the swing sole: its velocity too
        Vl, Vr = (r.spatial_velocity(bl), r.spatial_velocity(br)) if on_sole else (self._no_velocity, self._no_velocity)
        self._last = last
        zmp = self._no_zmp if last is None else last.zmp_balance  # eq. 22's r_P: the last tick's truncated ZMP
        swing = "right" if self.stance == "left" else "left"
        tx, ty, tz, ux, uy, uz, self.d_xy, stance, self.touchdowns = swc.swc_tick(
            c, v, Tl, Tr, Vl, Vr, self._corners, self._sole_centres, zmp, last is not None,
            bool(sensed and sensed[swing]), t, self._par, self._state, *self._buffers)
        self.stance, swing = SIDES[stance], SIDES[1 - stance]
        self._target = target = (tx, ty, tz)
        ft = self._swing_target(swing, target, (ux, uy, uz))
        v_ref = self._speed_reference(t)  # ramps from the initial speed over speed_ramp s (0: a step, as printed)
        vdes = np.array([v_ref, np.nan, 0.0])
        return References(com=self._com_ref, com_velocity=vdes, com_acceleration=ZERO3, torso_rpy=ZERO3,
                          torso_rate=ZERO3, support=(self.stance,), floating=[ft])

    def _swing_target(self, swing: str, target, vel) -> FloatingTarget:
        """The swing sole's FloatingTarget (eq. 14, held flat) for its centre's target ``target`` (m) moving at ``vel``
        (m/s): each floating point's target is the centre's plus the point's offset, at the centre's velocity
        (``translated_targets_into``).

        One per side, kept for the run: its arrays hold this tick's targets until the next tick rewrites them (both
        loops pack the References into the controller's buffers within the tick).
        """
        ft = self._floating[swing]
        (x, y, z), (vx, vy, vz) = target, vel
        offsets = self._offsets[swing]
        if ft.heading:  # departure (stepping.sole_heading: pelvis): the corners turned by the pelvis's heading
            R = self.robot.world_transform(self._pelvis)
            psi = math.atan2(R[1, 0], R[0, 0])
            c, s = math.cos(psi), math.sin(psi)
            offsets = self._turned[swing]
            local = self._offsets[swing]
            offsets[:, 0] = c * local[:, 0] - s * local[:, 1]
            offsets[:, 1] = s * local[:, 0] + c * local[:, 1]
        translated_targets_into(offsets, x, y, z, vx, vy, vz, ft.position, ft.velocity)
        return ft

    def push(self, t: float) -> np.ndarray:
        """The pushes' force on the base link (N, world) at t, summed in their order; between pushes one zero vector
        kept for the run (both loops only read it)."""
        f = self._no_push
        for start, end, force in self._pushes:
            if start <= t < end:
                f = f + force
        return f

    def swing_target(self) -> np.ndarray:
        return self._target

    def extra_values(self) -> list[float]:
        last = getattr(self, "_last", None)
        diag = ([np.nan] * 6 if last is None
                else [*last.f_F.sum(axis=0).tolist(), *last.zmp_balance.tolist(), last.tau_z])
        return [0.0 if self.stance == "left" else 1.0, float(self.touchdowns), self.d_xy, *diag]


def check(cfg) -> str | None:
    """What walking needs of the other sections: the DCM balance's horizontal GAF comes in as M r_C,des''."""
    st = cfg.scenario.stepping
    if st is not None and st.balance == "dcm" and not cfg.controller.com.feedforward:
        return ("controller.com.feedforward = False: scenario.stepping.balance = dcm needs it true "
                "(its horizontal GAF is M r_C,des'')")
    if st is None:
        return None
    # the departures that act only on one path of the layer: set elsewhere they would do nothing, silently
    if st.landing_hold > 0 and not (st.balance == "dcm" and st.path == "quintic" and st.swing_bound == "pd_xy"
                                    and st.max_swing_force):
        return (f"scenario.stepping.landing_hold = {st.landing_hold:g}: needs balance = dcm, path = quintic and "
                "swing_bound = pd_xy with a max_swing_force (the compiled tick that reads the swing sole's position)")
    if st.inner_margin is not None and not (st.balance == "dcm" and st.path == "quintic"):
        return (f"scenario.stepping.inner_margin = {st.inner_margin:g}: needs balance = dcm and path = quintic "
                "(the DCM placement's timing)")
    if st.outward_deadbeat and st.balance != "dcm":
        return "scenario.stepping.outward_deadbeat = True: needs balance = dcm (the DCM placement's lateral rule)"
    if st.max_kept_speed is not None and st.speed_memory <= 0:
        return (f"scenario.stepping.max_kept_speed = {st.max_kept_speed:g}: needs speed_memory > 0 "
                "(it bounds the speed the memory keeps)")
    if st.torso_counter_limit is not None and not (st.balance == "dcm" and st.torso_counter > 0):
        return (f"scenario.stepping.torso_counter_limit = {st.torso_counter_limit:g}: needs balance = dcm and "
                "torso_counter > 0 (it bounds the counter-rotation's moment)")
    return None


ENTRY = ScenarioEntry(WalkingScenario, Walking, walking_metrics.scenario_metrics,
                      {"push_walking": figures_push_walking, "speed_walking": figures_speed_walking,  # Figs. 11, 12
                       "push_walking_printed": figures_push_walking_printed,  # as printed (no departures)
                       "speed_walking_printed": figures_speed_walking_printed,
                       "push_walking_stepping": figures_push_walking_stepping,  # with the stepping layer (beyond the paper)
                       "speed_walking_stepping": figures_speed_walking_stepping}, check=check)
