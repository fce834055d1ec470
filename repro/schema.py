"""The config sections every scenario shares: simulation, initial pose, the controller's layers, pushes,
the stepping layer and the perturbations; one section per controller layer, unknown keys rejected.

Every numeric field states its unit in its description; a bad value produces one line such as
``configs/squat.yaml: controller.com.kp_z = -50: must be > 0 [N/m]`` (a ConfigError, exit 2).
Defaults are the paper's values (Sec. V-A) wherever the paper gives one. Each scenario's own
section lives in its module (``repro.scenarios``); ``repro.config`` assembles the whole ``Config``.
"""
from __future__ import annotations

import typing
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field

Pos = Annotated[float, Field(gt=0)]
NonNeg = Annotated[float, Field(ge=0)]


def _numeric(annotation) -> bool:
    """True when a field's annotation takes numbers (float, int, their lists, optionally None), not bool."""
    if annotation in (float, int):
        return True
    return any(_numeric(a) for a in typing.get_args(annotation) if a is not type(None))


class Section(BaseModel):
    """A config section: unknown keys rejected; every number finite (no NaN, inf; ``boolean_numbers``
    rejects booleans given for numbers)."""

    model_config = ConfigDict(extra="forbid", validate_assignment=True, allow_inf_nan=False)


def F(default, unit: str, **kw):
    """A field with its unit recorded (shown in error messages)."""
    return Field(default, description=unit, **kw)


# --- simulation --------------------------------------------------------------------------------
class ContactCfg(Section):
    model: Literal["corner_springs", "dart"] = F("corner_springs", "contact model")
    stiffness: float = F(1.0e5, "N/m", gt=0)
    damping: float = F(300.0, "N s/m", ge=0)
    tangential_stiffness: float = F(1.0e5, "N/m", gt=0)
    tangential_damping: float = F(300.0, "N s/m", ge=0)
    friction: float = F(1.0, "Coulomb coefficient, 1", gt=0)


class SimCfg(Section):
    physics_step: float = F(0.0005, "s", ge=1e-5, le=0.01)
    control_period: float = F(0.001, "s", gt=0, le=0.05)
    log_period: float = F(0.005, "s", gt=0)
    contact: ContactCfg = ContactCfg()
    ankle_damping: float = F(0.0, "N m s/rad, passive viscous damping in every ankle joint, integrated by DART (a model departure; 0: none, as the paper's model)", ge=0)
    torque_limits: bool = F(False, "clamp each applied joint torque to its URDF effort (N m; repro/model/build_urdf.py: realistic for 75 kg), in both loops (false: unlimited, as the paper's simulator)")
    loop: Literal["python", "compiled"] = F("python", "how the paper's controller runs: the reference Python loop, or compiled (repro.fast: the same laws in numba; another --controller always runs in Python)")


class InitialCfg(Section):
    knee: float = F(0.6, "rad, initial knee bend of both legs", gt=0.02, lt=2.4)
    com_velocity: list[float] = F([0.0, 0.0, 0.0], "m/s, initial CoM velocity (x, y, z)", min_length=3, max_length=3)
    feet_y: float | None = F(None, "m, lateral distance of each sole centre from the mid-line (null: legs vertical)", gt=0.0, lt=0.3)
    feet_x: list[float] = F([0.0, 0.0], "m, fore-aft offsets of the left and right soles from their hips", min_length=2, max_length=2)


# --- controller layers -------------------------------------------------------------------------
class ComCfg(Section):
    """CoM PD of eq. 23; Sec. V-A gains."""

    kp_xy: float = F(100.0, "N/m", ge=0)
    kd_xy: float = F(50.0, "N s/m", ge=0)
    kp_z: float = F(5000.0, "N/m", ge=0)
    kd_z: float = F(500.0, "N s/m", ge=0)
    feedforward: bool = F(False, "departure: add M times the reference CoM acceleration to f_u (the paper has no feed-forward)")


class GafCfg(Section):
    fz_min: float = F(150.0, "N, lower bound of the desired vertical ground reaction (Sec. V-B)", ge=0)
    zmp_margin: float = F(0.0, "m, the support polygon is shrunk by this before ZMP truncation", ge=0)


