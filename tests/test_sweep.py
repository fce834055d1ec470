"""Parameter sweeps: grid expansion and validation, metrics, a real local Dask cluster, resume.

The cluster tests run the squat for 0.2-0.3 s per cell on 2 worker processes (about 15 s in
all). A crash is provoked by a grid value the schema accepts but the run cannot use (a URDF
path that does not exist): run_config raises ModelError inside the worker.
"""
from __future__ import annotations

import json

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from typer.testing import CliRunner

from repro.cli import app
from repro.errors import ConfigError
from repro.rendered import sources_digest
from repro.run import config_hash
from repro.studies import CELL_ID_LENGTH, expand_grid, load_study, parse_grid, study_cells
from repro.sweep import GENERIC_METRICS, generic_metrics, read_results, run_sweep
from repro.traces import trace_columns

ROOT = Path(__file__).resolve().parent.parent
SQUAT = ROOT / "configs" / "squat.yaml"
STUDIES = sorted((ROOT / "configs" / "studies").glob("*.yaml"))
runner = CliRunner()


# --- grids ----------------------------------------------------------------------------------------
def test_grid_values_are_read_as_yaml_and_split_outside_brackets():
    grid = parse_grid(["a.b=1,2.5,x", "c=[0, 1],[2,3]", "d='p,q',true"], "cli")
    assert grid == {"a.b": [1, 2.5, "x"], "c": [[0, 1], [2, 3]], "d": ["p,q", True]}


def test_cells_are_the_cartesian_product_with_values_read_back_from_the_config():
    cells = expand_grid(SQUAT, {"controller.com.kp_z": [1000, 2000, 4000], "controller.com.kd_z": [100, 200]})
    assert len(cells) == 6
    assert {(c.params["controller.com.kp_z"], c.params["controller.com.kd_z"]) for c in cells} == \
        {(p, d) for p in (1000.0, 2000.0, 4000.0) for d in (100.0, 200.0)}
    for c in cells:
        assert c.config.controller.com.kp_z == c.params["controller.com.kp_z"]
        assert c.sha256 == config_hash(c.config) and c.id == c.sha256[:CELL_ID_LENGTH]
    assert len({c.id for c in cells}) == 6


@pytest.mark.parametrize("grid,seeds,message", [
    ({"controller.com.kp_zz": [1, 2]}, 1, "controller.com.kp_zz: unknown key"),
    ({"controller.com.kp_z": [5000, -1]}, 1, "controller.com.kp_z = -1"),
    ({"duration": [1, 1.0]}, 1, "resolve to the same config"),
    ({"seed": [-1]}, 1, "seed = -1"),
], ids=["unknown key", "bad value", "duplicate cells", "negative seed"])
def test_bad_grid_is_a_config_error(grid, seeds, message):
    with pytest.raises(ConfigError, match=message.replace("[", r"\[")):
        expand_grid(SQUAT, grid, seeds=seeds)


@pytest.mark.parametrize("args", [["--grid", "controller.com.kp_zz=1,2"], ["--grid", "seed=-1,0"]],
                         ids=["unknown key", "seeds"])
def test_cli_rejects_bad_sweeps_with_exit_2_before_writing(tmp_path, args):
    out = tmp_path / "out"
    res = runner.invoke(app, ["sweep", str(SQUAT), "--out", str(out), *args])
    assert res.exit_code == 2, res.output
    assert not out.exists()


