"""Walking (Figs. 11-12) and standing-push metrics (repro/metrics.py) on synthetic traces whose answers are known.

The synthetic walk: a 75 kg point mass whose logged ground force and pushes integrate exactly to its
logged velocity (so the Newton residual is 0), stepping every 0.5 s (left first) with the ZMP at the
stance sole's centre and the swing sole 5 cm up; pushes are box forces logged as means over each
5 ms period, as the runner logs them.
"""
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from repro.config import load_config
from repro.assess import assess
from repro.metrics import (G, detect_pushes, flat_sole_share, max_stance_roll, mean_forward_speed, step_statistics)
from repro.traces import BASE_COLUMNS

CONFIGS = Path(__file__).resolve().parent.parent / "configs"
MASS = 75.0  # kg
DT = 0.005  # s, log period of the walking configs
ROWS_PER_STEP = 100  # 0.5 s per step
WALK_EXTRAS = ["stance", "touchdowns", "d_xy", "swing_fx", "swing_fy", "swing_fz", "zmp_balance_x", "zmp_balance_y", "yaw_moment"]


def _config(name: str, overrides=()) -> dict:
    return load_config(CONFIGS / f"{name}.yaml", list(overrides)).model_dump(mode="json")


def _meta(cfg: dict, t_end: float, status: str = "ok", fall_reason=None) -> dict:
    return {"config": cfg, "status": status, "t_end": t_end, "fall_reason": fall_reason, "total_mass": MASS,
            "log_period": DT, "control_period": 0.001, "physics_step": 0.0005, "wall_time_s": 1.0}


def box_means(t: np.ndarray, start: float, duration: float, force, dt: float = DT) -> np.ndarray:
    """n x 3: the mean of a box force (N) held over [start, start + duration) over each period (t - dt, t]."""
    overlap = np.clip(np.minimum(t, start + duration) - np.maximum(t - dt, start), 0.0, None)
    overlap[0] = 0.0  # the first row has no period before it
    return np.outer(overlap / dt, force)


def walk_trace(cfg: dict, velocity=None, pushes=None) -> pd.DataFrame:
    """The synthetic walk over cfg's duration. ``velocity(t)`` (m/s, n x 2): the horizontal CoM velocity
    the ground force produces (default: 0.5 m/s forward plus what the pushes add); ``pushes``: the
    pushes logged (default: the config's)."""
    n = int(round(cfg["duration"] / DT)) + 1
    i = np.arange(n)
    t = i * DT
    pushes = cfg["scenario"]["pushes"] if pushes is None else pushes
    push = sum((box_means(t, p["start"], p["duration"], p["force"]) for p in pushes), np.zeros((n, 3)))
    if velocity is None:  # the ground holds the weight only; the pushes change the velocity
        v = np.array([0.5, 0.0]) + np.cumsum(push[:, :2] * DT / MASS, axis=0)
    else:
        v = velocity(t)
    grf = np.zeros((n, 3))
    grf[1:, :2] = MASS * np.diff(v, axis=0) / DT - push[1:, :2]
    grf[:, 2] = MASS * G
    com = np.vstack([np.zeros((1, 2)), np.cumsum(0.5 * (v[1:] + v[:-1]) * DT, axis=0)])
    d = pd.DataFrame(0.0, index=range(n), columns=BASE_COLUMNS + WALK_EXTRAS)
    d["t"] = t
    d[["com_x", "com_y"]], d["com_z"] = com, 0.74
    d[["com_vx", "com_vy"]] = v
    d[["grf_x", "grf_y", "grf_z"]] = grf
    d[["push_x", "push_y", "push_z"]] = push
    td = i // ROWS_PER_STEP
    stance = td % 2  # 0 left, 1 right
    first = td * ROWS_PER_STEP  # row of the touchdown that began this stance
    sole = com[first]  # the stance sole lands under the CoM
    d["touchdowns"], d["stance"] = td.astype(float), stance.astype(float)
    for side, k in (("l", 0), ("r", 1)):
        on = stance == k
        d[f"{side}foot_x"] = np.where(on, sole[:, 0], com[:, 0])
        d[f"{side}foot_y"] = np.where(on, sole[:, 1], com[:, 1]) + (0.05 if k == 0 else -0.05)
        d[f"{side}foot_z"] = np.where(on, 0.0, 0.05)
        d[f"{side}foot_contact"] = on.astype(float)
    d["zmp_x"] = np.where(stance == 0, d.lfoot_x, d.rfoot_x)
    d["zmp_y"] = np.where(stance == 0, d.lfoot_y, d.rfoot_y)
    return realised(d)


