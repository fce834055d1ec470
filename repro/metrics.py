"""The acceptance numbers of each scenario, computed from a trace and its meta (never typed in).

A scenario's ``ScenarioMetrics`` is the paper's claim for that figure and a function
``compute(trace, meta) -> list[Metric]``, made with ``@claims(claim=...)`` and named by the
scenario's registry entry (``repro.scenarios``). ``repro.assess.assess(trace, meta)`` gives an
``Assessment``: the claim, the numbers, and a verdict in the spirit of ReScience's [Re] label.

Each criterion is one of two kinds:

- a **claim** (``sanity=False``): something the paper's figure says that would be false if the
  figure were wrong (the CoM height follows its sinusoid, the robot survives the pushes, the speed
  follows its reference, the ground realises the commanded forces). Only claims make the verdict:
  ``reproduced`` when every claim holds, ``not reproduced`` when the run did not complete or no
  claim holds, ``partly reproduced`` in between;
- a **sanity check** of the simulation (``sanity=True``): Newton's law on the trace, the energy
  book, the measured ZMP inside the support polygon (which corner springs, pushing only, cannot
  violate). They test DART and the logging, not the controller, and are reported beside the verdict.

The paper states no numbers for any figure. Each threshold is fixed from the paper and physics
before the runs, with its reason written next to it.

The generic measurements below (support polygon, Newton check, tracking) work on any trace of
shared/CONTRACT.md, so every scenario's function is a few lines of them.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import Callable

import numpy as np
import pandas as pd

from repro.control.rotations import matrix_from_rpy
from repro.control.support import convex_hull, inside_polygon
from repro.measure import G, Metric, _sole_offsets, sole_corners  # noqa: F401 (part of this module's API)

ZMP_INSIDE_TOL = 1e-3  # m: far above the 0.5 ms lag between the logged contact forces and the logged
#                        sole pose (um), far below the 50 mm half-width of a sole
NEWTON_WINDOW = 0.1  # s

VERDICTS = ("reproduced", "partly reproduced", "not reproduced", "not assessed", "not a paper figure")


@dataclass(frozen=True)
class Assessment:
    scenario: str
    claim: str  # empty when the scenario has no metrics function
    metrics: list[Metric] = field(default_factory=list)
    paper_figure: bool = True  # False: a project experiment (no paper verdict: ``verdict`` is "not a paper figure")

    @property
    def assessed(self) -> bool:
        return bool(self.claim)

    @property
    def criteria(self) -> list[Metric]:
        """Every metric with a criterion: the claims and the sanity checks."""
        return [m for m in self.metrics if m.passed is not None]

    @property
    def claims(self) -> list[Metric]:
        """The criteria that are the paper's claims (they make the verdict)."""
        return [m for m in self.criteria if not m.sanity]

    @property
    def sanity_checks(self) -> list[Metric]:
        return [m for m in self.criteria if m.sanity]

    @property
    def verdict(self) -> str:
        """From the claims only (module docstring); the sanity checks are reported beside it."""
        if not self.paper_figure:
            return "not a paper figure"
        checks = self.claims
        if any(m.essential and m.passed is False for m in checks):
            return "not reproduced"
        if not self.assessed or not checks:
            return "not assessed"
        if all(m.passed for m in checks):
            return "reproduced"
        return "not reproduced" if not any(m.passed for m in checks if not m.essential) else "partly reproduced"


@dataclass(frozen=True)
class ScenarioMetrics:
    claim: str | Callable[[dict], str]  # or claim(meta), when one scenario type serves several figures
    compute: Callable[..., list[Metric]]  # compute(trace, meta[, variants])
    variants: Callable[[dict], dict[str, list[str]]] | None = None  # extra runs a claim needs: {name: --set list}
    paper_figure: bool = True  # False: a project experiment, reported without a paper verdict


def claims(claim, variants=None, paper_figure: bool = True):
    """Decorator: ``compute(trace, meta[, variants])`` gets ``compute.scenario_metrics``, the ``ScenarioMetrics`` a
    scenario's registry entry (``repro.scenarios``) names.

    ``variants(config) -> {name: [--set overrides]}`` names the extra runs of the same config whose
    traces ``compute`` receives as ``variants={name: (trace, meta)}``.
    """
    def wrap(fn):
        fn.scenario_metrics = ScenarioMetrics(claim, fn, variants, paper_figure)
        return fn
    return wrap


# --- generic measurements ------------------------------------------------------------------------
def zmp_inside_fraction(trace: pd.DataFrame, model: str = "model_i", tol: float = ZMP_INSIDE_TOL) -> tuple[float, float]:
    """Fraction of rows whose measured ZMP lies in the support polygon, and the worst outside distance (m).

    Support polygon: convex hull of the sole corners of the feet in contact (``*foot_contact``),
    Sec. III-B. A row with no ZMP (flight, NaN) counts as outside.
    """
    corners = {s: sole_corners(trace, s, model) for s in ("left", "right")}
    contact = {s: trace[f"{s[0]}foot_contact"].to_numpy() > 0.5 for s in ("left", "right")}
    zmp = trace[["zmp_x", "zmp_y"]].to_numpy()
    inside = np.zeros(len(trace), dtype=bool)
    worst = 0.0
    for i in range(len(trace)):
        pts = [corners[s][i, :, :2] for s in corners if contact[s][i]]
        if not pts or not np.all(np.isfinite(zmp[i])):
            continue
        hull = convex_hull(np.vstack(pts))
        inside[i] = inside_polygon(zmp[i], hull, tol)
        if not inside[i]:
            worst = max(worst, _distance_outside(zmp[i], hull))
    return float(inside.mean()) if len(trace) else float("nan"), worst


def _distance_outside(p: np.ndarray, hull: np.ndarray) -> float:
    from repro.control.support import project_to_polygon

    return float(np.linalg.norm(project_to_polygon(p, hull) - p))


def newton_residual(trace: pd.DataFrame, mass: float, log_period: float, window: float = NEWTON_WINDOW) -> tuple[float, float]:
    """Worst Newton-law residual over consecutive windows, relative to the weight impulse, and its start time.

    r = |M (v_C(t + T) - v_C(t)) - sum_k (f_grf,k + f_push,k) dt_log - M g T| / (M |g| T)

    with T = ``window`` (s), g = [0, 0, -9.81] m/s^2 and the sum over the rows in (t, t + T]:
    ``grf_*`` and ``push_*`` are means over the log period ending at each row's t, so their
    integral is exactly sum * log_period. Zero for a trace that obeys M r_C'' = f_grf + f_push + M g.
    """
    n = max(1, int(round(window / log_period)))
    v = trace[["com_vx", "com_vy", "com_vz"]].to_numpy()
    f = trace[["grf_x", "grf_y", "grf_z"]].to_numpy() + trace[["push_x", "push_y", "push_z"]].to_numpy()
    t = trace["t"].to_numpy()
    g = np.array([0.0, 0.0, -G])
    worst, when = 0.0, float("nan")
    for i in range(0, len(trace) - n, n):
        impulse = f[i + 1:i + n + 1].sum(axis=0) * log_period + mass * g * (t[i + n] - t[i])
        r = np.linalg.norm(mass * (v[i + n] - v[i]) - impulse) / (mass * G * (t[i + n] - t[i]))
        if not np.isfinite(r):
            return float("nan"), float(t[i])
        if r > worst:
            worst, when = float(r), float(t[i])
    return worst, when