# --- metrics --------------------------------------------------------------------------------------
def test_generic_metrics_of_a_synthetic_trace():
    """A known tracking error A sin(w t) has max A and RMS A / sqrt(2) over whole periods."""
    t = np.arange(0.0, 2.0, 0.001)  # two periods of 1 Hz, s
    A = 0.01  # m
    df = pd.DataFrame(0.0, index=range(len(t)), columns=trace_columns([]))
    df["t"] = t
    df["com_x"] = 0.3 * t  # walking forward at 0.3 m/s
    df["com_x_des"] = np.nan  # not controlled: no error
    df["com_z"] = 0.8 + A * np.sin(2 * np.pi * t)
    df["com_z_des"] = 0.8
    df.loc[:199, "zmp_x"] = np.nan  # 200 of 2000 rows in flight
    df.loc[500, "push_y"] = -1000.0
    m = generic_metrics(df, {"status": "fell"})
    assert m["max_com_err_z"] == pytest.approx(A, rel=1e-5)
    assert m["rms_com_err_z"] == pytest.approx(A / np.sqrt(2), rel=1e-3)
    assert np.isnan(m["max_com_err_x"]) and m["max_com_err_y"] == 0.0
    assert m["zmp_nan_fraction"] == pytest.approx(0.1)
    assert m["mean_speed_x"] == pytest.approx(0.3)
    assert m["max_push"] == pytest.approx(1000.0)
    assert m["survived"] == 0.0
    assert set(m) == set(GENERIC_METRICS)


# --- a real local cluster -------------------------------------------------------------------------
@pytest.fixture(scope="module")
def client():
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as cluster, \
            Client(cluster) as c:
        yield c


def test_sweep_runs_on_dask_records_crashes_and_resumes(tmp_path, client):
    grid = {"duration": [0.2, 0.3], "model": ["model_i", "no_such_model.urdf"]}
    cells = expand_grid(SQUAT, grid)
    out = tmp_path / "sweep"
    first = run_sweep(cells, out, {"grid": grid}, client=client)
    table = read_results(out)

    # one row per cell, sorted by the parameters; the crashed cells do not stop the others
    assert list(table["duration"]) == [0.2, 0.2, 0.3, 0.3]
    assert list(table["model"]) == ["model_i", "no_such_model.urdf"] * 2
    assert list(table["status"]) == ["ok", "error", "ok", "error"]
    assert table["error"][1].startswith("ModelError: no_such_model.urdf: model file not found")
    ok = table[table.status == "ok"]
    assert np.allclose(ok["t_end"], [0.2, 0.3])
    assert (ok["survived"] == 1.0).all() and (ok["max_com_err_z"] < 0.05).all()  # a 0.3 s stand: mm-level error
    parquet = pd.read_parquet(out / "results.parquet")
    pd.testing.assert_frame_equal(parquet.where(parquet.notna(), np.nan), table, check_dtype=False)
    assert first.n_run == 4 and first.n_reused == 0

    # each finished cell is kept under its config hash
    by_id = {c.id: c for c in cells}
    for _, row in ok.iterrows():
        assert (out / "cells" / row.cell_id / "trace.csv").is_file()
        assert by_id[row.cell_id].params["duration"] == row.duration

    # "kill" one finished cell (its meta.json lost), then rerun: only it and the crashed ones run again
    killed, kept = ok.cell_id.iloc[0], ok.cell_id.iloc[1]
    (out / "cells" / killed / "meta.json").unlink()
    kept_mtime = (out / "cells" / kept / "meta.json").stat().st_mtime_ns
    csv_before = (out / "results.csv").read_bytes()
    second = run_sweep(cells, out, {"grid": grid}, client=client)
    assert second.n_reused == 1 and second.n_run == 3
    assert (out / "cells" / kept / "meta.json").stat().st_mtime_ns == kept_mtime
    assert (out / "cells" / killed / "meta.json").is_file()
    # the rerun cell is deterministic, so the table is byte for byte the same
    assert (out / "results.csv").read_bytes() == csv_before


