"""Scenario metrics (repro/metrics.py): each generic measurement on a trace whose answer is known,
then the squat's numbers on a real short run."""
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from repro.config import load_config
from repro.assess import assess
from repro.metrics import (G, Assessment, Metric, correlation, gaf_realisation, newton_residual, rms,
                           sole_corners, zmp_command_error, zmp_inside_fraction)
from repro.run import run_config
from repro.traces import BASE_COLUMNS, read_meta

SQUAT = Path(__file__).resolve().parent.parent / "configs" / "squat.yaml"
MASS = 75.0  # kg
DT_LOG = 0.005  # s


def _blank(n: int) -> pd.DataFrame:
    """A contract trace of n rows, all zero, both feet flat at (0, +-0.09) in contact."""
    d = pd.DataFrame(0.0, index=range(n), columns=BASE_COLUMNS)
    d["t"] = np.arange(n) * DT_LOG
    d["lfoot_y"], d["rfoot_y"] = 0.09, -0.09
    d["lfoot_contact"] = d["rfoot_contact"] = 1.0
    return d


def _free_body(n: int = 401, seed: int = 0) -> pd.DataFrame:
    """A point mass under random per-row forces, its velocity integrated exactly from them:
    M (v_k - v_{k-1}) = (f_k + push_k + M g) dt_log, f_k the mean force over the period ending at t_k."""
    rng = np.random.default_rng(seed)
    d = _blank(n)
    f = rng.normal(0.0, 300.0, (n, 3)) + [0.0, 0.0, MASS * G]
    push = np.zeros((n, 3))
    push[101:121, 0] = 1500.0  # N, a 0.1 s push as in Fig. 11, over (0.5, 0.6] s
    f[0] = push[0] = 0.0  # the first row has no period before it
    a = (f + push + [0.0, 0.0, -MASS * G]) / MASS
    a[0] = 0.0
    v = np.cumsum(a * DT_LOG, axis=0)
    d[["grf_x", "grf_y", "grf_z"]] = f
    d[["push_x", "push_y", "push_z"]] = push
    d[["com_vx", "com_vy", "com_vz"]] = v
    return d


def test_newton_residual_is_zero_for_a_trace_obeying_newton():
    r, _ = newton_residual(_free_body(), MASS, DT_LOG)
    assert r < 1e-12


def test_newton_residual_measures_a_5_percent_force_error():
    """Logging 95 % of the true vertical force leaves 5 % of M g T unexplained in every window."""
    d = _free_body()
    d["grf_z"] = d.grf_z - 0.05 * MASS * G * (d.t > 0)
    r, _ = newton_residual(d, MASS, DT_LOG)
    assert r == pytest.approx(0.05, rel=1e-9)


def test_newton_residual_finds_the_window_of_an_unlogged_push():
    """A push missing from the trace: 1500 N for 0.1 s against M g 0.1 s = 2.04, in the window that holds it."""
    d = _free_body()
    d.loc[101:120, "push_x"] = 0.0
    r, when = newton_residual(d, MASS, DT_LOG)
    assert r == pytest.approx(1500.0 / (MASS * G), rel=1e-9)
    assert when == pytest.approx(0.5)  # the window (0.5, 0.6] s


def test_model_soles_are_the_papers_15_by_10_cm_and_turn_with_yaw():
    d = _blank(2)
    d.loc[1, "lfoot_yaw"] = np.pi / 2
    c = sole_corners(d, "left")
    span0 = c[0].max(axis=0) - c[0].min(axis=0)
    span1 = c[1].max(axis=0) - c[1].min(axis=0)
    assert span0[:2] == pytest.approx([0.15, 0.10], abs=1e-12)
    assert span1[:2] == pytest.approx([0.10, 0.15], abs=1e-12)
    assert c[0].mean(axis=0) == pytest.approx([0.0, 0.09, 0.0], abs=1e-12)  # centred on the logged sole centre