def correlation(a: pd.Series, b: pd.Series) -> float:
    """Pearson correlation of two columns (NaN when either is constant or missing)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if len(a) < 2 or not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))) or a.std() == 0 or b.std() == 0:
        return float("nan")
    return float(np.corrcoef(a, b)[0, 1])


def rms(x) -> float:
    x = np.asarray(x, dtype=float)
    return float(np.sqrt(np.mean(x * x))) if len(x) else float("nan")


# --- does the ground realise what the controller commands? --------------------------------------
# Two claims every figure of the paper makes (Sec. III: the GAF and the ZMP are produced by the
# contact forces the controller distributes), checked on the trace's commanded-force columns
# (``zmp_*_cmd``, ``gaf_*_cmd``: repro.control.distribution.COMMAND_COLUMNS).
ZMP_CMD_RMS = 0.02  # m: RMS distance of the measured ZMP from the ZMP of the commanded forces. 2 cm is
#                     20 % of the sole's 0.10 m width and 13 % of its 0.15 m length: a controller whose
#                     forces reach the ground moves the CoP where it asks, up to the corner springs'
#                     own dynamics (measured in the squat: 0.3 cm); one whose forces do not, misses by
#                     a fraction of the sole.
GAF_CONSTANT = 1e-3  # N: a commanded change below this is a constant command (rounding in a synthetic trace)
GAF_WINDOW = 0.02  # s: both sides averaged over 20 ms windows (4 log rows, 20 control ticks)
GAF_REALISED = 0.5  # RMS |measured - commanded reaction| <= this x RMS |commanded - its mean|: the
#                     ground follows at least half of what the command changes. A command that does
#                     not reach the ground (a constant reaction) scores 1; the lowest layer on a point
#                     mass (eq. 5, M r_C'' = f_P's reaction) scores 0.


def zmp_command_error(trace: pd.DataFrame) -> tuple[float, int]:
    """RMS over rows of |measured ZMP - ZMP of the commanded forces| (m), and the rows compared (both finite)."""
    if "zmp_x_cmd" not in trace.columns:
        return float("nan"), 0
    d = np.hypot(trace.zmp_x - trace.zmp_x_cmd, trace.zmp_y - trace.zmp_y_cmd).to_numpy()
    d = d[np.isfinite(d)]
    return (rms(d) if len(d) else float("nan")), int(len(d))


def gaf_realisation(trace: pd.DataFrame, mass: float, log_period: float, window: float = GAF_WINDOW) -> tuple[float, float, float]:
    """How well the ground realises the commanded ground reaction: (e / s, e, s), e and s in N.

    Over consecutive windows of ``window`` s, the measured reaction is the one the CoM's motion
    shows, M (v_C(t + T) - v_C(t)) / T - M g - mean push (Newton, from ``com_v*`` and ``push_*``),
    and the commanded one the mean of ``gaf_*_cmd`` over the rows that start the window's control
    periods (each row's command acts until the next). e = RMS |measured - commanded| and s = RMS
    |commanded - its mean over the windows|; e / s is 0 for a constant command (s <= GAF_CONSTANT) met to
    GAF_CONSTANT, inf when missed.
    NaN without the columns or with a NaN command.
    """
    if "gaf_x_cmd" not in trace.columns or len(trace) < 3:
        return float("nan"), float("nan"), float("nan")
    n = max(1, int(round(window / log_period)))
    v = trace[["com_vx", "com_vy", "com_vz"]].to_numpy()
    push = trace[["push_x", "push_y", "push_z"]].to_numpy()
    cmd = trace[["gaf_x_cmd", "gaf_y_cmd", "gaf_z_cmd"]].to_numpy()
    t = trace.t.to_numpy()
    g = np.array([0.0, 0.0, -G])
    meas, com = [], []
    for i in range(0, len(trace) - n, n):
        T = t[i + n] - t[i]
        meas.append(mass * (v[i + n] - v[i]) / T - mass * g - push[i + 1:i + n + 1].mean(axis=0))
        com.append(cmd[i:i + n].mean(axis=0))
    meas, com = np.array(meas), np.array(com)
    if not len(com) or not np.all(np.isfinite(com)) or not np.all(np.isfinite(meas)):
        return float("nan"), float("nan"), float("nan")
    e = rms(np.linalg.norm(meas - com, axis=1))
    s = rms(np.linalg.norm(com - com.mean(axis=0), axis=1))
    if s > GAF_CONSTANT:
        return e / s, e, s
    return (0.0 if e <= GAF_CONSTANT else float("inf")), e, s  # a constant command: realised only exactly


def command_metrics(trace: pd.DataFrame, meta: dict, t0: float = 0.0) -> list[Metric]:
    """The two claims that the ground realises the command (ZMP_CMD_RMS, GAF_REALISED), over t >= t0."""
    w = trace[trace.t >= t0 - 1e-9]
    z, n = zmp_command_error(w)
    ratio, e, s = gaf_realisation(w, meta["total_mass"], meta["log_period"])
    return [
        Metric("measured ZMP vs ZMP of the commanded contact forces, RMS", z, "m", f"<= {ZMP_CMD_RMS:g} m",
               _passed(z, z <= ZMP_CMD_RMS), f"{n} rows with both, from t = {t0:g} s"),
        Metric("ground reaction: RMS error / RMS commanded change", ratio, "", f"<= {GAF_REALISED:g}",
               _passed(ratio, ratio <= GAF_REALISED),
               f"measured M (r_C'' - g) less the push against the commanded -sum f_S over {1e3 * GAF_WINDOW:g} ms windows "
               f"from t = {t0:g} s: error {e:.3g} N RMS, commanded change {s:.3g} N RMS"),
    ]


def max_horizontal_com_error(trace: pd.DataFrame) -> tuple[float, float]:
    """max_t |(x_C, y_C) - (x_C,des, y_C,des)| (m) and when it happened (NaN references count as failures)."""
    e = np.hypot(trace.com_x - trace.com_x_des, trace.com_y - trace.com_y_des).to_numpy()
    if not len(e):
        return float("nan"), float("nan")
    if np.isnan(e).any():
        i = int(np.flatnonzero(np.isnan(e))[0])
        return float("nan"), float(trace.t.iloc[i])
    i = int(np.argmax(e))
    return float(e[i]), float(trace.t.iloc[i])


def run_metrics(trace: pd.DataFrame, meta: dict, min_duration: float) -> list[Metric]:
    """Status check (first, as the verdict expects) and the informational ticks and wall time."""
    ok = meta["status"] == "ok" and meta["t_end"] >= min_duration - 1e-9
    note = meta.get("fall_reason") or ""
    status = Metric(f"run completed (status {meta['status']})", meta["t_end"], "s", f"status ok for >= {min_duration:g} s", ok, note,
                    essential=True)
    ticks = int(round(meta["t_end"] / meta["control_period"])) + 1
    wall = float(meta.get("wall_time_s", float("nan")))
    return [status,
            Metric("control ticks", ticks, ""),
            Metric("wall time", wall, "s", note=f"{meta['t_end'] / wall:.2f} x real time" if wall > 0 else "", volatile=True),
            *energy_metrics(trace),
            *torque_metrics(meta),
            *joint_limit_metrics(trace, meta),
            *_passivity_metrics(trace, meta),
            ]


def torque_metrics(meta: dict) -> list[Metric]:
    """Informational: the largest peak applied torque relative to its joint's URDF effort (meta's ``peak_torque`` and
    ``torque_effort``, N m), and whether the applied torques were clamped (``sim.torque_limits``, ``perturb.torque_limit_scale``).
    Empty for a meta written before the effort was recorded."""
    peak, effort = meta.get("peak_torque"), meta.get("torque_effort")
    if not peak or not effort:
        return []
    joint = max(peak, key=lambda n: peak[n] / effort[n])
    limit = meta.get("torque_limit")
    how = (f"clamped to {limit[joint]:.4g} N m there" if limit else "no clamp (the URDF effort is not enforced unless sim.torque_limits)")
    return [Metric("peak joint torque / URDF effort", peak[joint] / effort[joint], "1",
                   note=f"{joint}: {peak[joint]:.4g} of {effort[joint]:.4g} N m; {how}")]


AT_LIMIT = 0.02  # rad: a joint this close to a bound of its URDF range counts as at its limit


@lru_cache(maxsize=None)
def urdf_limits(model: str) -> dict[str, tuple[float, float]]:
    """{joint: (lower, upper)} (rad) of the revolute joints of the model's URDF (``repro.model.robot.MODELS``; {} for an
    unknown model)."""
    import xml.etree.ElementTree as ET

    from repro.model.robot import MODELS

    path = MODELS.get(model)
    if path is None or not path.is_file():
        return {}
    out = {}
    for j in ET.parse(path).getroot().iter("joint"):
        lim = j.find("limit")
        if j.get("type") == "revolute" and lim is not None and lim.get("lower") is not None:
            out[j.get("name")] = (float(lim.get("lower")), float(lim.get("upper")))
    return out


def joint_limit_metrics(trace: pd.DataFrame, meta: dict) -> list[Metric]:
    """Informational: the share (%) of the trace's rows with some joint within AT_LIMIT of a bound of its URDF range
    (DART enforces the ranges; the paper disregards them, Sec. V-C), and the joint most often there. Empty without the
    model's ranges or the trace's ``q_<joint>`` columns."""
    limits = urdf_limits(str(meta.get("config", {}).get("model", "")))
    cols = {n: "q_" + n for n in limits if "q_" + n in trace.columns}
    if not cols or not len(trace):
        return []
    at = {n: ((trace[c] <= limits[n][0] + AT_LIMIT) | (trace[c] >= limits[n][1] - AT_LIMIT)).to_numpy() for n, c in cols.items()}
    share = {n: 100.0 * float(a.mean()) for n, a in at.items()}
    most = max(share, key=share.get)
    where = f"most often {most}, {share[most]:.1f} % of the rows" if share[most] > 0 else "none of them"
    return [Metric("rows with a joint at its position limit", 100.0 * float(np.any(list(at.values()), axis=0).mean()), "%",
                   note=f"within {AT_LIMIT:g} rad of its URDF range (enforced by DART; the paper disregards joint limits); "
                        + where)]


def _passivity_metrics(trace: pd.DataFrame, meta: dict) -> list[Metric]:
    """The passivity certificate (repro.passivity), a claim of Sec. II-III, for every scenario."""
    from repro.passivity import passivity_metrics

    return passivity_metrics(trace, meta)


ENERGY_RESIDUAL = 0.01  # max |E(t) - E(0) - W(t)| over the run, relative to the energy flow


def energy_residual(trace: pd.DataFrame) -> tuple[float, float, float]:
    """(max |E(t) - E(0) - W(t)| in J, its time in s, the energy flow at the end in J), repro.sim.energy.

    NaN when the trace has no energy columns or the contact work is not known (DART's contact).
    """
    cols = ("energy_change", "work_joints", "work_contact", "work_push", "work_flow")
    if any(c not in trace.columns for c in cols) or not len(trace) or trace.work_contact.isna().all():
        return float("nan"), float("nan"), float("nan")
    r = (trace.energy_change - (trace.work_joints + trace.work_contact + trace.work_push)).abs()
    i = int(r.to_numpy().argmax())
    return float(r.iloc[i]), float(trace.t.iloc[i]), float(trace.work_flow.iloc[-1])


def energy_metrics(trace: pd.DataFrame) -> list[Metric]:
    """Energy bookkeeping: the work done on the robot against its energy change (repro.sim.energy)."""
    res, t_res, flow = energy_residual(trace)
    if not np.isfinite(res):
        if "energy_change" in trace.columns:
            return [Metric("energy balance", float("nan"), "%", note="not checked: DART's contact solver does work the book does not see")]
        return []
    ratio = res / flow if flow > 0 else float("nan")
    return [Metric("energy balance: max residual / energy flow", 100 * ratio, "%", f"<= {100 * ENERGY_RESIDUAL:g} %",
                   _passed(ratio, ratio <= ENERGY_RESIDUAL),
                   f"residual E(t) - E(0) - W(t): {res:.3g} J at t = {t_res:.2f} s, of a {flow:.4g} J flow (what is not booked: DART's joint limits, integration error)",
                   sanity=True)]


def _zmp_note(trace: pd.DataFrame, worst_out: float) -> str:
    """Why rows count as outside: how far out at worst, and rows without a ZMP (flight, or a first step without contacts)."""
    parts = [f"worst outside by {1e3 * worst_out:.1f} mm"] if worst_out > 0 else []
    n_nan = int(trace.zmp_x.isna().sum())
    if n_nan:
        first = float(trace.t[trace.zmp_x.isna()].iloc[0])
        parts.append(f"{n_nan} row(s) without a ZMP, the first at t = {first:.3f} s")
    return "; ".join(parts)


def _passed(value: float, ok: bool) -> bool:
    return bool(np.isfinite(value) and ok)


# --- squat, Figs. 6-7 ----------------------------------------------------------------------------
# Thresholds, fixed before the runs (the paper shows plots and gives no numbers):
SQUAT_MIN_DURATION = 10.0  # s: five periods of the 0.5 Hz height reference
SQUAT_ZMP_INSIDE = 0.99  # fraction of rows (sanity: corner springs only push, so the CoP cannot leave the soles)
SQUAT_CORR = 0.9  # correlation of com_z and torso pitch with their references: for a sinusoid, a phase
#                   lag of at most 25.8 deg (cos 25.8 deg = 0.9) and no other shape
SQUAT_Z_RMS = 0.35  # RMS error of com_z / the reference amplitude: 3x what an ideal point mass gets from
#                     eq. 23 at the paper's gains (M = 75 kg, K_PC = 5000 N/m, K_DC = 500 N s/m, 0.5 Hz:
#                     |1 - (D s + K) / (M s^2 + D s + K)| / sqrt(2) = 11.5 %); the rest is the legs' and
#                     the HAT's inertia, which the controller does not model (no inertia matrix)
SQUAT_COM_XY = 0.03  # m, horizontal CoM error after the ramp: the CoM is regulated to the feet's centre;
#                      3 cm is a fifth of the 0.15 m sole, so the gCoM of Fig. 6 stays mid-support
SQUAT_NEWTON = 0.03  # relative Newton residual over 0.1 s windows (sanity)

SQUAT_CLAIM = (
    "Figs. 6-8 (Sec. V-B): with both feet on the ground, the CoM height follows a sinusoidal reference "
    "through the GAF (eq. 23), the torso pitch follows a sinusoid through eq. 24, the horizontal CoM is "
    "held at the centre of the feet (x_C = y_C = 0) and the ZMP, truncated to the support polygon, stays "
    "inside it; no feed-forward, a lower bound on f_zu prevents take-off. Fig. 8: the same on the full-body "
    "model II, the contact forces distributed to the whole body (the arm joints move). The paper shows the "
    "plots and gives no numbers."
)


@claims(claim=SQUAT_CLAIM)
def squat_metrics(trace: pd.DataFrame, meta: dict) -> list[Metric]:
    """The squat's acceptance numbers; tracking is measured after the references' fade-in ramp."""
    cfg = meta["config"]
    sc = cfg["scenario"]
    after = trace[trace.t >= sc["ramp"]]
    inside, worst_out = zmp_inside_fraction(trace, cfg["model"])
    corr_z = correlation(after.com_z, after.com_z_des)
    rms_z = rms(after.com_z - after.com_z_des) / sc["z_amplitude"]
    corr_p = correlation(after.torso_pitch, after.torso_pitch_des)
    exy, t_exy = max_horizontal_com_error(after)
    newton, t_newton = newton_residual(trace, meta["total_mass"], meta["log_period"])
    out = run_metrics(trace, meta, SQUAT_MIN_DURATION)
    out[1:1] = [
        Metric("com_z vs com_z_des correlation", corr_z, "", f"> {SQUAT_CORR:g}", _passed(corr_z, corr_z > SQUAT_CORR)),
        Metric("com_z RMS error / reference amplitude", 100 * rms_z, "%", f"< {100 * SQUAT_Z_RMS:g} %",
               _passed(rms_z, rms_z < SQUAT_Z_RMS), f"amplitude {1e3 * sc['z_amplitude']:g} mm"),
        Metric("torso pitch vs reference correlation", corr_p, "", f"> {SQUAT_CORR:g}", _passed(corr_p, corr_p > SQUAT_CORR)),
        Metric("max horizontal CoM error after the ramp", exy, "m", f"<= {SQUAT_COM_XY:g} m",
               _passed(exy, exy <= SQUAT_COM_XY), f"at t = {t_exy:.2f} s"),
        *command_metrics(trace, meta, sc["ramp"]),
        Metric("measured ZMP inside the support polygon", 100 * inside, "%", f">= {100 * SQUAT_ZMP_INSIDE:g} %",
               _passed(inside, inside >= SQUAT_ZMP_INSIDE), _zmp_note(trace, worst_out), sanity=True),
        Metric(f"Newton check, max over {NEWTON_WINDOW:g} s windows", 100 * newton, "%", f"<= {100 * SQUAT_NEWTON:g} %",
               _passed(newton, newton <= SQUAT_NEWTON), f"window from t = {t_newton:.2f} s", sanity=True),
    ]
    return out


# --- leg reach, Figs. 9-10 -----------------------------------------------------------------------
# Thresholds, fixed before the runs (the paper shows plots and gives no numbers):
REACH_REACHING = 20.0  # s of reaching after the lift: four periods of the 0.2 Hz targets
REACH_SETTLE = 0.5  # s after a phase starts before it is judged
REACH_SINGLE_SUPPORT = 0.99  # fraction of reaching rows on the support sole only: Fig. 9 balances on one foot
REACH_CORR = 0.9  # swing-sole vs target correlation, each axis: a phase lag of at most 25.8 deg
REACH_SWING_ERR = 0.02  # m, max swing-sole error, any axis: a fifth of the 0.10 m x amplitude of the targets
REACH_COM_OVER_SOLE = 0.05  # m, max horizontal CoM distance from the support sole's centre: half the sole's
#                             0.10 m width, so the gCoM stays over the sole the CoM is regulated to
REACH_ZMP_INSIDE = 0.99  # sanity (corner springs only push)
REACH_NEWTON = 0.03  # sanity

REACH_CLAIM = (
    "Figs. 9-10 (Sec. V-B): balancing on one foot, the other sole follows 0.2 Hz sinusoidal targets in x, y, z "
    "as floating points (eq. 14), while the horizontal CoM is regulated to the centre of the support sole and "
    "the CoM height is only damped (K_DC). The paper shows the plots and gives no numbers."
)


@claims(claim=REACH_CLAIM)
def reach_metrics(trace: pd.DataFrame, meta: dict) -> list[Metric]:
    """The reach's acceptance numbers: single support, swing tracking, CoM over the sole."""
    return _leg_reach_metrics(trace, meta, REACH_REACHING)


def _leg_reach_metrics(trace: pd.DataFrame, meta: dict, reaching_time: float) -> list[Metric]:
    """The leg reach's numbers (``reach_metrics``), the run judged complete after ``reaching_time`` s of reaching."""
    cfg = meta["config"]
    sc = cfg["scenario"]
    stance, swing = sc["support"][0], ("r" if sc["support"] == "left" else "l")
    t_reach = sc["shift_time"] + sc["lift_time"]
    reaching = trace[trace.t >= t_reach]
    single = ((reaching[f"{stance}foot_contact"] > 0.5) & (reaching[f"{swing}foot_contact"] < 0.5)).mean() if len(reaching) else np.nan
    judged = trace[trace.t >= t_reach + REACH_SETTLE]
    corr = {ax: correlation(judged[f"{swing}foot_{ax}"], judged[f"swing_{ax}_des"]) for ax in "xyz"}
    err = {ax: (judged[f"{swing}foot_{ax}"] - judged[f"swing_{ax}_des"]).abs().max() if len(judged) else np.nan for ax in "xyz"}
    ax_worst = max(err, key=lambda a: -np.inf if not np.isfinite(err[a]) else err[a])
    over = trace[trace.t >= sc["shift_time"] + REACH_SETTLE]
    d_sole = np.hypot(over.com_x - over[f"{stance}foot_x"], over.com_y - over[f"{stance}foot_y"])
    d_max = float(d_sole.max()) if len(d_sole) else np.nan
    inside, worst_out = zmp_inside_fraction(trace, cfg["model"])
    newton, t_newton = newton_residual(trace, meta["total_mass"], meta["log_period"])
    out = run_metrics(trace, meta, t_reach + reaching_time)
    out[1:1] = [
        Metric("reaching rows on the support sole only", 100 * single, "%", f">= {100 * REACH_SINGLE_SUPPORT:g} %",
               _passed(single, single >= REACH_SINGLE_SUPPORT), f"from t = {t_reach:g} s"),
        *[Metric(f"swing sole {ax} vs target correlation", corr[ax], "", f"> {REACH_CORR:g}", _passed(corr[ax], corr[ax] > REACH_CORR))
          for ax in "xyz"],
        Metric("max swing-sole error", float(err[ax_worst]), "m", f"< {REACH_SWING_ERR:g} m",
               _passed(err[ax_worst], err[ax_worst] < REACH_SWING_ERR), f"axis {ax_worst}, from t = {t_reach + REACH_SETTLE:g} s"),
        Metric("max horizontal CoM distance from the support sole's centre", d_max, "m", f"< {REACH_COM_OVER_SOLE:g} m",
               _passed(d_max, d_max < REACH_COM_OVER_SOLE), f"from t = {sc['shift_time'] + REACH_SETTLE:g} s"),
        *command_metrics(trace, meta, t_reach + REACH_SETTLE),
        Metric("measured ZMP inside the support polygon", 100 * inside, "%", f">= {100 * REACH_ZMP_INSIDE:g} %",
               _passed(inside, inside >= REACH_ZMP_INSIDE), _zmp_note(trace, worst_out), sanity=True),
        Metric(f"Newton check, max over {NEWTON_WINDOW:g} s windows", 100 * newton, "%", f"<= {100 * REACH_NEWTON:g} %",
               _passed(newton, newton <= REACH_NEWTON), f"window from t = {t_newton:.2f} s", sanity=True),
    ]
    return out


# --- hands and sole as floating points on one foot, Fig. 4(b) -------------------------------------
# Thresholds: the (25), fixed before the runs; the leg reach's for the rest (above).
REACH_HANDS_REACHING = 10.0  # s of reaching after the lift: two periods of the 0.2 Hz targets
REACH_HANDS_FROM = 3.0  # s (run time): the hands are judged from here, 1 s into their sinusoids
REACH_HANDS_CORR = 0.9  # hand vs target correlation per moving axis: a phase lag of at most 25.8 deg
REACH_HANDS_ERR = 0.02  # m, max hand error, any axis

REACH_HANDS_CLAIM = (
    "Fig. 4(b) and Sec. III-D: one sole in contact (alpha = 4 contact points), the other sole and both hands "
    "floating (beta = 12 floating points, eqs. 14-15, 'for controlling the swinging legs or hands for reaching "
    "tasks'), balance held on the one foot, eq. 20's yaw compensation over all floating points. The paper shows "
    "no such run; the targets (0.2 Hz sinusoids in x, y, z for the sole and each hand) follow Figs. 9-10."
)


@claims(claim=REACH_HANDS_CLAIM)
def reach_hands_metrics(trace: pd.DataFrame, meta: dict) -> list[Metric]:
    """The leg reach's numbers plus each hand's tracking: correlation per moving axis, max error from t = 3 s."""
    out = _leg_reach_metrics(trace, meta, REACH_HANDS_REACHING)
    sc = meta["config"]["scenario"]
    judged = trace[trace.t >= REACH_HANDS_FROM - 1e-9]
    hands = []
    for pre, side in (("lhand", "left"), ("rhand", "right")):
        errs = {}
        for i, ax in enumerate("xyz"):
            y, des = judged[f"{pre}_{ax}"], judged[f"{pre}_{ax}_des"]
            errs[ax] = float((y - des).abs().max()) if len(judged) else float("nan")
            if sc["hand_amplitude"][i] == 0:
                continue  # not a moving axis
            c = correlation(y, des)
            hands.append(Metric(f"{side} hand {ax} vs target correlation", c, "", f"> {REACH_HANDS_CORR:g}",
                                _passed(c, c > REACH_HANDS_CORR), f"from t = {REACH_HANDS_FROM:g} s"))
        worst = max(errs, key=lambda a: -np.inf if not np.isfinite(errs[a]) else errs[a])
        hands.append(Metric(f"max {side} hand error", errs[worst], "m", f"< {REACH_HANDS_ERR:g} m",
                            _passed(errs[worst], errs[worst] < REACH_HANDS_ERR), f"axis {worst}, from t = {REACH_HANDS_FROM:g} s"))
    yaw = float(trace.base_yaw.abs().max()) if len(trace) else float("nan")
    hands.append(Metric("max |base yaw| (eqs. 19-20)", yaw, "rad"))
    at = next(i for i, m in enumerate(out) if m.name.startswith("max horizontal CoM distance")) + 1
    out[at:at] = hands
    return out


# --- continuous hopping, Sec. V-C (text) ---------------------------------------------------------
# Thresholds: the (25), fixed before the runs, and physics:
HOP_MIN_DURATION = 10.0  # s without a fall
HOP_MIN_FLIGHTS = 10  # flight phases: "continuous" hopping, not one jump
HOP_FLIGHT_TIME = 0.03  # s, least time with both soles off the ground for a phase to count as a flight
HOP_BALLISTIC_TOL = 0.02  # relative: in flight gravity is the only external force, so the logged CoM velocity
#                           falls at g exactly; 2 % of g covers the straight-line fit over a flight's interior rows
#                           (measured on the shipped run: within 0.2 %)
HOP_GROUND_IN_FLIGHT = 1.0  # N, max |measured ground force| in the interior rows of a flight (the flags' check)
HOP_NEWTON = 0.03  # sanity, as walking's
HOP_ZMP_INSIDE = 0.99  # sanity, rows in contact

HOPPING_CLAIM = (
    "Sec. V-C (text): 'We have also achieved ... continuous hopping in the simulation' (no figure, no numbers). "
    "Read (issue 25) as: model I hops in place on both feet for at least 10 s without a fall, with at least 10 "
    "flight phases in which both soles are off the ground for at least 30 ms, visible in the trace's contact flags; "
    "the hop is driven through the GAF (eq. 23's height spring with an energy rule, docs/hopping.md)."
)


def flight_phases(trace: pd.DataFrame, log_period: float) -> list[tuple[int, int, float]]:
    """The runs of rows with both soles off the ground (lfoot_contact = rfoot_contact = 0): (first row, one past
    the last row, duration in s). A run of k rows is counted as (k - 1) log periods, the least it can have lasted."""
    air = ((trace.lfoot_contact < 0.5) & (trace.rfoot_contact < 0.5)).to_numpy().astype(int)
    d = np.diff(np.concatenate([[0], air, [0]]))
    return [(int(a), int(b), (b - a - 1) * log_period) for a, b in zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1))]