def test_cli_sweep_reuses_finished_cells(tmp_path):
    out = tmp_path / "sweep"
    args = ["sweep", str(SQUAT), "--grid", "duration=0.2,0.25", "--workers", "2", "--out", str(out)]
    res = runner.invoke(app, args)
    assert res.exit_code == 0, res.output
    assert "2 ok; 0 reused, 2 run" in res.output
    metas = sorted((out / "cells").glob("*/meta.json"))
    assert len(metas) == 2
    mtimes = [m.stat().st_mtime_ns for m in metas]
    res = runner.invoke(app, args)
    assert res.exit_code == 0, res.output
    assert "2 ok; 2 reused, 0 run" in res.output
    assert [m.stat().st_mtime_ns for m in metas] == mtimes

    # a cell run by other repro sources (its meta.json's source_sha256, here as if the code had changed since) is run
    # again, not reused: the same config can give another trace after a change of a control law
    meta = json.loads(metas[0].read_text())
    assert meta["source_sha256"] == sources_digest()
    meta["source_sha256"] = "0" * 64
    metas[0].write_text(json.dumps(meta))
    res = runner.invoke(app, args)
    assert res.exit_code == 0, res.output
    assert "2 ok; 1 reused, 1 run" in res.output
    assert json.loads(metas[0].read_text())["source_sha256"] == sources_digest()

    # plots from the table: a line over one key, errors naming the valid choices
    res = runner.invoke(app, ["plot-sweep", str(out), "--x", "duration", "--metric", "max_com_err_z"])
    assert res.exit_code == 0, res.output
    assert (out / "max_com_err_z.png").stat().st_size > 1000
    res = runner.invoke(app, ["plot-sweep", str(out), "--x", "duration", "--metric", "nope"])
    assert res.exit_code == 2 and "rms_com_err_z" in res.output
    res = runner.invoke(app, ["plot-sweep", str(out), "--x", "kp_z", "--metric", "survived"])
    assert res.exit_code == 2 and "swept: duration" in res.output


def test_cli_sweep_with_another_controller_never_reuses_the_papers_cells(tmp_path):
    import json
    out = tmp_path / "sweep"
    base = ["sweep", str(SQUAT), "--grid", "duration=0.2,0.25", "--workers", "2", "--out", str(out)]
    pd_args = base + ["--controller", "repro.control.custom:JointPD"]
    res = runner.invoke(app, pd_args)
    assert res.exit_code == 0, res.output
    assert "2 ok; 0 reused, 2 run" in res.output
    metas = sorted((out / "cells").glob("*/meta.json"))
    assert [json.loads(m.read_text())["controller"] for m in metas] == ["repro.control.custom:JointPD"] * 2
    assert json.loads((out / "sweep.json").read_text())["controller"] == "repro.control.custom:JointPD"
    res = runner.invoke(app, pd_args)
    assert "2 ok; 2 reused, 0 run" in res.output
    # the same grid with the paper's controller: same config hashes, but the cells are run again
    res = runner.invoke(app, base)
    assert res.exit_code == 0, res.output
    assert "2 ok; 0 reused, 2 run" in res.output
    assert [json.loads(m.read_text())["controller"] for m in metas] == ["repro.control.controller:Controller"] * 2


def test_a_study_file_names_its_controller(tmp_path):
    import json
    study = tmp_path / "pd_study.yaml"
    study.write_text(f"""name: pd_study
base: {SQUAT}
controller: repro.control.custom:JointPD
set: {{duration: 0.2}}
grid: {{controller.com.kp_z: [5000]}}
metric: survived
x: controller.com.kp_z
""")
    out = tmp_path / "out"
    res = runner.invoke(app, ["sweep", str(study), "--workers", "1", "--out", str(out)])
    assert res.exit_code == 0, res.output
    (meta,) = (out / "cells").glob("*/meta.json")
    assert json.loads(meta.read_text())["controller"] == "repro.control.custom:JointPD"
    assert json.loads((out / "sweep.json").read_text())["controller"] == "repro.control.custom:JointPD"
    study.write_text(study.read_text().replace("custom:JointPD", "custom:Nope"))
    res = runner.invoke(app, ["sweep", str(study), "--workers", "1", "--out", str(tmp_path / "out2")])
    assert res.exit_code == 2 and "has no callable Nope" in res.output


def test_cli_sweep_controller_errors_exit_2(tmp_path):
    study = ROOT / "configs" / "studies" / "squat_com_gains.yaml"
    res = runner.invoke(app, ["sweep", str(study), "--controller", "repro.control.custom:JointPD"])
    assert res.exit_code == 2 and "--out DIR is required" in res.output
    res = runner.invoke(app, ["sweep", str(SQUAT), "--grid", "duration=0.2", "--out", str(tmp_path / "s"),
                              "--controller", "nope_module:X"])
    assert res.exit_code == 2 and "cannot import nope_module" in res.output
    assert not (tmp_path / "s").exists()


