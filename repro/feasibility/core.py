"""What Fig. 11's pushes ask of model I: a point-mass stepping bound and the swing leg's momentum budget (issue 20).

Two estimates, each computed from the model and the schedule, not from any run of the controller:

- **The point-mass bound** (``lipm_schedule``). A linear inverted pendulum (LIPM) of the walking config's CoM height
  and mass, point feet, the support exchanged instantly every ``step_time``, the paper's five pushes (0.1 s on the
  CoM). Each new foot is placed by the *neutral* rule: the new step starts with the DCM offset (from the new foot)
  that this step ended with, scaled back by e^{-omega T} (sagittally; laterally the deviation from the steady
  alternating offset of a gait with feet ``width`` apart), so that whatever speed a push gives persists, as the
  paper's walking does ("walks to the direction of the external force"). A schedule is survived when no placement
  lies farther than ``max_step`` from the stance foot. This is optimistic: the swing costs no time and no force.
- **The swing leg's budget** (``swing_budget``). On model I's URDF (DART's bodies), the swing sole moves rest to rest
  along a quintic over a ground distance D in T, at a fixed clearance profile, the stance sole at rest on the ground,
  both soles flat (planar leg inverse kinematics), the pelvis upright; either the CoM or the pelvis moves on a straight
  line at the steady speed D / (2 T) (``HOLDS``: the body reacting to the swing fully, or not at all). The whole-body
  momenta, P and the centroidal L_c = sum m_i (r_i - c) x v_i + I_i w_i, are differentiated in time, and the moment
  balance gives how far the swing moves the ground's centre of pressure from where the CoM's steady path puts it
  (``cop_offset``) and the yaw moment Ldot_c,z the sole must hold. The sole is 0.15 m long (paper): a shift beyond
  +-0.075 m cannot be had with a flat stance sole *while the CoM keeps that straight path*, i.e. when the CoM plan
  leaves the swing out, as a LIPM plan does. The HAT could take the angular momentum instead: ``hat_pitch`` is the
  torso-pitch excursion that would cancel Ldot_c,y (the torso-pitch column of the centroidal momentum matrix at the
  standing posture). Letting the CoM's path take the swing is ``repro.feasibility.nlp``'s question.

``tests/test_feasibility.py`` checks the momentum derivative against DART's own inverse dynamics (a recursive
Newton-Euler, a different computation), the signs, and the LIPM rule's neutrality. docs/walking.md, "What the
schedule asks of model I", gives the numbers; ``python -m repro.feasibility`` writes them to runs/feasibility/
(``repro.feasibility.__main__``; ``make evaluation`` copies them to data/studies/, from which REPORT.md's subsection is
made).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from repro.model.build_urdf import ANKLE_HEIGHT, SHANK, SOLE_BACK, SOLE_LENGTH, THIGH
from repro.model.robot import PAPER_MASSES
from repro.sim.energy import G

QUINTIC_PEAK = 10.0 / math.sqrt(3.0)  # peak |acceleration| of the rest-to-rest quintic over D in T, x D / T^2


# ---------------------------------------------------------------------------------------------------------------------
# The point-mass bound
# ---------------------------------------------------------------------------------------------------------------------

@dataclass
class LipmRun:
    """One schedule on the LIPM: survived, and every step (touchdown time, new foot, its step, the swing distance)."""

    survived: bool
    t_end: float  # s: the duration, or the touchdown whose placement was out of reach
    touchdowns: list[float] = field(default_factory=list)  # s
    feet: list[tuple[float, float]] = field(default_factory=list)  # m, the foot placed at each touchdown
    steps: list[float] = field(default_factory=list)  # m, |new foot - stance foot|
    swings: list[float] = field(default_factory=list)  # m, |new foot - the foot it left| (the swing's ground distance)

    @property
    def longest_step(self) -> float:
        return max(self.steps, default=0.0)


def _propagate(c: np.ndarray, v: np.ndarray, p_eff: np.ndarray, w: float, t: float) -> tuple[np.ndarray, np.ndarray]:
    """The LIPM c'' = w^2 (c - p_eff) from (c, v) over t s, exactly (per axis)."""
    ch, sh = math.cosh(w * t), math.sinh(w * t)
    d = c - p_eff
    return p_eff + d * ch + v / w * sh, w * d * sh + v * ch


def steady_start(speed: float, step_time: float, width: float, w: float, sigma: float):
    """The CoM (relative to the stance foot) and its velocity at a step start of the steady LIPM gait: forward speed
    ``speed``, feet ``width`` apart, the stance foot on side ``sigma`` (+1 left: the centre line is towards -y)."""
    e = math.exp(w * step_time)
    step = speed * step_time
    b_x = step / (e - 1.0)  # sagittal DCM offset at the step start
    b_y = width / (e + 1.0)  # lateral, towards the centre line
    c = np.array([-step / 2.0, -sigma * width / 2.0])  # midway between the feet
    v = w * (np.array([b_x, -sigma * b_y]) - c)  # xi = c + v / w
    return c, v


def lipm_schedule(pushes: list[tuple[float, float, tuple[float, float]]], *, step_time: float, max_step: float,
                  com_height: float, mass: float, speed: float = 0.5, width: float = 0.1,
                  duration: float = 19.0) -> LipmRun:
    """Fig. 11's schedule on the LIPM with neutral steps (module docstring).

    ``pushes``: (start s, duration s, (f_x, f_y) N) on the CoM. The gait starts at a step start of its steady orbit
    at ``speed``, the stance foot on the left at y = +width / 2.
    """
    w = math.sqrt(G / com_height)
    e = math.exp(w * step_time)
    b_n = width / (e + 1.0)
    sigma = 1.0
    p = np.array([0.0, width / 2.0])
    prev = np.array([-speed * step_time, -width / 2.0])  # the foot the first swing leaves
    c, v = steady_start(speed, step_time, width, w, sigma)
    c = c + p
    run = LipmRun(True, duration)
    edges = sorted({s for s, _, _ in pushes} | {s + d for s, d, _ in pushes})
    t = 0.0
    while t < duration - 1e-12:
        t_td = min(t + step_time, duration)
        cuts = [t] + [x for x in edges if t < x < t_td] + [t_td]
        for a, b in zip(cuts[:-1], cuts[1:]):
            mid = 0.5 * (a + b)
            f = np.zeros(2)
            for s, d, force in pushes:
                if s <= mid < s + d:
                    f += force
            c, v = _propagate(c, v, p - f / (mass * w * w), w, b - a)
        t = t_td
        if t >= duration - 1e-12:
            break
        xi = c + v / w
        off = xi - p  # the DCM's offset from the stance foot at the step's end
        dev_y = off[1] + sigma * b_n * e  # its lateral deviation from the steady gait's
        start = np.array([off[0] / e, sigma * b_n + dev_y / e])  # the next step's start offset (new stance: -sigma)
        new = xi - start
        step = float(np.hypot(*(new - p)))
        run.touchdowns.append(t)
        run.feet.append((float(new[0]), float(new[1])))
        run.steps.append(step)
        run.swings.append(float(np.hypot(*(new - prev))))
        if step > max_step:
            run.survived, run.t_end = False, t
            break
        prev, p, sigma = p, new, -sigma
    return run


def schedule_offsets(step_time: float, n: int = 16) -> list[float]:
    """n offsets spanning one stride (two steps) of the LIPM gait, as push_offsets spans one of the robot's."""
    return [2.0 * step_time * k / n for k in range(n)]