def ballistic_error(trace: pd.DataFrame, phases: list[tuple[int, int, float]]) -> tuple[float, float]:
    """max over the flights of |fitted dz_C/dt'' + g| / g, the fit a straight line through com_vz over the flight's
    interior rows (its first and last row dropped: they may hold a contact), and when the worst flight began (s)."""
    worst, t_worst = float("nan"), float("nan")
    t, vz = trace.t.to_numpy(), trace.com_vz.to_numpy()
    for a, b, _ in phases:
        if b - a < 5:
            continue
        slope = float(np.polyfit(t[a + 1:b - 1], vz[a + 1:b - 1], 1)[0])
        e = abs(slope + G) / G
        if not np.isfinite(worst) or e > worst:
            worst, t_worst = e, float(t[a])
    return worst, t_worst


@claims(claim=HOPPING_CLAIM)
def hopping_metrics(trace: pd.DataFrame, meta: dict) -> list[Metric]:
    """Run length, flight phases of >= 30 ms from the contact flags, the ground force in them and the ballistic CoM."""
    out = run_metrics(trace, meta, HOP_MIN_DURATION)
    dt = meta["log_period"]
    phases = flight_phases(trace, dt)
    flights = [p for p in phases if p[2] >= HOP_FLIGHT_TIME - 1e-9]
    n = len(flights)
    durations = np.array([p[2] for p in flights])
    out.append(Metric(f"flight phases of >= {1e3 * HOP_FLIGHT_TIME:g} ms (both contact flags 0)", n, "",
                      f">= {HOP_MIN_FLIGHTS}", n >= HOP_MIN_FLIGHTS,
                      f"of {len(phases)} runs of airborne rows; flight {1e3 * durations.min():.0f}-{1e3 * durations.max():.0f} ms, "
                      f"median {1e3 * np.median(durations):.0f} ms" if n else f"of {len(phases)} runs of airborne rows"))
    interior = np.concatenate([np.arange(a + 1, b - 1) for a, b, _ in flights]) if n else np.zeros(0, dtype=int)
    grf = np.linalg.norm(trace[["grf_x", "grf_y", "grf_z"]].to_numpy()[interior], axis=1) if len(interior) else np.zeros(0)
    g_max = float(grf.max()) if len(grf) else float("nan")
    out.append(Metric("max |ground force| inside the flagged flights", g_max, "N", f"<= {HOP_GROUND_IN_FLIGHT:g} N",
                      _passed(g_max, g_max <= HOP_GROUND_IN_FLIGHT), f"{len(interior)} interior rows", sanity=True))
    bal, t_bal = ballistic_error(trace, flights)
    out.append(Metric("ballistic flight: max |z_C'' + g| / g", 100 * bal, "%", f"<= {100 * HOP_BALLISTIC_TOL:g} %",
                      _passed(bal, bal <= HOP_BALLISTIC_TOL), f"worst flight from t = {t_bal:.3f} s", sanity=True))
    if len(trace):
        drift = float(np.hypot(trace.com_x - trace.com_x.iloc[0], trace.com_y - trace.com_y.iloc[0]).max())
        out.append(Metric("max horizontal CoM travel from its start", drift, "m", note="hopping in place: not a claim"))
        out.append(Metric("CoM height range", float(trace.com_z.max() - trace.com_z.min()), "m"))
    out += _zmp_and_newton(trace, meta, HOP_ZMP_INSIDE, HOP_NEWTON)
    return out


