"""The acceptance numbers of each scenario, computed from a trace and its meta (never typed in).

``METRICS`` maps a config's ``scenario.type`` to a ``ScenarioMetrics``: the paper's claim for
that figure and a function ``compute(trace, meta) -> list[Metric]``. A scenario adds its own
with ``@register("reach", claim=...)``. ``assess(trace, meta)`` gives an ``Assessment``: the
claim, the numbers, and a verdict in the spirit of ReScience's [Re] label:

- ``reproduced``: every criterion is met;
- ``not reproduced``: the run did not complete, or no criterion is met;
- ``partly reproduced``: anything in between.

The paper states no numbers for any figure; the criteria are the project's acceptance
thresholds (written next to each function, with the issue they come from).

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

G = 9.81  # m/s^2, the simulator's gravity (repro/sim/world.py)
ZMP_INSIDE_TOL = 1e-3  # m: far above the 0.5 ms lag between the logged contact forces and the logged
#                        sole pose (um), far below the 50 mm half-width of a sole
NEWTON_WINDOW = 0.1  # s

VERDICTS = ("reproduced", "partly reproduced", "not reproduced", "not assessed")


@dataclass(frozen=True)
class Metric:
    """One measured number and, when it is an acceptance criterion, whether it is met."""

    name: str  # what is measured, e.g. "ZMP inside the support polygon"
    value: float
    unit: str  # "%", "m", "s", "1", ...
    criterion: str = ""  # e.g. ">= 99 %"; empty for an informational number
    passed: bool | None = None  # None: informational
    note: str = ""  # e.g. when it happened
    essential: bool = False  # failing it alone makes the verdict "not reproduced" (the run completed)

    def value_text(self) -> str:
        if isinstance(self.value, (int, np.integer)):
            return f"{int(self.value)}"
        v = float(self.value)
        if not np.isfinite(v):
            return "nan"
        if self.unit in ("", "1"):  # correlations and ratios
            return f"{v:.4f}"
        return f"{v:.4g} {self.unit}"


@dataclass(frozen=True)
class Assessment:
    scenario: str
    claim: str  # empty when the scenario has no metrics function
    metrics: list[Metric] = field(default_factory=list)

    @property
    def assessed(self) -> bool:
        return bool(self.claim)

    @property
    def criteria(self) -> list[Metric]:
        return [m for m in self.metrics if m.passed is not None]

    @property
    def verdict(self) -> str:
        checks = self.criteria
        if any(m.essential and m.passed is False for m in checks):
            return "not reproduced"
        if not self.assessed or not checks:
            return "not assessed"
        if all(m.passed for m in checks):
            return "reproduced"
        return "not reproduced" if not any(m.passed for m in checks if not m.essential) else "partly reproduced"


@dataclass(frozen=True)
class ScenarioMetrics:
    claim: str
    compute: Callable[[pd.DataFrame, dict], list[Metric]]


METRICS: dict[str, ScenarioMetrics] = {}


def register(scenario_type: str, claim: str):
    """Decorator: ``compute`` becomes the metrics of configs whose ``scenario.type`` is this."""
    def wrap(fn):
        METRICS[scenario_type] = ScenarioMetrics(claim, fn)
        return fn
    return wrap


def assess(trace: pd.DataFrame, meta: dict) -> Assessment:
    """The paper's claim, the measured numbers and the verdict for one run."""
    kind = meta["config"]["scenario"]["type"]
    if kind not in METRICS:  # only whether the run completed its own duration
        return Assessment(kind, "", run_metrics(trace, meta, meta["config"]["duration"]))
    sm = METRICS[kind]
    return Assessment(kind, sm.claim, sm.compute(trace, meta))


# --- generic measurements ------------------------------------------------------------------------
@lru_cache(maxsize=None)
def _sole_offsets(model: str) -> np.ndarray:
    """Sole corners relative to the sole centre, in the foot frame (4 x 3, m), read from the model."""
    from repro.model.robot import load_robot

    foot = load_robot(model).feet["left"]
    return foot.corners_local - foot.centre_local


def sole_corners(trace: pd.DataFrame, side: str, model: str = "model_i") -> np.ndarray:
    """World corners (n x 4 x 3, m) of one sole from its logged centre and roll-pitch-yaw."""
    p = f"{side[0]}foot_"
    offsets = _sole_offsets(model)
    centre = trace[[p + "x", p + "y", p + "z"]].to_numpy()
    rpy = trace[[p + "roll", p + "pitch", p + "yaw"]].to_numpy()
    R = np.array([matrix_from_rpy(a) for a in rpy])  # n x 3 x 3
    return centre[:, None, :] + np.einsum("nij,kj->nki", R, offsets)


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
            Metric("wall time", wall, "s", note=f"{meta['t_end'] / wall:.2f} x real time" if wall > 0 else ""),
            ]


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
# Thresholds: the project's acceptance criteria for the squat (issue "balanced squat"), not the
# paper's (it gives none).
SQUAT_MIN_DURATION = 10.0  # s
SQUAT_ZMP_INSIDE = 0.99  # fraction of rows
SQUAT_CORR = 0.9  # correlation of com_z and torso pitch with their references
SQUAT_Z_RMS = 0.35  # RMS error of com_z / the reference amplitude
SQUAT_COM_XY = 0.03  # m, horizontal CoM error after the ramp
SQUAT_NEWTON = 0.03  # relative Newton residual over 0.1 s windows