class DampingCfg(Section):
    """Joint-wise damping D of eq. 12 (Sec. V-A)."""

    legs: float = F(2.0, "N m s/rad", ge=0)
    torso: float = F(8.0, "N m s/rad", ge=0)
    arms: float = F(2.0, "N m s/rad", ge=0)
    ankle_model: float = F(0.0, "N m s/rad, departure: the passive ankle damping the controller feeds forward (set it to sim.ankle_damping; 0: off): each ankle in ankle_feedforward gets the damper's torque at the rates that hold its sole still (docs/walking.md)", ge=0)
    ankle_feedforward: Literal["swing", "all"] = F("swing", "with ankle_model: the held (flat) swing soles' ankles only, or every sole's (the supporting soles' too)")


class AttitudeCfg(Section):
    """Torso attitude PD, eq. 24 (Sec. V-A gains)."""

    kp: float = F(1000.0, "N m/rad", ge=0)
    kd: float = F(10.0, "N m s/rad", ge=0)
    yaw: Literal["world", "pelvis"] = F("world", "the HAT's yaw reference: world (eq. 24 on the HAT's world orientation, as for roll and pitch) or pelvis (the yaw reference and rate added to the pelvis's: eq. 24's yaw as a local feedback on the torso's yaw relative to the base; a departure)")


class PelvisCfg(Section):
    """Pelvis (base) roll/pitch hold through the supporting legs. Departure: not in the paper."""

    enabled: bool = F(True, "switch")
    kp: float = F(1000.0, "N m/rad", ge=0)
    kd: float = F(100.0, "N m s/rad", ge=0)
    axes: list[float] = F([1.0, 1.0, 0.0], "weights of world roll, pitch, yaw", min_length=3, max_length=3)
    sole_bound: bool = F(False, "each supporting sole takes at most the roll/pitch moment its centre of pressure holds (departure)")
    excess: Literal["none", "torso"] = F("none", "with sole_bound: the roll/pitch moment the soles cannot take is dropped (none) or given to the pelvis by the torso joints, against the HAT (torso; departure)")


class AnkleBoundCfg(Section):
    """Every supporting ankle's roll/pitch torque within its sole's room (repro.control.attitude.ankle_sole_bound). Departure: not in the paper."""

    enabled: bool = F(False, "switch: the share of the supporting ankles' roll/pitch moment beyond f_S's that would put the centre of pressure off the sole is taken out of the whole leg")
    damper: float = F(0.0, "N m s/rad, the passive ankle damper counted in the ankle's torque by this bound and controller.yaw.sole_bound (set it to sim.ankle_damping; 0: not counted)", ge=0)


class QpCfg(Section):
    """Contact force QP (controller.distribution = qp, repro.control.qp). Departure: not in the paper."""

    mu: float = F(0.8, "Coulomb coefficient of the QP's linearised friction cone, 1", gt=0)
    cone_faces: int = F(8, "faces of the inscribed friction pyramid", ge=3, le=32)
    fz_min: float = F(2.0, "N, least normal force per contact point", ge=0)
    w_moment: float = F(1.0e6, "1/m^2, weight of the CoP and yaw-moment rows when they are soft costs", gt=0)
    w_force: float = F(1.0e4, "1, weight of the GAF rows when they are soft costs", gt=0)
    log_timing: bool = F(False, "switch: write the QP's wall and solver times per row (not reproducible)")


class SwingCfg(Section):
    """Floating points (swing sole), eqs. 14-15; Sec. V-A gains (K_PF, K_DF) per point."""

    kp: float = F(1000.0, "N/m per floating point", ge=0)
    kd: float = F(10.0, "N s/m per floating point", ge=0)
    points: Literal["corners", "centre"] = F("corners", "the swing sole's 4 corners (Fig. 4(b)) or its centre")
    compensate: bool = F(True, "eq. 15: subtract the floating-point forces from the GAF")
    compensate_moment: bool = F(False, "departure: with eq. 15, move the desired ZMP so that the ground also supplies the floating forces' roll and pitch moment about the CoM (docs/walking.md)")
    moment_priority: Literal["moment", "balance"] = F("moment", "with compensate_moment, where the moved ZMP leaves the support polygon: moment (the GAF's horizontal force yields) or balance (the GAF truncated as printed, the moment supplied as far as the polygon allows)")
    kp_z: float | None = F(None, "N/m per floating point, vertical K_PF (departure; null: kp, as printed)", ge=0)
    kd_z: float | None = F(None, "N s/m per floating point, vertical K_DF (departure; null: kd, as printed)", ge=0)
    attitude_kp: float = F(0.0, "N m/rad, swing-sole orientation PD through its ankle joints (departure; paper: omitted)", ge=0)
    attitude_kd: float = F(0.0, "N m s/rad", ge=0)