# --- pushes on the base, walking and standing ----------------------------------------------------
PUSH_FORCE_TOL = 1.0  # N, a detected push's force vs the config's, each component
PUSH_ON = 1e-6  # N: rows with a smaller push are "no push"


@dataclass(frozen=True)
class PushSeen:
    """One push found in ``push_x, push_y, push_z``: start and duration (s), peak force (world frame, N)."""

    start: float
    duration: float
    force: tuple[float, float, float]

    @property
    def magnitude(self) -> float:
        return float(np.linalg.norm(self.force))

    @property
    def direction(self) -> float:
        """deg, where the horizontal force points, 0 = +x, 90 = +y (a force to -x is a push from the front)."""
        return float(np.degrees(np.arctan2(self.force[1], self.force[0])))

    def text(self) -> str:
        return f"{self.magnitude:.0f} N towards {self.direction:.0f} deg at {self.start:.3f} s for {self.duration:.3f} s"


def detect_pushes(trace: pd.DataFrame, log_period: float) -> list[PushSeen]:
    """The pushes in a trace: one per run of rows with a push, its edges recovered to a fraction of a period.

    Each row holds the mean force over (t - dt, t], dt = ``log_period`` (s). A box push of force F
    from t_s to t_e covers the first row of its run for a = |f_first| / |F| of the period (at its
    end) and the last for b = |f_last| / |F| (at its start): t_s = t_first - a dt and
    t_e = t_last - (1 - b) dt. F is the row of largest magnitude (fully covered for a push of two
    periods or more). A push cut by the end of the trace ends at the last row.
    """
    f = trace[["push_x", "push_y", "push_z"]].to_numpy(dtype=float)
    t = trace["t"].to_numpy(dtype=float)
    mag = np.linalg.norm(f, axis=1)
    d = np.diff(np.concatenate([[0], (mag > PUSH_ON).astype(int), [0]]))
    out = []
    for i0, i1 in zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1)):
        k = i0 + int(np.argmax(mag[i0:i1]))
        a, b = mag[i0] / mag[k], mag[i1 - 1] / mag[k]
        start = t[i0] - a * log_period
        end = t[i1 - 1] - (1.0 - b) * log_period if i1 - i0 > 1 else t[i0]
        out.append(PushSeen(float(start), float(end - start), tuple(float(x) for x in f[k])))
    return out