def realised(d: pd.DataFrame) -> pd.DataFrame:
    """The trace with commanded forces that the ground realises exactly: the commanded ZMP is the measured
    one, and row k's commanded reaction is the mean ground force over the next period (t_k, t_k+1]."""
    d["zmp_x_cmd"], d["zmp_y_cmd"] = d.zmp_x, d.zmp_y
    grf = d[["grf_x", "grf_y", "grf_z"]].to_numpy()
    d[["gaf_x_cmd", "gaf_y_cmd", "gaf_z_cmd"]] = np.vstack([grf[1:], grf[-1:]])
    return d


def _by_name(a):
    return {m.name: m for m in a.metrics}


PUSHES = "pushes in push_x, push_y, push_z as configured"
SPEED_BEFORE = "mean forward CoM speed before the first push"
SPEED_LAST = "mean forward CoM speed over the last 2 s"


def test_walking_has_metrics_and_a_claim_per_figure():
    push_cfg, speed_cfg = _config("push_walking"), _config("speed_walking")
    a = assess(walk_trace(push_cfg), _meta(push_cfg, push_cfg["duration"]))
    assert a.claim.startswith("Fig. 11") and "1500 N" in a.claim
    b = assess(walk_trace(speed_cfg, lambda t: np.column_stack([np.ones_like(t), 0 * t])), _meta(speed_cfg, speed_cfg["duration"]))
    assert b.claim.startswith("Fig. 12") and "1 m/s" in b.claim


def test_a_walk_through_all_five_pushes_is_reproduced_with_its_gait_numbers():
    cfg = _config("push_walking")
    a = assess(walk_trace(cfg), _meta(cfg, cfg["duration"]))
    m = _by_name(a)
    assert a.verdict == "reproduced", [(x.name, x.value, x.passed) for x in a.criteria]
    assert m["touchdowns (support exchanges)"].value == 38  # one every 0.5 s over 19 s
    assert m[SPEED_BEFORE].value == pytest.approx(0.5, abs=1e-12)
    assert m[PUSHES].value == 5 and m[PUSHES].passed
    assert m["mean step time"].value == pytest.approx(0.5, abs=1e-12)
    assert m["mean step length"].value == pytest.approx(0.25, abs=1e-12)  # 0.5 m/s x 0.5 s
    assert m["measured ZMP inside the support polygon (rows in contact)"].value == 100.0
    assert m["Newton check, max over 0.1 s windows"].value < 1e-9
    # after the five pushes (dv = F T / M): vx 0.5 - 2 + 2, vy -4/3 + 4/3 - 2/3
    assert m["forward CoM velocity at the end"].value == pytest.approx(0.5, abs=1e-9)


def test_each_push_is_found_with_its_start_duration_and_force():
    cfg = _config("push_walking")
    seen = detect_pushes(walk_trace(cfg), DT)
    assert len(seen) == 5
    for s, p in zip(seen, cfg["scenario"]["pushes"]):
        assert s.start == pytest.approx(p["start"], abs=1e-9) and s.duration == pytest.approx(p["duration"], abs=1e-9)
        assert np.allclose(s.force, p["force"], atol=1e-9)
    assert [round(s.direction) for s in seen] == [180, 0, -90, 90, -90]