@pytest.mark.parametrize("zmp, left_only, yaw, inside", [
    ((0.0, 0.0), False, 0.0, True),  # between the feet, double support
    ((0.07, 0.0), False, 0.0, True),  # 5 mm behind the toes (soles span +-0.075 m in x)
    ((0.085, 0.0), False, 0.0, False),  # 10 mm past the toes
    ((0.0, 0.145), False, 0.0, False),  # 5 mm left of the left sole's outer edge (0.09 + 0.05)
    ((0.0, 0.0), True, 0.0, False),  # between the feet, but only the left one supports
    ((0.07, 0.09), True, 0.0, True),  # on the left sole
    ((0.07, 0.09), True, np.pi / 2, False),  # the same point once that sole has turned 90 deg (spans +-0.05 m in x)
    ((np.nan, np.nan), False, 0.0, False),  # no ZMP: flight
])
def test_zmp_inside_the_support_polygon(zmp, left_only, yaw, inside):
    d = _blank(1)
    d[["zmp_x", "zmp_y"]] = zmp
    d["lfoot_yaw"] = yaw
    if left_only:
        d["rfoot_contact"] = 0.0
    frac, worst = zmp_inside_fraction(d)
    assert frac == (1.0 if inside else 0.0)
    if not inside and np.isfinite(zmp[0]) and not left_only and yaw == 0:
        assert worst == pytest.approx(max(zmp[0] - 0.075, zmp[1] - 0.14, 0.0), abs=1e-9)


def test_zmp_inside_fraction_counts_rows():
    d = _blank(4)
    d["zmp_x"] = [0.0, 0.0, 0.2, 0.0]
    assert zmp_inside_fraction(d)[0] == pytest.approx(0.75)


def test_correlation_and_rms():
    t = np.linspace(0, 4, 801)
    ref = 0.05 * np.sin(np.pi * t)
    assert correlation(pd.Series(ref + 0.01), pd.Series(ref)) == pytest.approx(1.0)
    assert correlation(pd.Series(-ref), pd.Series(ref)) == pytest.approx(-1.0)
    assert rms(ref) == pytest.approx(0.05 / np.sqrt(2), rel=1e-3)  # whole periods
    assert np.isnan(correlation(pd.Series(np.ones(5)), pd.Series(np.arange(5.0))))  # constant: undefined


def _a(*passed, essential_first=True, claim="c"):
    ms = [Metric(f"m{i}", 0.0, "", "x", p, essential=(i == 0 and essential_first)) for i, p in enumerate(passed)]
    return Assessment("s", claim, ms + [Metric("info", 1.0, "s")])


def _with_sanity(a: Assessment, passed: bool) -> Assessment:
    return Assessment(a.scenario, a.claim, a.metrics + [Metric("newton", 0.0, "", "x", passed, sanity=True)])


@pytest.mark.parametrize("a, verdict", [
    (_a(True, True, True), "reproduced"),
    (_with_sanity(_a(True, True, True), False), "reproduced"),  # a failed sanity check is not a failed claim
    (_with_sanity(_a(True, False, False), True), "not reproduced"),  # nor does a passed one count as a claim
    (Assessment("s", "c", _a(True, True).metrics, paper_figure=False), "not a paper figure"),
    (_a(True, True, False), "partly reproduced"),
    (_a(True, False, False), "not reproduced"),  # ran, but no criterion met
    (_a(False, True, True), "not reproduced"),  # the run did not complete
    (_a(True, claim=""), "not assessed"),  # no metrics function: only whether it ran
    (_a(False, claim=""), "not reproduced"),
])
def test_verdicts(a, verdict):
    assert a.verdict == verdict


@pytest.fixture(scope="module")
def short_squat(tmp_path_factory):
    out = tmp_path_factory.mktemp("squat")
    run_config(load_config(SQUAT, ["duration=1.5"]), out)
    return pd.read_csv(out / "trace.csv"), read_meta(out / "meta.json")