def push_check(trace: pd.DataFrame, meta: dict, wanted: list[dict]) -> tuple[int, bool, str]:
    """How many configured pushes ({start s, duration s, force [N x 3]}) the trace shows as configured,
    whether that is all of them and nothing else, and a note naming each.

    A configured push is seen when a detected one starts and lasts within one log period of it and
    its peak force is within PUSH_FORCE_TOL N of the configured force on each axis. Detected pushes
    that match no configured one are named in the note.
    """
    dt = meta["log_period"]
    seen = detect_pushes(trace, dt)
    used, parts, n_ok = set(), [], 0
    for k, w in enumerate(wanted, 1):
        match = next((i for i, s in enumerate(seen) if i not in used and abs(s.start - w["start"]) <= dt + 1e-9), None)
        if match is None:
            why = "after the end of the run" if w["start"] >= meta["t_end"] else "not in the trace"
            parts.append(f"{k}: {why}")
            continue
        used.add(match)
        s = seen[match]
        ok = (abs(s.duration - w["duration"]) <= dt + 1e-9
              and np.all(np.abs(np.subtract(s.force, w["force"])) <= PUSH_FORCE_TOL))
        n_ok += bool(ok)
        parts.append(f"{k}: {s.text()}" + ("" if ok else f" (configured {np.linalg.norm(w['force']):.0f} N for {w['duration']:g} s)"))
    extra = [s for i, s in enumerate(seen) if i not in used]
    if extra:
        parts.append("not configured: " + ", ".join(s.text() for s in extra))
    return n_ok, n_ok == len(wanted) and not extra, "; ".join(parts)