def test_push_edges_between_log_rows_are_recovered():
    """A push from 4.0013 s for 0.1021 s covers its first and last periods partly: the edges come back exactly."""
    t = np.arange(1001) * DT
    push = box_means(t, 4.0013, 0.1021, [0.0, 700.0, 0.0])
    d = pd.DataFrame({"t": t, "push_x": push[:, 0], "push_y": push[:, 1], "push_z": push[:, 2]})
    [s] = detect_pushes(d, DT)
    assert s.start == pytest.approx(4.0013, abs=1e-9) and s.duration == pytest.approx(0.1021, abs=1e-9)
    assert s.magnitude == pytest.approx(700.0, abs=1e-9) and s.direction == pytest.approx(90.0)


@pytest.mark.parametrize("change, why", [
    ({"force": [-1490.0, 0.0, 0.0]}, "10 N weaker"),
    ({"start": 4.0 + 2 * DT}, "two log periods late"),
    ({"duration": 0.1 + 2 * DT}, "two log periods longer"),
    ({"force": [0.0, -1500.0, 0.0]}, "from the left instead of the front"),
])
def test_a_push_not_as_configured_fails_that_criterion_only(change, why):
    cfg = _config("push_walking")
    logged = [dict(p) for p in cfg["scenario"]["pushes"]]
    logged[0].update(change)
    a = assess(walk_trace(cfg, pushes=logged), _meta(cfg, cfg["duration"]))
    m = _by_name(a)
    assert m[PUSHES].passed is False and m[PUSHES].value == 4, why
    assert [x.name for x in a.criteria if not x.passed] == [PUSHES], why
    assert a.verdict == "partly reproduced"


def test_an_unconfigured_push_fails_the_push_criterion():
    cfg = _config("push_walking")
    logged = cfg["scenario"]["pushes"] + [{"start": 2.0, "duration": 0.1, "force": [300.0, 0.0, 0.0]}]
    m = _by_name(assess(walk_trace(cfg, pushes=logged), _meta(cfg, cfg["duration"])))
    assert m[PUSHES].value == 5 and m[PUSHES].passed is False and "not configured: 300 N" in m[PUSHES].note


def test_a_fall_after_the_first_push_is_not_reproduced_and_says_when():
    cfg = _config("push_walking")
    d = walk_trace(cfg)
    d = d[d.t <= 4.705 + 1e-9]
    a = assess(d, _meta(cfg, 4.705, "fell", "CoM height 0.442 m below 60% of its initial 0.738 m"))
    m = _by_name(a)
    assert a.verdict == "not reproduced"
    status = a.metrics[0]
    assert status.essential and status.passed is False and "0.705 s after push 1 (1500 N) began" in status.note
    assert m[PUSHES].value == 1 and m[PUSHES].note.count("after the end of the run") == 4
    assert m[SPEED_BEFORE].passed  # the gait before the push is still measured
    assert m["touchdowns (support exchanges)"].value == 9


def test_too_few_touchdowns_fail():
    cfg = _config("push_walking", ["duration=4.9", "scenario.pushes=[]"])
    m = _by_name(assess(walk_trace(cfg), _meta(cfg, cfg["duration"])))
    assert m["touchdowns (support exchanges)"].value == 9 and m["touchdowns (support exchanges)"].passed is False


@pytest.mark.parametrize("speed, lo_hi_ok", [(0.35, False), (0.45, True), (0.65, False)])
def test_speed_before_the_first_push_is_judged_against_0_4_to_0_6(speed, lo_hi_ok):
    cfg = _config("push_walking")
    v0 = np.array([speed, 0.0])
    d = walk_trace(cfg, lambda t: v0 + np.cumsum(sum(box_means(t, p["start"], p["duration"], p["force"])
                                                     for p in cfg["scenario"]["pushes"])[:, :2] * DT / MASS, axis=0))
    m = _by_name(assess(d, _meta(cfg, cfg["duration"])))
    assert m[SPEED_BEFORE].value == pytest.approx(speed, abs=1e-12) and m[SPEED_BEFORE].passed is lo_hi_ok


