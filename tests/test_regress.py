"""Regression against stored references (repro/regress.py, `repro regress`).

Per figure config: a 1 s rerun must match the first second of data/reference/<name>.csv.gz
within the stated tolerances. A reference with com_z shifted by 1 cm must fail, naming com_z.
"""
import gzip
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from typer.testing import CliRunner

from repro.cli import app
from repro.config import load_config
from repro.errors import TraceMismatch
from repro.regress import (REFERENCE_DIR, ReferenceMissing, _write_reference, check, compare, compare_run, decimate,
                           load_tolerances, read_reference, reference_path, regress, tolerance_for)
from repro.run import run_config
from repro.traces import read_meta, read_trace

ROOT = Path(__file__).resolve().parent.parent
CONFIGS = sorted((ROOT / "configs").glob("*.yaml"))
SHORT = 1.0  # s, the short horizon
runner = CliRunner()


@pytest.fixture(scope="module")
def short_runs(tmp_path_factory):
    """One SHORT-second run per config, made on first use."""
    base = tmp_path_factory.mktemp("short")
    done = {}

    def get(name: str) -> Path:
        if name not in done:
            run_config(load_config(ROOT / "configs" / f"{name}.yaml", [f"duration={SHORT}"]), base / name)
            done[name] = base / name
        return done[name]
    return get


@pytest.mark.parametrize("config", CONFIGS, ids=[p.stem for p in CONFIGS])
def test_short_horizon_matches_the_stored_reference(config, short_runs):
    name = config.stem
    if not reference_path(name).is_file():
        pytest.skip(f"no data/reference/{name}.csv.gz yet: make it with `repro regress {name} --update` once stable")
    cmp = compare_run(name, short_runs(name), until=SHORT)
    assert cmp.ok, "\n".join(cmp.lines())
    assert cmp.t_to == pytest.approx(SHORT)


def _reference_from(run_dir: Path, ref_dir: Path, shift_com_z: float = 0.0) -> Path:
    """A reference folder made from a run (what --update writes), com_z optionally shifted (m)."""
    ref_dir.mkdir(parents=True)
    shutil.copy(REFERENCE_DIR / "tolerances.yaml", ref_dir / "tolerances.yaml")
    trace = read_trace(run_dir / "trace.csv")
    trace["com_z"] = trace["com_z"] + shift_com_z
    _write_reference("squat", trace, read_meta(run_dir / "meta.json"), ref_dir)
    return ref_dir


def test_a_run_matches_its_own_reference_exactly(short_runs, tmp_path):
    ref_dir = _reference_from(short_runs("squat"), tmp_path / "reference")
    cmp = check(compare_run("squat", short_runs("squat"), ref_dir))
    assert cmp.worst.deviation == 0.0


def test_com_z_shifted_by_1cm_fails_and_is_named(short_runs, tmp_path):
    ref_dir = _reference_from(short_runs("squat"), tmp_path / "reference", shift_com_z=0.01)
    cmp = compare_run("squat", short_runs("squat"), ref_dir)
    assert not cmp.ok
    assert [d.column for d in cmp.failures] == ["com_z"]
    assert cmp.worst.deviation == pytest.approx(0.01, abs=1e-8)
    with pytest.raises(TraceMismatch, match=r"com_z: actual .* m, expected .* m at t = .*tolerance 0.001 m"):
        check(cmp)


def test_cli_regress_exit_codes(tmp_path, short_runs):
    """`repro regress squat --duration 1`: 0 on the run's own reference, 1 with com_z + 1 cm, 2 with none."""
    ok_dir = _reference_from(short_runs("squat"), tmp_path / "ok")
    bad_dir = _reference_from(short_runs("squat"), tmp_path / "bad", 0.01)
    (tmp_path / "none").mkdir()
    res = runner.invoke(app, ["regress", "squat", "--duration", str(SHORT), "--reference-dir", str(ok_dir)])
    assert res.exit_code == 0, res.output
    res = runner.invoke(app, ["regress", "squat", "--duration", str(SHORT), "--reference-dir", str(bad_dir)])
    assert res.exit_code == 1 and "com_z: actual" in res.output
    res = runner.invoke(app, ["regress", "squat", "--reference-dir", str(tmp_path / "none")])
    assert res.exit_code == 2 and "--update" in res.output
    assert not reference_path("squat", tmp_path / "none").exists()  # comparing never writes a reference


def test_missing_reference_fails_before_simulating(tmp_path):
    with pytest.raises(ReferenceMissing, match="repro regress squat --update"):
        regress("squat", reference_dir=tmp_path, runs_dir=tmp_path / "runs")
    assert not (tmp_path / "runs").exists()


def test_update_needs_one_name_and_a_full_run():
    assert runner.invoke(app, ["regress", "all", "--update"]).exit_code == 2
    assert runner.invoke(app, ["regress", "squat", "--update", "--duration", "1"]).exit_code == 2