class YawCfg(Section):
    """Yaw moment by contact forces, eqs. 16-21; Sec. V-A gains (K_PY, K_DY)."""

    heading: bool = F(False, "eq. 19: base heading PD")
    kp: float = F(1000.0, "N m/rad", ge=0)
    kd: float = F(10.0, "N m s/rad", ge=0)
    compensate_swing: bool = F(False, "eq. 20: cancel the floating points' yaw moment")
    sole_bound: bool = F(False, "departure: each supporting ankle's yaw moment beyond f_S's within what its sole's friction still holds (controller.qp.mu), the rest taken out of the whole leg; counts controller.ankle_bound.damper as that bound does (repro.control.attitude.ankle_yaw_bound)")


class ControllerCfg(Section):
    com: ComCfg = ComCfg()
    gaf: GafCfg = GafCfg()
    distribution: Literal["pinv", "qp"] = F("pinv", "eq. 10 pseudo-inverse (paper) or a QP (departure)")
    qp: QpCfg = QpCfg()
    damping: DampingCfg = DampingCfg()
    attitude: AttitudeCfg = AttitudeCfg()
    pelvis: PelvisCfg = PelvisCfg()
    ankle_bound: AnkleBoundCfg = AnkleBoundCfg()
    swing: SwingCfg = SwingCfg()
    yaw: YawCfg = YawCfg()



class PushCfg(Section):
    """An external force on the base link (pelvis), world frame."""

    start: float = F(..., "s", ge=0)
    duration: float = F(0.1, "s", gt=0)
    force: list[float] = F(..., "N, world-frame force (x, y, z) on the pelvis", min_length=3, max_length=3)