def _ramp_then(v_final: float):
    """0.5 m/s ramping to v_final over 3 s, then held (the ground force makes the change)."""
    def v(t):
        return np.column_stack([0.5 + (v_final - 0.5) * np.minimum(1.0, t / 3.0), np.zeros_like(t)])
    return v


def _speed_variants(speeds=(0.7, 1.3)):
    """Fig. 12's extra runs (repro.metrics.walking_variants), synthetic walks reaching each asked speed."""
    out = {}
    for v in speeds:
        cfg = _config("speed_walking", [f"scenario.speed={v:g}"])
        out[f"speed{v:g}"] = (walk_trace(cfg, _ramp_then(v)), _meta(cfg, cfg["duration"]))
    return out


@pytest.mark.parametrize("v_final, ok", [(1.0, True), (1.08, True), (0.85, False), (1.15, False)])
def test_speed_walking_is_judged_over_the_last_2_s(v_final, ok):
    cfg = _config("speed_walking")
    a = assess(walk_trace(cfg, _ramp_then(v_final)), _meta(cfg, cfg["duration"]), _speed_variants())
    m = _by_name(a)
    assert m[SPEED_LAST].value == pytest.approx(v_final, abs=1e-12) and m[SPEED_LAST].passed is ok
    assert m[PUSHES].passed is True and m[PUSHES].value == 1  # Fig. 12's push is a claim: it must be applied
    assert m["mean step length"].value == pytest.approx(0.5 * v_final, abs=1e-9)
    assert a.verdict == ("reproduced" if ok else "partly reproduced"), [(x.name, x.passed) for x in a.claims]


@pytest.mark.parametrize("speeds, missing", [((0.7, 1.3), None), ((0.9, 1.3), "0.7"), ((0.7,), "1.3")])
def test_fig12_asks_the_same_config_for_other_speeds(speeds, missing):
    """A gait that walks 0.9 m/s when asked for 0.7, or a variant that was not run, fails that claim."""
    cfg = _config("speed_walking")
    runs = _speed_variants(speeds)
    if speeds == (0.9, 1.3):  # the 0.7 m/s run walks at 0.9 m/s
        runs["speed0.7"] = runs.pop("speed0.9")
    a = assess(walk_trace(cfg, _ramp_then(1.0)), _meta(cfg, cfg["duration"]), runs)
    other = {x.name: x for x in a.claims if x.name.startswith("asked for")}
    assert len(other) == 2
    failed = [n for n, x in other.items() if not x.passed]
    assert failed == ([] if missing is None else [f"asked for {missing} m/s: mean forward CoM speed over the last 2 s"])
    assert a.verdict == ("reproduced" if missing is None else "partly reproduced")


def test_fig12_without_the_push_is_not_reproduced():
    """The verdict counts Fig. 12's push: a run without it fails the push claim."""
    cfg = _config("speed_walking")
    a = assess(walk_trace(cfg, _ramp_then(1.0), pushes=[]), _meta(cfg, cfg["duration"]), _speed_variants())
    assert _by_name(a)[PUSHES].passed is False and a.verdict == "partly reproduced"


def test_a_ground_that_does_not_realise_the_command_fails_both_command_claims():
    cfg = _config("push_walking")
    d = walk_trace(cfg)
    d["zmp_x_cmd"] = d.zmp_x + 0.05  # the CoP 5 cm behind the commanded one
    d["gaf_z_cmd"] = d.gaf_z_cmd + 300.0 * np.sin(2 * np.pi * d.t)  # a commanded change the ground ignores
    m = _by_name(assess(d, _meta(cfg, cfg["duration"])))
    assert m["measured ZMP vs ZMP of the commanded contact forces, RMS"].value == pytest.approx(0.05)
    assert m["measured ZMP vs ZMP of the commanded contact forces, RMS"].passed is False
    g = m["ground reaction: RMS error / RMS commanded change"]
    assert g.passed is False and g.value > 0.9