# ---------------------------------------------------------------------------------------------------------------------
# The swing leg's momentum budget on model I
# ---------------------------------------------------------------------------------------------------------------------

SOLE_AHEAD = SOLE_LENGTH / 2 - SOLE_BACK  # m, the sole centre ahead of the ankle (model I's URDF: 0.025 m)
FD_STEP = 1e-4  # s, the central differences of positions and momenta
REACH = 0.99  # of the leg's length (thigh + shank): farther, the knee is straighter than 0.28 rad, taken as out of reach


def leg_ik(x: float, z: float) -> tuple[float, float, float]:
    """Hip pitch, knee and ankle pitch (rad, about +y) that put the ankle at (x, z) from the hip (z < 0) with the knee
    forward and the sole flat. ValueError beyond ``REACH`` of the leg's length."""
    d = math.hypot(x, z)
    if d > REACH * (THIGH + SHANK) or d <= abs(THIGH - SHANK):
        raise ValueError(f"the ankle at ({x:.3f}, {z:.3f}) m from the hip is out of the leg's reach")
    knee = math.pi - math.acos((THIGH ** 2 + SHANK ** 2 - d * d) / (2 * THIGH * SHANK))
    hip = math.atan2(-x, -z) - math.acos((THIGH ** 2 + d * d - SHANK ** 2) / (2 * THIGH * d))
    return hip, knee, -(hip + knee)