def _push_fall_note(meta: dict, wanted: list[dict]) -> str:
    """For a run that did not complete: the fall reason and how long after the last push started before it."""
    note = meta.get("fall_reason") or ""
    before = [(k, w) for k, w in enumerate(wanted, 1) if w["start"] < meta["t_end"]]
    if meta["status"] != "ok" and before:
        k, w = before[-1]
        note += f"; {meta['t_end'] - w['start']:.3f} s after push {k} ({np.linalg.norm(w['force']):.0f} N) began"
    return note.lstrip("; ")


def _with_note(m: Metric, note: str) -> Metric:
    return Metric(m.name, m.value, m.unit, m.criterion, m.passed, note, m.essential, m.volatile, m.sanity)


def _zmp_and_newton(trace: pd.DataFrame, meta: dict, zmp_min: float, newton_max: float) -> list[Metric]:
    """ZMP inside the support polygon over the rows with a sole in contact, and the Newton check over all rows."""
    contact = trace[(trace.lfoot_contact > 0.5) | (trace.rfoot_contact > 0.5)]
    inside, worst_out = zmp_inside_fraction(contact, meta["config"]["model"]) if len(contact) else (float("nan"), 0.0)
    newton, t_newton = newton_residual(trace, meta["total_mass"], meta["log_period"])
    return [
        Metric("measured ZMP inside the support polygon (rows in contact)", 100 * inside, "%", f">= {100 * zmp_min:g} %",
               _passed(inside, inside >= zmp_min), _zmp_note(contact, worst_out), sanity=True),
        Metric(f"Newton check, max over {NEWTON_WINDOW:g} s windows", 100 * newton, "%", f"<= {100 * newton_max:g} %",
               _passed(newton, newton <= newton_max), f"window from t = {t_newton:.2f} s", sanity=True),
    ]


# --- symmetric walking, Figs. 11-12 --------------------------------------------------------------
# Thresholds, fixed before the runs; the paper gives none beyond the 0.5 m/s of Fig. 11 and the 1 m/s
# reference of Fig. 12:
WALK_MIN_TOUCHDOWNS = 10  # support exchanges over the run: "steady walking", not a few lucky steps
WALK_SPEED_BEFORE_PUSH = (0.4, 0.6)  # m/s, Fig. 11: mean forward CoM speed before the first push ("0.5 m/s")
WALK_SPEED_WINDOW = 2.0  # s, Fig. 12: the speed is judged over the last 2 s of the asked duration
WALK_SPEED_TOL = 0.1  # m/s, Fig. 12: |mean speed - scenario.speed|, a tenth of the 1 m/s reference
WALK_OTHER_SPEEDS = (0.7, 1.3)  # m/s, Fig. 12: eq. 23 on the velocity sets the speed, so the same config
#                                 asked for these (0.3 m/s either side of the paper's, three tolerances
#                                 away) must walk at them; a gait that keeps its own speed fails both
WALK_ZMP_INSIDE = 0.99  # sanity: fraction of the rows with a sole in contact
WALK_NEWTON = 0.03  # sanity

PUSH_WALKING_CLAIM = (
    "Fig. 11 (Sec. V-C): symmetric walking control (eq. 22) with no horizontal balancing (f_xu = f_yu = 0) "
    "walks steadily at 0.5 m/s on model I and, pushed on the base link for 0.1 s by 1500 N from the front, "
    "1500 N from the back, 1000 N from the left, 1000 N from the right and 500 N from the left, keeps walking "
    "(it walks in the direction of the push: passivity, Lyapunov but not asymptotically stable). The paper "
    "shows the plots and gives no numbers."
)
SPEED_WALKING_CLAIM = (
    "Fig. 12 (Sec. V-C): the same walking with eq. 23 acting on the forward CoM velocity (reference 1 m/s); "
    "even after a -1500 N push during 4-4.1 s the speed converges to the desired 1 m/s. The paper shows the "
    "plot and gives no numbers."
)


def walking_variants(cfg: dict) -> dict[str, list[str]]:
    """The extra runs Fig. 12's claims need: the same config asked for WALK_OTHER_SPEEDS (``--set`` lists by
    name suffix); none for Fig. 11 (``scenario.speed`` null)."""
    if cfg["scenario"].get("speed") is None:
        return {}
    return {_speed_variant(v): [f"scenario.speed={v:g}"] for v in WALK_OTHER_SPEEDS}


def _speed_variant(v: float) -> str:
    """The name of Fig. 12's variant run asked for ``v`` m/s (``RUN+speed0.7``)."""
    return f"speed{v:g}"


def _last_speed(trace: pd.DataFrame, meta: dict) -> float:
    """Mean forward CoM speed over the last WALK_SPEED_WINDOW s of the asked duration (NaN if the run ended early)."""
    t1 = meta["config"]["duration"]
    return mean_forward_speed(trace, t1 - WALK_SPEED_WINDOW, t1, forward_direction(meta))


def _walking_claim(meta: dict) -> str:
    return PUSH_WALKING_CLAIM if meta["config"]["scenario"].get("speed") is None else SPEED_WALKING_CLAIM


def forward_direction(meta: dict) -> np.ndarray:
    """Unit horizontal vector of the initial CoM velocity (``initial.com_velocity``); +x when it is zero."""
    v = np.asarray(meta["config"].get("initial", {}).get("com_velocity", [0.0, 0.0, 0.0])[:2], dtype=float)
    n = float(np.linalg.norm(v))
    return v / n if n > 0 else np.array([1.0, 0.0])