def test_reference_is_decimated_to_100_hz_and_written_deterministically(short_runs, tmp_path):
    a = _reference_from(short_runs("squat"), tmp_path / "a")
    b = _reference_from(short_runs("squat"), tmp_path / "b")
    assert reference_path("squat", a).read_bytes() == reference_path("squat", b).read_bytes()
    ref = read_reference("squat", a)
    assert np.diff(ref.t.to_numpy()) == pytest.approx(0.01, abs=1e-9)
    assert ref.t.iloc[-1] == pytest.approx(SHORT)
    assert gzip.decompress(reference_path("squat", a).read_bytes()).startswith(b"t,com_x,")


def test_decimate_keeps_multiples_of_the_period():
    d = pd.DataFrame({"t": np.round(np.arange(0, 1.0001, 0.005), 9), "x": np.arange(201.0)})
    kept = decimate(d, 0.01)
    assert len(kept) == 101 and (kept.x.to_numpy() == np.arange(0, 201, 2)).all()


def _tiny(t, **cols):
    return pd.DataFrame({"t": t, **cols})


def test_nan_matches_only_nan():
    tols = load_tolerances()
    t = [0.0, 0.01]
    assert compare(_tiny(t, swing_x_des=[np.nan, np.nan]), _tiny(t, swing_x_des=[np.nan, np.nan]), tols).ok
    cmp = compare(_tiny(t, swing_x_des=[np.nan, 0.1]), _tiny(t, swing_x_des=[np.nan, np.nan]), tols)
    assert not cmp.ok and cmp.worst.column == "swing_x_des" and cmp.worst.t == 0.01


def test_an_angle_across_pi_is_one_orientation_and_a_joint_angle_is_not_wrapped():
    """A sole's yaw of pi - 1e-4 against -pi + 1e-4 rad is 2e-4 rad apart (within the 2 mrad tolerance), not 6.28;
    a real 0.1 rad difference still fails; a joint angle 2 pi apart is a whole revolution, and fails."""
    tols = load_tolerances()
    t = [0.0, 0.01]
    near = np.pi - 1e-4
    assert compare(_tiny(t, lfoot_yaw=[0.0, near], torso_pitch_des=[0.0, -near]),
                   _tiny(t, lfoot_yaw=[0.0, -near], torso_pitch_des=[0.0, near]), tols).ok
    cmp = compare(_tiny(t, rfoot_roll=[0.0, near]), _tiny(t, rfoot_roll=[0.0, -near + 0.1]), tols)
    assert not cmp.ok and cmp.worst.deviation == pytest.approx(0.1 + 2e-4)  # across pi: 0.1 + 1e-4 + 1e-4
    assert not compare(_tiny(t, q_left_knee_pitch=[0.0, 0.3 + 2 * np.pi]), _tiny(t, q_left_knee_pitch=[0.0, 0.3]),
                       tols).ok


def test_a_trace_that_ends_early_is_a_mismatch():
    tols = load_tolerances()
    ref = _tiny([0.0, 0.01, 0.02], com_z=[0.7, 0.7, 0.7])
    cmp = compare(ref.iloc[:2], ref, tols)
    assert not cmp.ok and "no row at t = 0.020 s" in cmp.problems[0]
    assert compare(ref.iloc[:2], ref, tols, until=0.01).ok  # the short horizon only needs its own span


def test_the_worst_column_is_the_one_furthest_beyond_its_tolerance():
    """0.5 mm of CoM (half its 1 mm) is less severe than 3 N of force (0.6 of 5 N): the force is named."""
    tols = load_tolerances()
    t = [0.0, 0.01]
    ref = _tiny(t, com_x=[0.0, 0.0], grf_z=[736.0, 736.0])
    cmp = compare(_tiny(t, com_x=[0.0, 0.0005], grf_z=[736.0, 739.0]), ref, tols)
    assert cmp.ok and cmp.worst.column == "grf_z" and cmp.worst.t == 0.01


def test_every_trace_column_has_a_stated_tolerance_that_catches_1cm(short_runs):
    tols = load_tolerances()
    assert all(t.reason.strip() for t in tols)
    for col in read_trace(short_runs("squat") / "trace.csv").columns:
        tolerance_for(col, tols)
    for col in ("com_x", "com_y", "com_z", "base_z", "lfoot_x", "zmp_x"):
        assert tolerance_for(col, tols).tolerance < 0.01  # m


def test_every_tolerance_pattern_is_the_rule_of_some_reference_column():
    """First match wins, so a wide pattern listed before a narrow one shadows it (as `swing_*`, 1 mm,
    once hid `swing_f*`, 1 N, from the swing forces): every pattern must be the rule of a column."""
    from repro.regress import load_tolerances, tolerance_for

    tolerances = load_tolerances()
    used = set()
    for ref in sorted(REFERENCE_DIR.glob("*.csv.gz")):
        for column in pd.read_csv(ref, nrows=1).columns:
            used.add(tolerance_for(column, tolerances).pattern)
    assert [t.pattern for t in tolerances if t.pattern not in used] == []
