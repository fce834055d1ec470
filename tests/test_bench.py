"""``repro bench`` runs on a tiny setting and writes the figures it promises (issue 9).

Timing values are not checked against targets here (that is ``make bench``); only that they are
there, positive, and ordered as the loop implies: a closed-loop step contains a DART step.
"""
from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from repro.bench import KEYS, QP_CASES, config_paths, qp_step_us, run_bench
from repro.cli import app
from repro.errors import ConfigError

TINY = ["--steps", "300", "--repeats", "1", "--duration", "0.05", "--only", "squat", "--qp-runs", "2", "--qp-duration", "0.05"]


def test_bench_cli_writes_json_with_the_keys(tmp_path):
    out = tmp_path / "bench.json"
    res = CliRunner().invoke(app, ["bench", "--json", str(out), *TINY])
    assert res.exit_code == 0, res.output
    data = json.loads(out.read_text())
    assert set(KEYS) <= set(data)
    assert set(data["realtime_factor"]) == {"squat"}
    assert data["bare_step_us"] > 0 and data["controller_tick_us"] > 0 and data["realtime_factor"]["squat"] > 0
    # the closed loop does the bare step and more (contact, controller) every physics step
    assert data["closed_loop_step_us"] > data["bare_step_us"]
    # a step with the world's own contact model (the corner springs, computed outside DART) is DART's step and more
    assert data["bare_contact_step_us"] > data["bare_step_us"]
    assert data["ratio_closed_to_bare_contact"] == pytest.approx(data["closed_loop_step_us"] / data["bare_contact_step_us"])
    assert data["configs"]["squat"]["t_end"] == pytest.approx(0.05)
    for key in ("bare_step_us", "closed_loop_step_us", "controller_tick_us"):
        assert key in res.output
    # the machine's timing tail: an empty interval, per clock, ordered statistics
    for clock in ("wall", "cpu"):
        e = data["machine"]["empty_interval_us"][clock]
        assert 0 <= e["median"] <= e["p99_9"] <= e["max"] and e["spikes_per_s"] >= 0
    assert "empty timed interval" in res.output
    # the CPU-dependent kernels the timings ran (repro/__init__.py): numpy's AVX-512 ones never, once repro is imported
    k = data["machine"]["kernels"]
    assert not {"X86_V4", "AVX512_ICL", "AVX512_SPR"} & set(k["numpy_dispatch"]) and "OpenBLAS" in res.output
    assert set(data["qp_step_us"]["cases"]) == {c[0] for c in QP_CASES} and "QP step per control tick" in res.output


def test_bench_every_config_by_default_and_unknown_names_rejected():
    assert {p.stem for p in config_paths()} >= {"squat"}
    with pytest.raises(ConfigError, match="no-such-config"):
        run_bench(steps=1, repeats=1, duration=0.001, only=["no-such-config"])
    res = CliRunner().invoke(app, ["bench", "--only", "no-such-config", "--repeats", "1", "--steps", "1"])
    assert res.exit_code == 2


def test_qp_step_timing_takes_the_per_tick_minimum_of_identical_runs():
    """Two runs of a short push with the QP: the same ticks solve in both (the runs are identical
    but for the timing columns), and the per-tick minimum is at most what either run measured."""
    case = ("short push", "stand_push.yaml", ["duration=0.3", "scenario.push_start=0.05", "scenario.push_force=400",
                                              "scenario.push_direction=0"])
    r = qp_step_us(2, cases=[case])
    c = r["cases"]["short push"]
    assert c["ticks"] == 301 and 0 < c["solved_ticks"] < c["ticks"]
    assert sum(c["levels"].values()) == c["ticks"] and c["budget_us"] == pytest.approx(200.0)
    low = c["min_over_runs_solved"]
    assert 0 < low["median"] <= low["p99"] <= low["max"] <= c["min_over_runs_all_max"] == r["max_us"]
    for measured, run_max in zip(c["measured_solved"], c["measured_all_max"]):
        assert low["median"] <= measured["median"] and low["max"] <= measured["max"] <= run_max
    assert r["within_budget"] == (r["max_us"] <= 200.0)


def test_each_config_is_timed_against_the_bare_step_of_its_own_world():
    """squat_full_body steps DART's constraint contact (model II): its bare step is the contact solve, many times the
    corner-spring world's step (about 330 us against 17 us, docs/performance.md); a bench that timed every config
    against model I's corner-spring step would give the two the same bare step."""
    res = run_bench(steps=300, repeats=3, duration=0.02, only=["squat", "squat_full_body"], qp_runs=0, tail_samples=1000)
    squat, full = res["configs"]["squat"], res["configs"]["squat_full_body"]
    assert squat["bare_step_us"] == res["bare_step_us"]  # the bench config's own world
    assert full["bare_step_us"] > 3 * squat["bare_step_us"]
    for r in (squat, full):
        assert r["ratio_closed_to_bare"] == pytest.approx(r["closed_loop_step_us"] / r["bare_step_us"])
        assert r["ratio_closed_to_bare_contact"] == pytest.approx(r["closed_loop_step_us"] / r["bare_contact_step_us"])
    # DART's constraint contact is solved inside its step: that world's step with its contact model is the bare step;
    # the corner springs are computed outside DART's step, which their world's contact step adds
    assert full["bare_contact_step_us"] == full["bare_step_us"]
    assert squat["bare_contact_step_us"] > squat["bare_step_us"]


def test_bench_header_names_the_bench_configs_loop_when_it_is_not_among_only(tmp_path):
    """The closed-loop figures come from configs/squat.yaml (compiled); with ``--only reach`` the header still
    says which loop they were measured in."""
    out = tmp_path / "bench.json"
    res = CliRunner().invoke(app, ["bench", "--json", str(out), "--steps", "50", "--repeats", "1", "--duration",
                                   "0.02", "--only", "reach", "--qp-runs", "0"])
    assert res.exit_code == 0, res.output
    assert json.loads(out.read_text())["bench_loop"] == "compiled"
    assert "configs/squat.yaml (compiled loop)" in res.output.splitlines()[0]