def mean_forward_speed(trace: pd.DataFrame, t0: float, t1: float, forward: np.ndarray) -> float:
    """Mean CoM velocity along ``forward`` over [t0, t1] (m/s): the CoM displacement along it over t1 - t0."""
    if not len(trace) or t1 <= t0 or t0 < trace.t.iloc[0] - 1e-9 or t1 > trace.t.iloc[-1] + 1e-9:
        return float("nan")
    t = trace.t.to_numpy()
    r = np.array([np.interp([t0, t1], t, trace[c].to_numpy()) for c in ("com_x", "com_y")])  # 2 x 2
    return float(forward @ (r[:, 1] - r[:, 0]) / (t1 - t0))


def step_statistics(trace: pd.DataFrame, t0: float, t1: float, forward: np.ndarray) -> tuple[int, float, float]:
    """Touchdowns in [t0, t1], mean step time (s) and mean step length (m) between the first and the last.

    The touchdowns are the rows where the cumulative ``touchdowns`` column rises (one support exchange
    per unit). Over the n exchanges from the first to the last, step time = (t_last - t_first) / (n - 1)
    and step length = CoM displacement along ``forward`` over that time / (n - 1): in a periodic gait
    the CoM advances one step length per step.
    """
    w = trace[(trace.t >= t0 - 1e-9) & (trace.t <= t1 + 1e-9)]
    rise = np.diff(trace.touchdowns.to_numpy())
    rows = trace.iloc[1:][rise > 0]
    rows = rows[rows.index.isin(w.index)]
    n = int(rise[(trace.index[1:]).isin(w.index)].clip(min=0).sum())
    if len(rows) < 2 or n < 2:
        return n, float("nan"), float("nan")
    counts = trace.touchdowns.loc[rows.index].to_numpy()
    steps = float(counts[-1] - counts[0])
    dr = rows[["com_x", "com_y"]].iloc[-1].to_numpy() - rows[["com_x", "com_y"]].iloc[0].to_numpy()
    return n, float((rows.t.iloc[-1] - rows.t.iloc[0]) / steps), float(forward @ dr / steps)


def max_stance_roll(trace: pd.DataFrame) -> tuple[float, float]:
    """max_t |roll| of the stance sole (``stance``: 0 left, 1 right; ``*foot_roll``), rad, and when."""
    roll = np.where(trace.stance.to_numpy() > 0.5, trace.rfoot_roll.to_numpy(), trace.lfoot_roll.to_numpy())
    if not len(roll):
        return float("nan"), float("nan")
    i = int(np.nanargmax(np.abs(roll)))
    return float(abs(roll[i])), float(trace.t.iloc[i])


WALK_FLAT_TILT = 0.1  # rad: a sole "lies flat" while its tilt (the angle between its normal and the vertical) is below this
WALK_FLAT_TARGET = 95.0  # %: issue 20's target for the flat share of the soles' contact time (not a paper claim)


def flat_sole_share(trace: pd.DataFrame, tilt_max: float = WALK_FLAT_TILT) -> tuple[float, float]:
    """The share (%) of the soles' contact time (rows with ``*foot_contact``, both soles counted) during which the
    sole in contact is tilted less than ``tilt_max`` (rad) from level, and the median tilt (rad) of the tilted rows.

    The tilt is the angle between the sole's normal and the vertical, from its logged roll and pitch
    (``cos tilt = cos roll cos pitch`` for DART's XYZ angles). NaN when no sole is in contact."""
    n = ok = 0
    tilted = []
    for f in ("lfoot", "rfoot"):
        c = trace[f + "_contact"].to_numpy() > 0.5
        tilt = np.arccos(np.clip(np.cos(trace[f + "_roll"].to_numpy()) * np.cos(trace[f + "_pitch"].to_numpy()), -1.0, 1.0))
        n += int(c.sum())
        ok += int((c & (tilt < tilt_max)).sum())
        tilted.append(tilt[c & (tilt >= tilt_max)])
    if n == 0:
        return float("nan"), float("nan")
    rest = np.concatenate(tilted)
    return 100.0 * ok / n, float(np.median(rest)) if len(rest) else 0.0


@claims(claim=_walking_claim, variants=walking_variants)
def walking_metrics(trace: pd.DataFrame, meta: dict, variants: dict | None = None) -> list[Metric]:
    """Push walking (Fig. 11, ``scenario.speed`` null) or speed walking (Fig. 12): gait, speed, pushes, ZMP, Newton.

    ``variants``: for Fig. 12, ``{name: (trace, meta)}`` of the runs ``walking_variants`` asks for
    (a missing one fails its claim)."""
    cfg = meta["config"]
    sc = cfg["scenario"]
    pushes = sc.get("pushes", [])
    fwd = forward_direction(meta)
    t_end = float(trace.t.iloc[-1]) if len(trace) else 0.0
    speed_mode = sc.get("speed") is not None
    out = run_metrics(trace, meta, cfg["duration"])
    out[0] = _with_note(out[0], _push_fall_note(meta, pushes))
    n_td = int(trace.touchdowns.iloc[-1] - trace.touchdowns.iloc[0]) if len(trace) else 0
    gait = [Metric("touchdowns (support exchanges)", n_td, "", f">= {WALK_MIN_TOUCHDOWNS}", n_td >= WALK_MIN_TOUCHDOWNS,
                   f"over t = 0-{t_end:g} s")]
    if speed_mode:
        t1 = cfg["duration"]
        t0 = t1 - WALK_SPEED_WINDOW
        v = mean_forward_speed(trace, t0, t1, fwd)
        note = f"over t = {t0:g}-{t1:g} s"
        if not np.isfinite(v) and t_end > WALK_SPEED_WINDOW:  # the run ended early: the last 2 s it has, not judged
            t0, t1 = t_end - WALK_SPEED_WINDOW, t_end
            v = mean_forward_speed(trace, t0, t1, fwd)
            note = f"over t = {t0:g}-{t1:g} s, the last 2 s of the run (asked: {cfg['duration'] - WALK_SPEED_WINDOW:g}-{cfg['duration']:g} s)"
        ok = _passed(v, abs(v - sc["speed"]) <= WALK_SPEED_TOL) and t1 >= cfg["duration"] - 1e-9
        speed = Metric(f"mean forward CoM speed over the last {WALK_SPEED_WINDOW:g} s", v, "m/s",
                       f"{sc['speed']:g} +- {WALK_SPEED_TOL:g} m/s", ok, note)
    else:
        t0, t1 = 0.0, min([p["start"] for p in pushes], default=cfg["duration"])
        v = mean_forward_speed(trace, t0, t1, fwd)
        lo, hi = WALK_SPEED_BEFORE_PUSH
        speed = Metric("mean forward CoM speed before the first push", v, "m/s", f"{lo:g}-{hi:g} m/s",
                       _passed(v, lo <= v <= hi), f"over t = {t0:g}-{t1:g} s")
    n_push, all_seen, push_note = push_check(trace, meta, pushes)
    push = Metric("pushes in push_x, push_y, push_z as configured", n_push, "", f"{len(pushes)} of {len(pushes)}",
                  all_seen, f"start and duration to {1e3 * meta['log_period']:g} ms, force to {PUSH_FORCE_TOL:g} N; {push_note}")
    others = []
    for asked in (WALK_OTHER_SPEEDS if speed_mode else ()):
        trace_v, meta_v = (variants or {}).get(_speed_variant(asked), (None, None))
        if trace_v is None:
            others.append(Metric(f"asked for {asked:g} m/s: mean forward CoM speed over the last {WALK_SPEED_WINDOW:g} s",
                                 float("nan"), "m/s", f"{asked:g} +- {WALK_SPEED_TOL:g} m/s", False, "not run"))
            continue
        v_o = _last_speed(trace_v, meta_v)
        done = meta_v["status"] == "ok"
        note = f"the same config with --set scenario.speed={asked:g}: status {meta_v['status']} at t = {meta_v['t_end']:g} s"
        others.append(Metric(f"asked for {asked:g} m/s: mean forward CoM speed over the last {WALK_SPEED_WINDOW:g} s",
                             v_o, "m/s", f"{asked:g} +- {WALK_SPEED_TOL:g} m/s",
                             _passed(v_o, abs(v_o - asked) <= WALK_SPEED_TOL) and done, note))
    v_end = float(fwd @ trace[["com_vx", "com_vy"]].iloc[-1].to_numpy()) if len(trace) else float("nan")
    t1 = min(t1, t_end)
    if t1 < t0:  # the run ended before the judged window: its last 2 s instead
        t0 = max(0.0, t1 - WALK_SPEED_WINDOW)
    n_steps, t_step, l_step = step_statistics(trace, t0, t1, fwd)
    roll, t_roll = max_stance_roll(trace)
    roll_w, _ = max_stance_roll(trace[(trace.t >= t0 - 1e-9) & (trace.t <= t1 + 1e-9)])
    flat, tilt_med = flat_sole_share(trace)
    info = [
        Metric("forward CoM velocity at the end", v_end, "m/s", note=f"t = {t_end:g} s"),
        Metric("mean step time", t_step, "s", note=f"{n_steps} touchdowns over t = {t0:g}-{t1:g} s"),
        Metric("mean step length", l_step, "m", note="CoM advance per step, same touchdowns"),
        Metric("max stance-sole roll", roll, "rad", note=f"at t = {t_roll:.3f} s; {roll_w:.3f} rad at most over t = {t0:g}-{t1:g} s"),
        Metric(f"soles in contact lying flat (tilt < {WALK_FLAT_TILT:g} rad)", flat, "%",
               note=f"of both soles' contact time over t = 0-{t_end:g} s; the tilted rows' median tilt {tilt_med:.3f} rad; "
                    f"issue 20 asks >= {WALK_FLAT_TARGET:g} % (not a paper claim)"),
    ]
    out[1:1] = [*gait, speed, *others, push, *command_metrics(trace, meta),
                *_zmp_and_newton(trace, meta, WALK_ZMP_INSIDE, WALK_NEWTON), *info]
    return out