def test_heat_map_of_two_keys(tmp_path):
    from repro.plots.sweep import plot_sweep

    rows = [{"a": a, "b": b, "cell_id": f"{a}{b}", "status": "ok" if a * b < 6 else "fell", "t_end": 1.0,
             "fall_reason": None, "error": None, "survived": float(a * b < 6)} for a in (1, 2, 3) for b in (1, 2, 3)]
    path = plot_sweep(pd.DataFrame(rows), "a", "survived", tmp_path / "map.png", y="b")
    assert path.stat().st_size > 1000


def test_heat_map_keeps_a_null_key_as_its_first_row(tmp_path, monkeypatch):
    """A key swept over null (a switch off) and numbers: pandas drops NaN from a pivot's index; the heat map keeps
    the null cells, as its first row, labelled "null", with the failed cells hatched."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.patches import Rectangle
    import matplotlib.pyplot as plt
    from repro.plots import sweep

    rows = [{"a": a, "b": b, "cell_id": f"{a}{b}", "status": "fell" if b is None else "ok", "t_end": 1.0,
             "fall_reason": None, "error": None, "survived": float(b is not None)}
            for a in (1, 2) for b in (None, 0.5, 2.0)]
    figures = []
    save = sweep.save_png
    monkeypatch.setattr(sweep, "save_png", lambda fig, out: figures.append(fig) or save(fig, out))
    sweep.plot_sweep(pd.DataFrame(rows), "a", "survived", tmp_path / "map.png", y="b")
    ax = figures[0].axes[0]
    assert [t.get_text() for t in ax.get_yticklabels()] == ["null", "0.5", "2"]
    hatched = [p for p in ax.patches if isinstance(p, Rectangle) and p.get_hatch()]
    assert sorted((round(p.get_y() + 0.5), round(p.get_x() + 0.5)) for p in hatched) == [(0, 0), (0, 1)]
    plt.close("all")


def test_heat_map_slants_x_labels_only_when_they_would_overlap():
    from repro.plots.sweep import x_tick_style

    assert x_tick_style(["1", "2", "3"])["rotation"] == 0
    # push_recovery_walking's nine force labels (37 characters) overlapped side by side
    wide = ["-3000", "-2000", "-1500", "-1000", "0", "1000", "1500", "2000", "3000"]
    assert x_tick_style(wide)["rotation"] == 45 and x_tick_style(wide)["ha"] == "right"
    assert x_tick_style([str(i) for i in range(10)])["rotation"] == 45


def test_a_number_in_a_key_indexes_a_list(tmp_path):
    cfg = tmp_path / "squat.yaml"
    cfg.write_text(SQUAT.read_text().replace("\ninitial:\n", "\ninitial:\n  com_velocity: [0.0, 0.0, 0.0]\n"))
    cells = expand_grid(cfg, {"initial.com_velocity.1": [0.0, 0.1]})
    assert [c.config.initial.com_velocity for c in cells] == [[0.0, 0.0, 0.0], [0.0, 0.1, 0.0]]
    assert [c.params["initial.com_velocity.1"] for c in cells] == [0.0, 0.1]
    with pytest.raises(ConfigError, match="'3' is not an index of a list of 3 items"):
        expand_grid(cfg, {"initial.com_velocity.3": [0.0]})


def _candidates_study(tmp_path, body: str) -> Path:
    study = tmp_path / "cands.yaml"
    study.write_text(f"name: cands\nbase: {SQUAT}\nset: {{duration: 0.2}}\nmetric: survived\nx: duration\n" + body)
    return study


def test_candidates_are_one_axis_of_whole_override_sets(tmp_path):
    """Each candidate sets its fields together, one candidate a cell, crossed with the grid's other keys; the
    cell's parameter is the candidate's name, and {} is the base config."""
    study = load_study(_candidates_study(tmp_path, """candidates:
  base: {}
  stiff: {controller.com.kp_z: 8000.0, controller.com.kd_z: 800.0}
  soft: {controller.com.kp_z: 2000.0}