class SteppingCfg(Section):
    """The stepping layer of repro.control.stepping (issue 20). Departure: not in the paper, which steps by eq. 22 alone."""

    step_time: float = F(0.25, "s, nominal single-support duration of a step", gt=0.05, le=1.0)
    min_step_time: float = F(0.15, "s, the shortest step (a push ends a step sooner, never below this)", gt=0.02, le=1.0)
    max_step: float = F(0.55, "m, the leg's reach: largest horizontal distance of the landing point from the stance sole centre", gt=0.05, le=1.0)
    width: float = F(0.14, "m, lateral spacing of the sole centres in the steady gait (sets the nominal lateral DCM offset)", gt=0.0, le=0.6)
    step_width: list[float] = F([0.12, 0.45], "m, [min, max] lateral distance of the landing point from the stance sole centre", min_length=2, max_length=2)
    lateral_gain: float = F(0.5, "1, fraction of the lateral DCM deviation from the steady gait removed per step (0: neutral, 1: deadbeat)", ge=0, le=1)
    outward_deadbeat: bool = F(False, "with balance: dcm, a lateral DCM deviation towards the swing side is removed whole at this step (lateral_gain 1 on it; departure): the next step, on the other side, may not land inside step_width's lower bound to take what is left, and over its stance the rest grows by e^{omega T}")
    speed_gain: float = F(0.0, "1, fraction of the forward DCM offset moved per step to the steady gait's at the kept speed (scenario.speed, else the speed memory; 0: neutral)", ge=0, le=1)
    speed_memory: float = F(0.0, "1, without scenario.speed: the kept speed moves this fraction of the way to each step's mean speed (0: off)", ge=0, le=1)
    speed_rate: float | None = F(None, "m/s^2, the kept speed is held within this x step_time of the last step's mean forward speed: after a push the placement re-accelerates the gait at most this fast (null: off; departure)", gt=0)
    max_kept_speed: float | None = F(None, "m/s, without scenario.speed: the speed memory's kept speed is held within +-this before the speed loop's correction, so that after a push the placement asks for a speed the gait can walk, not the push's (null: off; departure)", gt=0, le=3)
    speed_integral: float = F(0.0, "1, the speed loop (departure): at each touchdown the kept speed's correction moves by this x (the step's target speed - its mean forward speed) (0: off)", ge=0, le=1)
    max_speed_error: float = F(0.1, "m/s, bound on one step's error in the speed loop (a push is not a model error)", ge=0, le=2)
    max_speed_correction: float = F(0.5, "m/s, bound on the speed loop's correction", ge=0, le=2)
    freeze_phase: float = F(0.6, "1, from this fraction of the step on the landing point and time are no longer re-planned", ge=0, le=1)
    unfreeze_distance: float = F(0.0, "m, departure: a frozen landing point is re-planned while the placement's new one lies farther than this from it (a push late in the step has moved the DCM; 0: off)", ge=0, le=1.0)
    inner_margin: float | None = F(None, "m, departure: with balance: dcm, a step whose landing point lies more than this inside step_width's lower bound (the DCM asks the swing sole to cross towards or past the stance sole: a push towards the stance side) ends as soon as the DCM allows it not to, at min_step_time at the latest, so that the other sole steps out sooner (null: off)", ge=0, le=0.5)
    landing_hold: float = F(0.0, "m, departure: with path: quintic and swing_bound: pd_xy, the swing sole is held at its clearance, not lowered, while its centre lags its path's point by more than this (horizontally), so that a swing its force bound holds back after a push lands near the planned point, later, instead of short (0: off)", ge=0, le=1.0)
    landing_hold_time: float = F(0.1, "s, with landing_hold, the longest the hold lasts past the planned landing time", ge=0, le=1.0)
    touchdown_height: float = F(0.0, "m, the swing sole also counts as down when its lowest corner is below this (0: contact only)", ge=0, le=0.05)
    touchdown_phase: float = F(0.7, "1, a contact of the swing sole counts as touchdown from this fraction of the planned step on (a scuff before it does not)", ge=0, le=1)
    bias_gain: float = F(0.0, "1, fraction of each step's DCM-offset error (ended with - planned) added to the learnt bias of the LIPM prediction (0: none)", ge=0, le=1)
    max_bias: float = F(0.1, "m, bound on the learnt bias per axis", ge=0, le=0.5)
    max_bias_step: float = F(0.03, "m, bound on one step's error in the bias update (a push is not a model error)", ge=0, le=0.5)
    double_support: bool = F(True, "both soles carry the GAF from touchdown until the new one carries release_load of the measured load")
    release_load: float = F(0.6, "1, fraction of the measured vertical load the new sole carries before the old one is released", gt=0, le=1)
    max_double_support: float = F(0.05, "s, the longest double support", ge=0, le=0.5)
    path: Literal["quintic", "linear"] = F("quintic", "swing path: quintic from the sole's state to rest at landing, or SWC's constant-speed target with a triangular clearance")
    landing_phase: float = F(0.85, "1, with path: linear, the fraction of the step at which the target reaches the landing point", gt=0.3, le=1)
    lift_time: float = F(0.03, "s, the swing sole rises this long before it moves horizontally (no scuffing)", ge=0, le=0.2)
    replan_horizon: float = F(0.02, "s, the swing path is re-planned until this long before landing, then holds the landing point", ge=0.001, le=0.2)
    sink: float = F(0.01, "m, the swing target ends this far below the ground, so that the sole lands", ge=0, le=0.05)
    swing_mass: float = F(0.0, "kg, feed-forward mass of the swing path: eq. 14's target is shifted by this x the planned acceleration / its stiffness (0: PD only)", ge=0, le=20)
    max_swing_force: float | None = F(300.0, "N, the swing target stays within this / (eq. 14's stiffness over the sole's points) of the sole (null: unbounded)", gt=0)
    swing_bound: Literal["stiffness", "pd_xy"] = F("stiffness", "what max_swing_force bounds: eq. 14's stiffness term (3-D), or its whole horizontal force, stiffness and damping (pd_xy; departure)")
    balance: Literal["printed", "dcm"] = F("printed", "the balancing layer's horizontal GAF: printed (f_xu = f_yu = 0, or eq. 23 with scenario.speed) or dcm (departure: the ZMP from a DCM tracking law, placement on the LIPM with that ZMP; needs controller.com.feedforward)")
    torso_counter: float = F(0.0, "1, with balance: dcm, eq. 24's torso moment gains -this x the swing force's moment about the CoM, (r_F - r_C) x f_F of the last tick, through its reference: the HAT counter-rotates (departure; 0: off)", ge=0, le=2)
    sole_heading: Literal["world", "pelvis"] = F("world", "the swing sole's yaw: held at the world's zero (world) or turned with the pelvis's heading, its corner targets and its attitude PD's yaw (pelvis; departure), so that after a push turns the robot its steps land under the hips")
    torso_counter_limit: float | None = F(None, "N m, the torso counter-rotation's moment (torso_counter x the swing force's moment) held within +-this per axis, so that eq. 24's reference asks no more of the torso joints than they give (null: unbounded; departure)", gt=0)
    dcm_gain: float = F(4.0, "1/s, with balance: dcm, decay rate k of the DCM error: ZMP = sole centre + (1 + k / omega) (xi - xi_ref)", ge=0, le=50)
    zmp_inset: float = F(0.02, "m, with balance: dcm, the desired ZMP is kept this far inside the stance sole's edges", ge=0, le=0.05)
    com_estimate: Literal["com", "trunk"] = F("com", "the CoM state the layer's DCM law and placement read: the CoM, or trunk (departure): the CoM of the bodies outside the legs plus its low-passed offset from the CoM, so that the legs' motion within a step is left out")
    trunk_offset_time: float = F(0.5, "s, with com_estimate: trunk, time constant of the low-pass on the CoM's offset from the trunk's CoM (position and velocity)", gt=0, le=10)
    fast_above: float | None = F(None, "m/s, when scenario.speed exceeds this the layer steps with fast_step_time and fast_max_swing_force instead (departure, after footnote 5's stride that may vary with the walking speed; null: off)", gt=0)
    fast_step_time: float = F(0.25, "s, step_time above fast_above", gt=0.05, le=1.0)
    fast_max_swing_force: float = F(350.0, "N, max_swing_force above fast_above", gt=0)
    fast_speed_rate: float | None = F(None, "m/s^2, speed_rate above fast_above (null: speed_rate's)", gt=0)

    def for_speed(self, speed: float | None) -> "SteppingCfg":
        """This config for a run asked to walk ``speed`` (m/s, scenario.speed): the fast step time, swing bound (and
        speed rate, when set) when the speed exceeds ``fast_above``, else itself."""
        if self.fast_above is None or speed is None or not speed > self.fast_above:
            return self
        fast = {"step_time": self.fast_step_time, "max_swing_force": self.fast_max_swing_force}
        if self.fast_speed_rate is not None:
            fast["speed_rate"] = self.fast_speed_rate
        return self.model_copy(update=fast)