def test_simulated_squat_obeys_newton(short_squat):
    """DART integrates M v' = f_grf + f_push + M g: the logged forces explain the CoM velocity."""
    d, meta = short_squat
    r, _ = newton_residual(d, meta["total_mass"], meta["log_period"])
    assert r < 1e-3


def test_commanded_force_columns_are_the_reaction_on_the_robot_in_the_world_frame(short_squat):
    """gaf_*_cmd is the ground reaction the controller asks for (on the robot, +m g up when standing) and
    zmp_*_cmd the centre of pressure of its forces: on a squat that realises them, both sit where the
    simulator's measured ones do. A sign flip (the force on the ground) or a frame error (relative to the
    CoM) puts them 2 m g or the CoM's 0.7 m height away. Measured over the squat's first 1.5 s: mean vertical
    difference 1.1 % of m g, horizontal at most 0.9 %, ZMP at most 8.1 mm (the ramp's start)."""
    d, meta = short_squat
    weight = meta["total_mass"] * G
    assert abs((d.gaf_z_cmd - d.grf_z).mean()) < 0.02 * weight and d.gaf_z_cmd.mean() > 0.9 * weight
    assert (d.gaf_x_cmd - d.grf_x).abs().max() < 0.02 * weight
    rows = d.zmp_x.notna() & d.zmp_x_cmd.notna()
    assert (d.zmp_x_cmd - d.zmp_x)[rows].abs().max() < 0.01 and (d.zmp_y_cmd - d.zmp_y)[rows].abs().max() < 0.01


def test_squat_metrics_on_a_short_run(short_squat):
    """Every criterion is evaluated; a 1.5 s run fails the 10 s status criterion, so it is not reproduced."""
    d, meta = short_squat
    a = assess(d, meta)
    names = [m.name for m in a.metrics]
    assert a.scenario == "squat" and a.claim
    assert a.metrics[0].essential and a.metrics[0].passed is False and a.verdict == "not reproduced"
    assert len(a.criteria) == 11
    assert [m.name for m in a.sanity_checks] == ["measured ZMP inside the support polygon",
                                                  "Newton check, max over 0.1 s windows",
                                                  "energy balance: max residual / energy flow"]
    assert len(a.claims) == 8  # status, height (2), pitch, horizontal CoM, commanded ZMP, commanded GAF, passivity
    energy = a.metrics[names.index("energy balance: max residual / energy flow")]
    assert energy.passed and energy.value < 0.1  # % of the energy flow
    zmp = a.metrics[names.index("measured ZMP inside the support polygon")]
    assert zmp.value == pytest.approx(100.0) and zmp.passed
    ticks = a.metrics[names.index("control ticks")]
    assert ticks.value == int(round(1.5 / meta["control_period"])) + 1


def test_reach_metrics_on_a_synthetic_reach():
    """Left sole supporting, the right sole 1 mm above its 0.2 Hz target, the CoM over the left sole."""
    from repro.metrics import reach_metrics

    n = 801  # 4 s
    d = _blank(n)
    t = d.t.to_numpy()
    reaching = t >= 2.0
    d.loc[reaching, "rfoot_contact"] = 0.0
    for ax, amp in zip("xyz", (0.10, 0.05, 0.04)):
        d[f"swing_{ax}_des"] = amp * np.sin(2 * np.pi * 0.2 * t) + (0.1 if ax == "z" else 0.0)
        d[f"rfoot_{ax}"] = d[f"swing_{ax}_des"] + (0.001 if ax == "z" else 0.0)
    d["com_x"], d["com_y"] = d.lfoot_x + 0.01, d.lfoot_y  # 1 cm in front of the support sole's centre
    d["zmp_x"], d["zmp_y"] = d.lfoot_x, d.lfoot_y
    meta = {"status": "ok", "t_end": 4.0, "control_period": 0.001, "log_period": DT_LOG, "total_mass": MASS,
            "config": {"model": "model_i", "duration": 4.0,
                       "scenario": {"type": "reach", "support": "left", "shift_time": 1.5, "lift_time": 0.5}}}
    m = {x.name: x for x in reach_metrics(d, meta)}
    assert m["reaching rows on the support sole only"].value == pytest.approx(100.0)
    assert m["swing sole x vs target correlation"].value == pytest.approx(1.0)
    assert m["max swing-sole error"].value == pytest.approx(0.001) and "axis z" in m["max swing-sole error"].note
    assert m["max horizontal CoM distance from the support sole's centre"].value == pytest.approx(0.01)
    assert m["measured ZMP inside the support polygon"].value == pytest.approx(100.0)
    assert m["run completed (status ok)"].passed is False  # 4 s is not 20 s of reaching