def test_speed_walking_that_fell_reports_its_last_2_s_and_fails():
    cfg = _config("speed_walking")
    d = walk_trace(cfg, _ramp_then(1.0))
    d = d[d.t <= 6.0 + 1e-9]
    m = _by_name(assess(d, _meta(cfg, 6.0, "fell", "CoM height")))
    assert m[SPEED_LAST].value == pytest.approx(1.0, abs=1e-12)  # 4-6 s, the speed is right there ...
    assert m[SPEED_LAST].passed is False and "asked: 10-12 s" in m[SPEED_LAST].note  # ... but not the asked window


def test_speed_walking_that_fell_within_2_s_reports_its_steps_over_the_run():
    """A run that ends before the last 2 s it is judged over (the printed configs fall at 1.3 s): the step numbers and
    the roll window are those of the whole run, not of an empty window that starts after its end."""
    cfg = _config("speed_walking")
    d = walk_trace(cfg, _ramp_then(1.0))
    d = d[d.t <= 1.6 + 1e-9]
    m = _by_name(assess(d, _meta(cfg, 1.6, "fell", "CoM height")))
    assert np.isfinite(m["mean step time"].value) and "over t = 0-1.6 s" in m["mean step time"].note
    assert "over t = 0-1.6 s" in m["max stance-sole roll"].note


def test_mean_forward_speed_is_along_the_initial_velocity():
    d = pd.DataFrame({"t": [0.0, 1.0, 2.0], "com_x": [0.0, 0.3, 0.6], "com_y": [0.0, 0.4, 0.8]})
    assert mean_forward_speed(d, 0.0, 2.0, np.array([0.6, 0.8])) == pytest.approx(0.5)
    assert mean_forward_speed(d, 0.0, 2.0, np.array([1.0, 0.0])) == pytest.approx(0.3)
    assert np.isnan(mean_forward_speed(d, 0.0, 3.0, np.array([1.0, 0.0])))  # beyond the trace


def test_step_statistics_count_each_rise_of_the_touchdowns_column():
    t = np.arange(11) * 0.1
    d = pd.DataFrame({"t": t, "com_x": 0.5 * t, "com_y": 0 * t,
                      "touchdowns": [0, 0, 1, 1, 3, 3, 3, 4, 4, 5, 5]})  # a double exchange at 0.4 s
    n, step_t, step_l = step_statistics(d, 0.0, 1.0, np.array([1.0, 0.0]))
    assert n == 5
    assert step_t == pytest.approx((0.9 - 0.2) / 4) and step_l == pytest.approx(0.5 * 0.7 / 4)


def test_max_stance_roll_reads_the_stance_sole_only():
    cfg = _config("push_walking")
    d = walk_trace(cfg)
    d.loc[d.stance == 0, "rfoot_roll"] = 0.5  # the swing sole swings about: not counted
    d.loc[d.stance == 1, "lfoot_roll"] = -0.6
    k = int(np.flatnonzero(d.stance.to_numpy() == 1)[10])
    d.loc[k, "rfoot_roll"] = -0.12
    roll, when = max_stance_roll(d)
    assert roll == pytest.approx(0.12) and when == pytest.approx(d.t[k])