# --- standing push recovery (Fig. 11's push without the gait) -------------------------------------
# Thresholds: the consistency criteria shared with walking (no paper figure, so no paper claim to
# meet beyond staying up); the CoM excursion is informational.
STAND_PUSH_ZMP_INSIDE = 0.99
STAND_PUSH_NEWTON = 0.03

STAND_PUSH_CLAIM = (
    "Not a paper figure (a project experiment, no paper verdict): Fig. 11's push (a horizontal force on the base link for 0.1 s) on model I standing "
    "still, balanced by the GAF (eq. 23) with gravity compensation (eq. 13) and distributed by eqs. 10-11 "
    "(or the contact-force QP); the passivity-based balance of Sec. III-B should recover without stepping. "
    "The paper gives no numbers."
)


@claims(claim=STAND_PUSH_CLAIM, paper_figure=False)
def stand_push_metrics(trace: pd.DataFrame, meta: dict) -> list[Metric]:
    """Standing push: completed, the push as configured, ZMP and Newton; CoM excursion for information."""
    cfg = meta["config"]
    sc = cfg["scenario"]
    a = np.radians(sc["push_direction"])
    wanted = [{"start": sc["push_start"], "duration": sc["push_duration"],
               "force": [sc["push_force"] * np.cos(a), sc["push_force"] * np.sin(a), 0.0]}] if sc["push_force"] > 0 else []
    out = run_metrics(trace, meta, cfg["duration"])
    out[0] = _with_note(out[0], _push_fall_note(meta, wanted))
    n_push, all_seen, push_note = push_check(trace, meta, wanted)
    after = trace[trace.t >= sc["push_start"]]
    exy, t_exy = max_horizontal_com_error(after)
    end = trace.iloc[-1:] if len(trace) else trace
    e_end, _ = max_horizontal_com_error(end)
    out[1:1] = [
        Metric("pushes in push_x, push_y, push_z as configured", n_push, "", f"{len(wanted)} of {len(wanted)}",
               all_seen, f"start and duration to {1e3 * meta['log_period']:g} ms, force to {PUSH_FORCE_TOL:g} N; {push_note}"),
        *command_metrics(trace, meta),
        *_zmp_and_newton(trace, meta, STAND_PUSH_ZMP_INSIDE, STAND_PUSH_NEWTON),
        Metric("max horizontal CoM error after the push began", exy, "m", note=f"at t = {t_exy:.2f} s"),
        Metric("horizontal CoM error at the end", e_end, "m", note=f"t = {float(trace.t.iloc[-1]) if len(trace) else 0:g} s"),
    ]
    return out


# --- running, Sec. V-C (text) ---------------------------------------------------------------------
# Thresholds: the (25), fixed before the runs:
RUN_SPEED = 2.0  # m/s: "2 m/s walking (running)"
RUN_SPEED_TOL = 0.2  # m/s
RUN_SPEED_WINDOW = 3.0  # s: the mean forward CoM speed over the last 3 s of the asked duration
RUN_MIN_FLIGHTS = 10  # flight phases (both soles off the ground for >= HOP_FLIGHT_TIME)
RUN_NEWTON = 0.03  # sanity, as walking's
RUN_ZMP_INSIDE = 0.99  # sanity, rows in contact

RUNNING_CLAIM = (
    "Sec. V-C (text): 'We have also achieved even 2 m/s walking (running)' (no figure, no numbers). Read (issue 25) "
    "as: symmetric walking control on model I sped up to 2 m/s with flight phases: the mean forward CoM speed over "
    "the last 3 s is 2 +- 0.2 m/s, there are at least 10 flight phases (both soles off the ground for at least "
    "30 ms), and the robot does not fall."
)


@claims(claim=RUNNING_CLAIM)
def running_metrics(trace: pd.DataFrame, meta: dict) -> list[Metric]:
    """No fall over the asked duration, the forward speed over its last 3 s, the flights of >= 30 ms."""
    duration = meta["config"]["duration"]
    out = run_metrics(trace, meta, duration)
    forward = forward_direction(meta)
    t1 = duration
    v = mean_forward_speed(trace, t1 - RUN_SPEED_WINDOW, t1, forward)
    note = f"over t = {t1 - RUN_SPEED_WINDOW:g}-{t1:g} s"
    if not np.isfinite(v) and len(trace):  # the run ended early: how fast it went over its own last 3 s
        te = float(trace.t.iloc[-1])
        v_end = mean_forward_speed(trace, max(float(trace.t.iloc[0]), te - RUN_SPEED_WINDOW), te, forward)
        note += f"; the run ended at {te:.2f} s, over its last {min(te, RUN_SPEED_WINDOW):.2f} s: {v_end:.2f} m/s"
    out.append(Metric("mean forward CoM speed over the last 3 s", v, "m/s", f"{RUN_SPEED:g} +- {RUN_SPEED_TOL:g} m/s",
                      _passed(v, abs(v - RUN_SPEED) <= RUN_SPEED_TOL), note))
    flights = [p for p in flight_phases(trace, meta["log_period"]) if p[2] >= HOP_FLIGHT_TIME - 1e-9]
    n = len(flights)
    out.append(Metric(f"flight phases of >= {1e3 * HOP_FLIGHT_TIME:g} ms (both contact flags 0)", n, "",
                      f">= {RUN_MIN_FLIGHTS}", n >= RUN_MIN_FLIGHTS,
                      f"median {1e3 * np.median([p[2] for p in flights]):.0f} ms" if n else ""))
    if len(trace):
        out.append(Metric("largest forward CoM speed", float((trace[["com_vx", "com_vy"]].to_numpy() @ forward).max()), "m/s"))
        if "touchdowns" in trace.columns:
            out.append(Metric("support exchanges", int(trace.touchdowns.max()), ""))
    out += _zmp_and_newton(trace, meta, RUN_ZMP_INSIDE, RUN_NEWTON)
    return out