class SwingModel:
    """Model I in DART with both legs in the sagittal plane, both soles flat, the base translated only."""

    def __init__(self, robot):
        self.robot = robot
        self.skel = robot.skel
        self.bodies = [self.skel.getBodyNode(i) for i in range(self.skel.getNumBodyNodes())]
        self.mass = sum(b.getMass() for b in self.bodies)
        self.n = self.skel.getNumDofs()
        self.dof = {name: 6 + i for i, name in enumerate(robot.joint_names)}

    def positions(self, base: tuple[float, float], swing: tuple[float, float], stance: tuple[float, float]) -> np.ndarray:
        """q with the pelvis (upright) at base = (x, z) and the left (swing) and right (stance) sole centres at
        (x, height above the ground), all in m."""
        q = np.zeros(self.n)
        q[3], q[5] = base
        for side, (x, z) in (("left", swing), ("right", stance)):
            h, k, a = leg_ik(x - base[0] - SOLE_AHEAD, z + ANKLE_HEIGHT - base[1])
            q[self.dof[f"{side}_hip_pitch"]], q[self.dof[f"{side}_knee_pitch"]] = h, k
            q[self.dof[f"{side}_ankle_pitch"]] = a
        return q

    def com(self, q: np.ndarray) -> np.ndarray:
        self.skel.setPositions(q)
        return np.asarray(self.skel.getCOM())

    def pose_for_com(self, com_xz: tuple[float, float], swing, stance, guess: tuple[float, float]) -> np.ndarray:
        """q whose CoM is at com_xz (m), by Newton's method on the pelvis position (finite-difference Jacobian)."""
        b = np.array(guess, dtype=float)
        target = np.asarray(com_xz, dtype=float)
        for _ in range(20):
            c = self.com(self.positions(tuple(b), swing, stance))[[0, 2]]
            err = target - c
            if np.abs(err).max() < 1e-12:
                break
            J = np.empty((2, 2))
            for j in range(2):
                d = np.zeros(2)
                d[j] = 1e-6
                J[:, j] = (self.com(self.positions(tuple(b + d), swing, stance))[[0, 2]] - c) / 1e-6
            b = b + np.linalg.solve(J, err)
        return self.positions(tuple(b), swing, stance)

    def momentum(self, q: np.ndarray, dq: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The CoM, the linear momentum P and the centroidal angular momentum L_c (kg m^2/s) at (q, dq)."""
        self.skel.setPositions(q)
        self.skel.setVelocities(dq)
        c = np.asarray(self.skel.getCOM())
        P, L = np.zeros(3), np.zeros(3)
        for b in self.bodies:
            m, r, v = b.getMass(), np.asarray(b.getCOM()), np.asarray(b.getCOMLinearVelocity())
            R = np.asarray(b.getWorldTransform().rotation())
            P += m * v
            L += m * np.cross(r - c, v) + R @ np.asarray(b.getInertia().getMoment()) @ R.T @ np.asarray(b.getAngularVelocity())
        return c, P, L

    def standing_base(self, com_height: float) -> tuple[float, float]:
        """The pelvis position at which the CoM is at (0, com_height) with both soles flat under the hips."""
        q = self.pose_for_com((0.0, com_height), (0.0, 0.0), (0.0, 0.0), (0.0, com_height - 0.1))
        return float(q[3]), float(q[5])

    def hat_momentum_per_rate(self, com_height: float) -> float:
        """d L_c,y / d(torso pitch rate) at the standing posture, kg m^2 (the centroidal momentum matrix's column)."""
        q = self.positions(self.standing_base(com_height), (0.0, 0.0), (0.0, 0.0))
        dq = np.zeros(self.n)
        dq[self.dof["torso_pitch"]] = 1.0
        return float(self.momentum(q, dq)[2][1])


def swing_path(distance: float, step_time: float, clearance: float):
    """A steady step in the world: the stance sole centre at x = 0, the swing sole's rest to rest from -D/2 to +D/2
    along a quintic at height clearance sin^2(pi s), the CoM from -D/4 to +D/4 at the constant speed D / (2 T).
    Returns t -> (CoM x, swing sole (x, z), stance sole (x, z))."""
    speed = distance / (2.0 * step_time)

    def at(t: float):
        s = t / step_time
        x = distance * (10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5) - distance / 2
        return -distance / 4 + speed * t, (x, clearance * math.sin(math.pi * s) ** 2), (0.0, 0.0)
    return at


HOLDS = ("com", "pelvis")  # what moves on a line at constant speed and height while the legs swing


def swing_pose(model: SwingModel, distance: float, step_time: float, com_height: float, clearance: float = 0.05,
               hold: str = "com"):
    """t -> q along one steady step (``swing_path``). ``hold``: "com" moves the CoM on its line at constant height
    (the GAF the paper's controller commands: no horizontal force from the swing), "pelvis" moves the pelvis on the
    line of its standing pose (the rest of the body does not react; the ground supplies the swing leg's momentum as
    friction). ValueError when a sole is out of reach."""
    if hold not in HOLDS:
        raise ValueError(f"hold must be one of {HOLDS}, not {hold!r}")
    at = swing_path(distance, step_time, clearance)
    base0 = model.standing_base(com_height)
    base = list(base0)

    def pose(t: float) -> np.ndarray:
        cx, sw, st = at(t)
        if hold == "pelvis":
            return model.positions((base0[0] + cx, base0[1]), sw, st)
        q = model.pose_for_com((cx, com_height), sw, st, tuple(base))
        base[:] = q[3], q[5]
        return q
    return pose


def swing_trajectory(model: SwingModel, distance: float, step_time: float, com_height: float, clearance: float = 0.05,
                     samples: int = 60, hold: str = "com") -> dict[str, np.ndarray]:
    """t, the CoM, dL_c/dt (N m) and dP/dt (N) over one steady step (``swing_pose``), by central differences of the
    momenta, whose velocities are central differences of the positions."""
    pose = swing_pose(model, distance, step_time, com_height, clearance, hold)
    h = FD_STEP

    def state(t: float):
        qm, q0, qp = pose(t - h), pose(t), pose(t + h)
        return q0, (qp - qm) / (2 * h)

    ts = np.linspace(0.0, step_time, samples + 1)
    com, Ldot, Pdot = [], [], []
    for t in ts:
        com.append(model.com(pose(t)))
        _, P_m, L_m = model.momentum(*state(t - h))
        _, P_p, L_p = model.momentum(*state(t + h))
        Ldot.append((L_p - L_m) / (2 * h))
        Pdot.append((P_p - P_m) / (2 * h))
    return {"t": ts, "com": np.array(com), "Ldot": np.array(Ldot), "Pdot": np.array(Pdot)}


def cop_offset(tr: dict[str, np.ndarray], mass: float) -> np.ndarray:
    """How far (x, y; m) the swing moves the centre of pressure from where the CoM's straight, steady path puts it,
    on flat ground with the robot's weight as the normal force (bounded where the actual normal force dips, which
    ``normal_force`` reports).

    The moment balance about the CoM, (p - c) x F = dL_c/dt with F = dP/dt + M g e_z the ground force and p_z = 0,
    gives p_x = c_x - (c_z F_x + Ldot_c,y) / F_z and p_y = c_y + (Ldot_c,x - c_z F_y) / F_z. The CoM's straight
    path (the line between its positions at the step's start and end, at constant speed) needs F_x = F_y = 0 and
    p = c_line: on the LIPM that is the part its own ZMP takes. What the swing adds is therefore
    (c - c_line) - (c_z F_h + e_z x Ldot_c ...) / (M g): the CoM's deviation from its line (with the pelvis held, the
    leg's own weight moving; zero with the CoM held) and the dynamic moment. Zero when nothing accelerates."""
    c, Ld, Pd, t = tr["com"], tr["Ldot"], tr["Pdot"], tr["t"]
    mg = mass * G
    s = ((t - t[0]) / (t[-1] - t[0]))[:, None]
    line = c[0, :2] + s * (c[-1, :2] - c[0, :2])
    dev = c[:, :2] - line
    return np.stack([dev[:, 0] - (c[:, 2] * Pd[:, 0] + Ld[:, 1]) / mg,
                     dev[:, 1] + (Ld[:, 0] - c[:, 2] * Pd[:, 1]) / mg], axis=1)


def normal_force(tr: dict[str, np.ndarray], mass: float) -> np.ndarray:
    """The ground's normal force over the weight, (dP_z/dt + M g) / (M g): below 0 the ground would have to pull."""
    return (tr["Pdot"][:, 2] + mass * G) / (mass * G)


@dataclass
class SwingBudget:
    """What one steady step asks of the stance sole (SI units)."""

    distance: float  # m, the swing sole's ground distance (twice the step length)
    step_time: float  # s
    speed: float  # m/s
    peak_acceleration: float  # m/s^2, the swing sole's (quintic: 5.77 D / T^2)
    cop_forward: float  # m, the largest forward centre-of-pressure shift the swing asks (``cop_offset``'s x)
    cop_backward: float  # m, the largest backward one (>= 0)
    cop_lateral: float  # m, the largest |dp_y|
    yaw: float  # N m, the largest |Ldot_c,z|
    horizontal: float  # 1, the largest |horizontal ground force| over the weight (the friction the ground must give)
    normal_min: float  # 1, the smallest normal force / weight
    hat_pitch: float  # rad, the torso-pitch excursion (peak to peak) that would cancel Ldot_c,y

    @property
    def cop_span(self) -> float:
        return self.cop_forward + self.cop_backward


def swing_budget(model: SwingModel, distance: float, step_time: float, com_height: float, clearance: float = 0.05,
                 samples: int = 60, hold: str = "com") -> SwingBudget:
    """The stance sole's budget for one steady step (module docstring, ``swing_trajectory``)."""
    tr = swing_trajectory(model, distance, step_time, com_height, clearance, samples, hold)
    dp_x, dp_y = cop_offset(tr, model.mass).T
    mg = model.mass * G
    horizontal = np.hypot(tr["Pdot"][:, 0], tr["Pdot"][:, 1]) / mg
    # the torso pitch rate that cancels L_c,y: theta' = -(L_c,y(t) - L_c,y(0)) / A, integrated (trapezoid)
    ly = np.concatenate([[0.0], np.cumsum(0.5 * (tr["Ldot"][1:, 1] + tr["Ldot"][:-1, 1]) * np.diff(tr["t"]))])
    rate = -ly / model.hat_momentum_per_rate(com_height)
    theta = np.concatenate([[0.0], np.cumsum(0.5 * (rate[1:] + rate[:-1]) * np.diff(tr["t"]))])
    return SwingBudget(distance, step_time, distance / (2 * step_time), QUINTIC_PEAK * distance / step_time ** 2,
                       float(max(dp_x.max(), 0.0)), float(max(-dp_x.min(), 0.0)), float(np.abs(dp_y).max()),
                       float(np.abs(tr["Ldot"][:, 2]).max()), float(horizontal.max()), float(normal_force(tr, model.mass).min()),
                       float(theta.max() - theta.min()))


# ---------------------------------------------------------------------------------------------------------------------
# The tables ``make evaluation`` writes (data/studies/feasibility_*.csv) and their figure
# ---------------------------------------------------------------------------------------------------------------------

ROOT = Path(__file__).resolve().parents[2]  # the repository
CONFIG = "configs/push_walking_stepping.yaml"  # the pushes, the CoM height and the model come from it
# push_walking_stepping's CoM height before outward_schedule_search (0.67 m since), at which the committed tables were
# computed; the point-mass bound and the swing budgets move little with it (omega 3.77 against 3.83 1/s)
CONFIG_SET = ("scenario.com_height=0.6909",)
STEP_TIMES = (0.2, 0.25, 0.3)  # s
MAX_STEPS = (0.5, 0.6, 0.7)  # m, the reach a placement may use (the leg is 0.64 m + 0.06 m of ankle)
DISTANCES = (0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.05, 1.2)  # m, the swing sole's ground distance over one step
N_OFFSETS = 16  # schedule offsets over one stride, as push_offsets
SPEEDS = tuple(round(0.4 + 0.1 * k, 1) for k in range(12))  # m/s, Fig. 12's references (speed_reference)
SPEED_STEP_TIMES = (0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6)  # s, the steady gaits tried at each speed
SOLE_HALF = SOLE_LENGTH / 2  # m, half the paper's 0.15 m sole: the centre of pressure's room either way from its centre


def lipm_table(cfg):
    """The point-mass bound over ``STEP_TIMES`` x ``MAX_STEPS``: schedules survived of ``N_OFFSETS``, the longest
    step and swing they used."""
    import pandas as pd

    p = cfg.scenario
    pushes = [(q.start, q.duration, np.asarray(q.force[:2], dtype=float)) for q in p.pushes]
    rows = []
    for T in STEP_TIMES:
        for L in MAX_STEPS:
            survived, step, swing = 0, 0.0, 0.0
            for o in schedule_offsets(T, N_OFFSETS):
                run = lipm_schedule([(s + o, d, f) for s, d, f in pushes], step_time=T, max_step=L,
                                    com_height=p.com_height, mass=PAPER_MASSES[cfg.model],
                                    speed=float(cfg.initial.com_velocity[0]),
                                    width=2 * cfg.initial.feet_y, duration=cfg.duration)
                if run.survived:
                    survived += 1
                    step = max(step, run.longest_step)
                    swing = max(swing, max(run.swings))
            rows.append({"step_time_s": T, "max_step_m": L, "survived": survived, "offsets": N_OFFSETS,
                         "longest_step_m": round(step, 4), "longest_swing_m": round(swing, 4)})
    return pd.DataFrame(rows)

def swing_table(model: SwingModel, com_height: float):
    """``swing_budget`` over ``STEP_TIMES`` x ``DISTANCES`` x ``HOLDS`` (a row per case; NaN when out of reach)."""
    import pandas as pd

    rows = []
    for hold in HOLDS:
        for T in STEP_TIMES:
            for D in DISTANCES:
                row = {"hold": hold, "step_time_s": T, "distance_m": D, "speed_m_s": D / (2 * T),
                       "peak_acceleration_m_s2": round(QUINTIC_PEAK * D / T ** 2, 3)}
                try:
                    b = swing_budget(model, D, T, com_height, hold=hold)
                    row.update(cop_forward_m=b.cop_forward, cop_backward_m=b.cop_backward, cop_lateral_m=b.cop_lateral,
                               yaw_n_m=b.yaw, horizontal_per_weight=b.horizontal, normal_min=b.normal_min, hat_pitch_rad=b.hat_pitch)
                except ValueError:  # a sole out of reach
                    row.update(cop_forward_m=np.nan, cop_backward_m=np.nan, cop_lateral_m=np.nan, yaw_n_m=np.nan,
                               horizontal_per_weight=np.nan, normal_min=np.nan, hat_pitch_rad=np.nan)
                rows.append(row)
    return pd.DataFrame(rows).round(4)


def speed_table(model: SwingModel, com_height: float):
    """For each of ``SPEEDS``: the steady gait (D = 2 v T) over ``SPEED_STEP_TIMES`` whose swing asks the least CoP
    shift, per hold (NaN when every step time puts a sole out of reach), and whether the pelvis-held one fits the
    sole's room (``SOLE_HALF``)."""
    import pandas as pd

    rows = []
    for v in SPEEDS:
        row = {"speed_m_s": v}
        for hold in HOLDS:
            best = (np.nan, np.nan)  # (the least shift, its step time); NaN while no step time is in reach
            for T in SPEED_STEP_TIMES:
                try:
                    b = swing_budget(model, 2 * v * T, T, com_height, hold=hold)
                except ValueError:
                    continue
                shift = max(b.cop_forward, b.cop_backward)
                if math.isnan(best[0]) or shift < best[0]:
                    best = (shift, T)
            row[f"cop_{hold}_m"], row[f"step_time_{hold}_s"] = best
        row["fits_pelvis_held"] = bool(row["cop_pelvis_m"] <= SOLE_HALF)
        rows.append(row)
    return pd.DataFrame(rows).round(4)


def figure(swing, lipm, out):
    """The swing's centre-of-pressure demand against the swing distance, one line per step time and hold, with the
    sole's room and the swing distances the point-mass bound used; not drawn again from the same tables."""
    from repro.rendered import cached_figure

    return cached_figure(out, {"swing": swing.to_csv(), "lipm": lipm.to_csv()}, lambda o: _draw(swing, lipm, o))


def _draw(swing, lipm, out):
    from repro.plots.common import new_figure, save_png

    fig = new_figure(3.5, 2.6)
    ax = fig.add_subplot(1, 1, 1)
    colours = {T: f"C{i}" for i, T in enumerate(STEP_TIMES)}
    for (hold, T), g in swing.groupby(["hold", "step_time_s"], sort=False):
        span = np.maximum(g.cop_forward_m, g.cop_backward_m)
        ax.plot(g.distance_m, span, marker="o" if hold == "pelvis" else "s", ms=3, lw=0.8, color=colours[T],
                ls="-" if hold == "pelvis" else "--", label=f"T = {T:g} s, {hold} held")
    ax.axhline(SOLE_HALF, color="black", lw=0.8)
    ax.text(DISTANCES[0], SOLE_HALF * 1.08, "half the sole (0.075 m)", fontsize=6)
    used = lipm[lipm.survived == lipm.offsets]
    for i, (_, r) in enumerate(used.drop_duplicates("longest_swing_m").iterrows()):
        ax.axvline(r.longest_swing_m, color=colours[r.step_time_s], lw=0.6, ls=":",
                   label="longest swing, point-mass bound (16/16)" if i == 0 else None)
    ax.set_yscale("log")
    ax.set_xlabel("swing sole's ground distance in one step, D [m]")
    ax.set_ylabel("largest CoP shift the swing asks [m]")
    ax.legend(fontsize=5, ncol=2)
    return save_png(fig, out)