grid: {duration: [0.2, 0.3]}
"""))
    assert list(study.grid) == ["candidate", "duration"]  # the candidates' axis first
    cells = study_cells(study)
    assert [(c.params["candidate"], c.params["duration"]) for c in cells] == \
        [(n, d) for n in ("base", "stiff", "soft") for d in (0.2, 0.3)]
    com = {c.params["candidate"]: (c.config.controller.com.kp_z, c.config.controller.com.kd_z) for c in cells}
    base = expand_grid(SQUAT, {"duration": [0.2]})[0].config.controller.com
    assert com == {"base": (base.kp_z, base.kd_z), "stiff": (8000.0, 800.0), "soft": (2000.0, base.kd_z)}
    assert len({c.id for c in cells}) == 6


def test_cli_sweep_of_candidates_names_them_in_its_results(tmp_path):
    study = _candidates_study(tmp_path, "candidates:\n  base: {}\n  soft: {controller.com.kp_z: 2000.0}\n"
                                        "grid: {duration: [0.2]}\n")
    out = tmp_path / "out"
    res = runner.invoke(app, ["sweep", str(study), "--workers", "1", "--out", str(out)])
    assert res.exit_code == 0, res.output
    d = pd.read_csv(out / "results.csv")
    assert d.columns[0] == "candidate" and sorted(d.candidate) == ["base", "soft"] and (d.status == "ok").all()
    assert json.loads((out / "sweep.json").read_text())["candidates"]["soft"] == {"controller.com.kp_z": 2000.0}
    res = runner.invoke(app, ["tally", str(out)])
    assert res.exit_code == 0 and "| base |" in res.output and "| soft |" in res.output, res.output


@pytest.mark.parametrize("body,message", [
    ("candidates: {a: {}}\ngrid: {candidate: [a, b], duration: [0.2]}\n", "'b' is not one of the candidates"),
    ("grid: {candidate: [a], duration: [0.2]}\n", "the study names no candidates"),
    ("candidates: {a: {duration: 0.3}}\ngrid: {duration: [0.2]}\n", "candidates.a.duration: also a grid key"),
    ("candidates: {a: {controller.com.kp_zz: 1.0}}\ngrid: {duration: [0.2]}\n", "controller.com.kp_zz: unknown key"),
    ("candidates: {a: {}, b: {controller.com.kp_z: 5000.0}}\ngrid: {duration: [0.2]}\n", "resolve to the same config"),
], ids=["unknown name", "no candidates", "also a grid key", "unknown field", "two alike"])
def test_bad_candidates_are_config_errors(tmp_path, body, message):
    with pytest.raises(ConfigError, match=message):
        study_cells(load_study(_candidates_study(tmp_path, body)))


# --- shipped studies ------------------------------------------------------------------------------
WALKING_STAND_IN = """
scenario:
  type: walking
  pushes:
    - {start: 1.0, duration: 0.1, force: [1500.0, 0.0, 0.0]}
"""


@pytest.mark.parametrize("path", STUDIES, ids=[p.stem for p in STUDIES])
def test_shipped_study_expands_against_its_base_config(path, tmp_path):
    """Every key of every study is valid; a study of a config not written yet is checked on a stand-in."""
    from repro.config import SCENARIOS

    study = load_study(path)
    assert study.metric in GENERIC_METRICS, "a study's metric must exist for every scenario"
    if not study.base_path().is_file():
        if "walking" not in SCENARIOS:
            pytest.skip(f"{study.base} does not exist yet, nor the walking scenario")
        stand_in = tmp_path / "walking.yaml"  # the squat's sections with a walking scenario
        stand_in.write_text(SQUAT.read_text().split("\nscenario:")[0] + WALKING_STAND_IN)
        study = study.model_copy(update={"base": str(stand_in)})
    cells = study_cells(study)
    assert len(cells) == np.prod([len(v) for v in study.grid.values()]) * study.seeds