def test_flat_sole_share_counts_contact_rows_by_their_tilt():
    """The share of the contact rows whose sole tilts < 0.1 rad: a sole out of contact is not counted, however it
    is tilted; a roll and a pitch of 0.08 rad each tilt the sole by 0.113 rad (flat by either angle alone);
    the figure is reported among the walking numbers, not as a claim."""
    cfg = _config("push_walking")
    d = walk_trace(cfg)
    lc, rc = d.lfoot_contact.to_numpy() > 0.5, d.rfoot_contact.to_numpy() > 0.5
    n = int(lc.sum() + rc.sum())
    assert flat_sole_share(d) == (100.0, 0.0)
    d.loc[~lc, "lfoot_pitch"] = -0.4  # the swinging sole, toe up: not counted
    assert flat_sole_share(d)[0] == 100.0
    left = np.flatnonzero(lc)
    d.loc[left[:40], "lfoot_pitch"] = -0.25  # landing heel first
    d.loc[left[40:60], ["lfoot_roll", "lfoot_pitch"]] = 0.08
    share, tilt = flat_sole_share(d)
    assert share == pytest.approx(100.0 * (n - 60) / n)
    assert tilt == pytest.approx(0.25)  # the median tilted row
    m = _by_name(assess(d, _meta(cfg, cfg["duration"])))
    flat = m["soles in contact lying flat (tilt < 0.1 rad)"]
    assert flat.passed is None and flat.value == pytest.approx(share) and ">= 95 %" in flat.note


def test_zmp_outside_the_stance_sole_is_counted():
    """ZMP 10 cm beside the stance sole on 2 % of the contact rows: 98 % inside, below the 99 % criterion."""
    cfg = _config("push_walking")
    d = walk_trace(cfg)
    rows = d.index[::50]  # 2 % of the rows
    d.loc[rows, "zmp_y"] += 0.10
    m = _by_name(assess(d, _meta(cfg, cfg["duration"])))
    z = m["measured ZMP inside the support polygon (rows in contact)"]
    assert z.value == pytest.approx(100 * (1 - len(rows) / len(d)), abs=1e-9) and z.passed is False


# --- standing push -----------------------------------------------------------------------------------
def stand_trace(cfg: dict, direction_deg: float | None = None) -> pd.DataFrame:
    """Standing still on both soles, the ground cancelling the push exactly (so Newton holds, v = 0)."""
    sc = cfg["scenario"]
    n = int(round(cfg["duration"] / DT)) + 1
    t = np.arange(n) * DT
    a = np.radians(sc["push_direction"] if direction_deg is None else direction_deg)
    push = box_means(t, sc["push_start"], sc["push_duration"], sc["push_force"] * np.array([np.cos(a), np.sin(a), 0.0]))
    d = pd.DataFrame(0.0, index=range(n), columns=BASE_COLUMNS)
    d["t"], d["com_z"] = t, 0.76
    d[["push_x", "push_y", "push_z"]] = push
    d[["grf_x", "grf_y"]] = -push[:, :2]
    d["grf_z"] = MASS * G
    d["lfoot_y"], d["rfoot_y"] = 0.09, -0.09
    d["lfoot_contact"] = d["rfoot_contact"] = 1.0
    return realised(d)


def test_a_standing_push_as_configured_is_reproduced():
    cfg = _config("stand_push", ["scenario.push_direction=135"])
    a = assess(stand_trace(cfg), _meta(cfg, cfg["duration"]))
    m = _by_name(a)
    assert a.verdict == "not a paper figure" and a.claim.startswith("Not a paper figure")
    assert all(x.passed for x in a.criteria), [(x.name, x.passed) for x in a.criteria]
    assert m[PUSHES].value == 1 and "200 N towards 135 deg at 1.000 s for 0.100 s" in m[PUSHES].note
    assert m["Newton check, max over 0.1 s windows"].value < 1e-9


def test_a_standing_push_in_another_direction_fails():
    cfg = _config("stand_push", ["scenario.push_direction=135"])
    m = _by_name(assess(stand_trace(cfg, direction_deg=0.0), _meta(cfg, cfg["duration"])))
    assert m[PUSHES].passed is False and m[PUSHES].value == 0