SQUAT_CLAIM = (
    "Figs. 6-8 (Sec. V-B): with both feet on the ground, the CoM height follows a sinusoidal reference "
    "through the GAF (eq. 23), the torso pitch follows a sinusoid through eq. 24, the horizontal CoM is "
    "held at the centre of the feet (x_C = y_C = 0) and the ZMP, truncated to the support polygon, stays "
    "inside it; no feed-forward, a lower bound on f_zu prevents take-off. Fig. 8: the same on the full-body "
    "model II, the contact forces distributed to the whole body (the arm joints move). The paper shows the "
    "plots and gives no numbers."
)


@register("squat", claim=SQUAT_CLAIM)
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
        Metric("measured ZMP inside the support polygon", 100 * inside, "%", f">= {100 * SQUAT_ZMP_INSIDE:g} %",
               _passed(inside, inside >= SQUAT_ZMP_INSIDE), _zmp_note(trace, worst_out)),
        Metric("com_z vs com_z_des correlation", corr_z, "", f"> {SQUAT_CORR:g}", _passed(corr_z, corr_z > SQUAT_CORR)),
        Metric("com_z RMS error / reference amplitude", 100 * rms_z, "%", f"< {100 * SQUAT_Z_RMS:g} %",
               _passed(rms_z, rms_z < SQUAT_Z_RMS), f"amplitude {1e3 * sc['z_amplitude']:g} mm"),
        Metric("torso pitch vs reference correlation", corr_p, "", f"> {SQUAT_CORR:g}", _passed(corr_p, corr_p > SQUAT_CORR)),
        Metric("max horizontal CoM error after the ramp", exy, "m", f"<= {SQUAT_COM_XY:g} m",
               _passed(exy, exy <= SQUAT_COM_XY), f"at t = {t_exy:.2f} s"),
        Metric(f"Newton check, max over {NEWTON_WINDOW:g} s windows", 100 * newton, "%", f"<= {100 * SQUAT_NEWTON:g} %",
               _passed(newton, newton <= SQUAT_NEWTON), f"window from t = {t_newton:.2f} s"),
    ]
    return out


# --- leg reach, Figs. 9-10 -----------------------------------------------------------------------
# Thresholds: those of the reach's acceptance tests (tests/test_reach.py), over the whole run here;
# the paper gives none.
REACH_REACHING = 20.0  # s of reaching after the lift (configs/reach.yaml: ">= 20 s of reaching")
REACH_SETTLE = 0.5  # s after a phase starts before it is judged
REACH_SINGLE_SUPPORT = 0.99  # fraction of reaching rows on the support sole only
REACH_CORR = 0.9  # swing-sole vs target correlation, each axis
REACH_SWING_ERR = 0.02  # m, max swing-sole error, any axis
REACH_COM_OVER_SOLE = 0.05  # m, max horizontal CoM distance from the support sole's centre
REACH_ZMP_INSIDE = 0.99
REACH_NEWTON = 0.03

REACH_CLAIM = (
    "Figs. 9-10 (Sec. V-B): balancing on one foot, the other sole follows 0.2 Hz sinusoidal targets in x, y, z "
    "as floating points (eq. 14), while the horizontal CoM is regulated to the centre of the support sole and "
    "the CoM height is only damped (K_DC). The paper shows the plots and gives no numbers."
)


@register("reach", claim=REACH_CLAIM)
def reach_metrics(trace: pd.DataFrame, meta: dict) -> list[Metric]:
    """The reach's acceptance numbers: single support, swing tracking, CoM over the sole."""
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
    out = run_metrics(trace, meta, t_reach + REACH_REACHING)
    out[1:1] = [
        Metric("reaching rows on the support sole only", 100 * single, "%", f">= {100 * REACH_SINGLE_SUPPORT:g} %",
               _passed(single, single >= REACH_SINGLE_SUPPORT), f"from t = {t_reach:g} s"),
        *[Metric(f"swing sole {ax} vs target correlation", corr[ax], "", f"> {REACH_CORR:g}", _passed(corr[ax], corr[ax] > REACH_CORR))
          for ax in "xyz"],
        Metric("max swing-sole error", float(err[ax_worst]), "m", f"< {REACH_SWING_ERR:g} m",
               _passed(err[ax_worst], err[ax_worst] < REACH_SWING_ERR), f"axis {ax_worst}, from t = {t_reach + REACH_SETTLE:g} s"),
        Metric("max horizontal CoM distance from the support sole's centre", d_max, "m", f"< {REACH_COM_OVER_SOLE:g} m",
               _passed(d_max, d_max < REACH_COM_OVER_SOLE), f"from t = {sc['shift_time'] + REACH_SETTLE:g} s"),
        Metric("measured ZMP inside the support polygon", 100 * inside, "%", f">= {100 * REACH_ZMP_INSIDE:g} %",
               _passed(inside, inside >= REACH_ZMP_INSIDE), _zmp_note(trace, worst_out)),
        Metric(f"Newton check, max over {NEWTON_WINDOW:g} s windows", 100 * newton, "%", f"<= {100 * REACH_NEWTON:g} %",
               _passed(newton, newton <= REACH_NEWTON), f"window from t = {t_newton:.2f} s"),
    ]
    return out