class PerturbCfg(Section):
    """Robustness perturbations (issue 24, repro.sim.perturb): each off at its default. Departure: not in the paper."""

    mass_scale: float = F(1.0, "1, every link mass of the controller's model times this (its total-mass estimate / the robot's)", gt=0.2, lt=5)
    com_offset: list[float] = F([0.0, 0.0, 0.0], "m, world-frame offset of the controller's CoM estimate (x, y, z)", min_length=3, max_length=3)
    link_mass_std: float = F(0.0, "1, std of each link's mass factor 1 + N(0, std^2) (clipped at 3 std) in the controller's model, drawn from seed", ge=0, lt=0.3)
    payload: float = F(0.0, "kg, unmodelled mass added to the simulated HAT at its CoM (the controller does not know it)", ge=0, le=100)
    noise_q: float = F(0.0, "rad, std of the Gaussian noise on the joint angles the controller reads", ge=0)
    noise_dq: float = F(0.0, "rad/s, std of the noise on the joint velocities the controller reads", ge=0)
    noise_orientation: float = F(0.0, "rad, std per axis of a body-frame rotation on the base orientation the controller reads", ge=0, le=0.5)
    noise_angular_velocity: float = F(0.0, "rad/s, std per axis of the noise on the base angular velocity the controller reads", ge=0)
    delay: float = F(0.0, "s, the torques applied are those computed delay / sim.control_period ticks earlier (a whole number)", ge=0, le=0.05)
    torque_noise: float = F(0.0, "N m, std of Gaussian noise added to each applied joint torque on every control tick (actuator noise)", ge=0)
    torque_limit_scale: float | None = F(None, "1, the applied torques are clamped to this x the URDF effort of each joint (null: no clamp)", gt=0)



def delay_ticks(delay: float, control_period: float) -> int | None:
    """``perturb.delay`` (s) in whole control ticks, or None when it is not a whole number of ``control_period`` s."""
    k = round(delay / control_period)
    return k if abs(k * control_period - delay) <= 1e-9 else None