def test_zmp_command_error_is_the_rms_distance_over_rows_with_both():
    d = _blank(4)
    d["zmp_x_cmd"], d["zmp_y_cmd"] = [0.0, 0.03, 0.0, np.nan], [0.0, 0.0, 0.04, 0.0]
    err, n = zmp_command_error(d)
    assert n == 3 and err == pytest.approx(np.sqrt((0.03 ** 2 + 0.04 ** 2) / 3))


def _commanded(d: pd.DataFrame, realised: float) -> pd.DataFrame:
    """Commanded reactions that the CoM motion of ``_free_body`` follows to the fraction ``realised``."""
    f = d[["grf_x", "grf_y", "grf_z"]].to_numpy()
    cmd = realised * f + (1 - realised) * np.array([0.0, 0.0, MASS * G])
    cmd = np.vstack([cmd[1:], cmd[-1:]])  # row k's command acts over (t_k, t_k+1], the grf of row k + 1
    d[["gaf_x_cmd", "gaf_y_cmd", "gaf_z_cmd"]] = cmd
    return d


def test_gaf_realisation_is_zero_when_the_motion_follows_the_command_and_one_when_it_ignores_it():
    """Measured from the CoM's velocity (not from grf_*): a command the point mass obeys scores 0,
    a constant command (the weight) that the forces ignore scores about 1."""
    ratio, e, s = gaf_realisation(_commanded(_free_body(), 1.0), MASS, DT_LOG)
    assert ratio < 1e-9 and s > 100.0
    d = _free_body()
    d[["gaf_x_cmd", "gaf_y_cmd"]] = 0.0
    d["gaf_z_cmd"] = MASS * G + np.random.default_rng(1).normal(0.0, 1.0, len(d))
    ratio, e, s = gaf_realisation(d, MASS, DT_LOG)
    assert ratio > 10.0  # the error is the whole random force, the command barely changes


def test_joint_limit_rows_count_a_joint_at_either_bound_of_its_urdf_range():
    from repro.metrics import AT_LIMIT, joint_limit_metrics, urdf_limits

    lim = urdf_limits("model_i")
    assert lim["left_knee_pitch"] == (0.02, 2.4) and lim["torso_pitch"] == (-0.8, 1.2)  # repro/model/model_i.urdf
    lo, hi = lim["left_knee_pitch"]
    trace = pd.DataFrame({"t": [0.0, 0.005, 0.01, 0.015],
                          "q_left_knee_pitch": [0.8, lo, lo + 0.5 * AT_LIMIT, 0.8],  # at the straight-leg bound twice
                          "q_torso_pitch": [0.0, 0.0, 0.0, 1.2],                   # at its upper bound once
                          "q_right_knee_pitch": [0.8, 0.8, lo + 2 * AT_LIMIT, 0.8]})  # near, not at
    (m,) = joint_limit_metrics(trace, {"config": {"model": "model_i"}})
    assert m.value == pytest.approx(75.0) and "most often left_knee_pitch, 50.0 %" in m.note
    assert joint_limit_metrics(trace, {"config": {"model": "no_such_model"}}) == []
