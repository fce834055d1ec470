"""``repro run --out``: checked before the run, an earlier run kept unless --force, replaced only whole (issue 22)."""
import json
import os
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from repro.cli import app
from repro.traces import atomic_write_all, check_out_dir, write_run

STAND = Path(__file__).resolve().parent.parent / "configs" / "stand_push.yaml"
runner = CliRunner()
SHORT = ["--set", "duration=0.02", "--set", "sim.loop=python"]


def _one_line(res):
    lines = [ln for ln in res.output.strip().splitlines() if ln.strip()]
    assert len(lines) == 1, res.output
    return lines[0]


def _bad_outs(tmp_path):
    a_file = tmp_path / "a_file"
    a_file.write_text("not a folder\n")
    return {"empty": ("", "--out ''"), "a file": (str(a_file), "is a file"),
            "under a file": (str(a_file / "sub"), "is a file"),
            "unwritable": ("/proc/repro-out", "cannot write")}


@pytest.mark.parametrize("case", ["empty", "a file", "under a file", "unwritable"])
def test_a_bad_out_is_refused_before_the_run_with_one_line(tmp_path, case, monkeypatch):
    out, words = _bad_outs(tmp_path)[case]
    monkeypatch.chdir(tmp_path)
    before = sorted(p.name for p in tmp_path.iterdir())
    res = runner.invoke(app, ["run", str(STAND), "--out", out, *SHORT])
    assert res.exit_code == 2, res.output
    line = _one_line(res)
    assert words in line and "running" not in res.output
    assert sorted(p.name for p in tmp_path.iterdir()) == before  # nothing written (not into the cwd either)
    assert (tmp_path / "a_file").read_text() == "not a folder\n"


def test_an_earlier_run_is_kept_without_force_and_replaced_with_it(tmp_path):
    out = tmp_path / "run"
    assert runner.invoke(app, ["run", str(STAND), "--out", str(out), *SHORT]).exit_code == 0
    first = (out / "trace.csv").read_bytes(), (out / "meta.json").read_bytes()
    res = runner.invoke(app, ["run", str(STAND), "--out", str(out), *SHORT, "--set", "duration=0.03"])
    assert res.exit_code == 2
    assert "earlier run" in _one_line(res) and "--force" in _one_line(res)
    assert ((out / "trace.csv").read_bytes(), (out / "meta.json").read_bytes()) == first
    res = runner.invoke(app, ["run", str(STAND), "--out", str(out), *SHORT, "--set", "duration=0.03", "--force"])
    assert res.exit_code == 0, res.output
    assert json.loads((out / "meta.json").read_text())["t_end"] == pytest.approx(0.03)
    assert sorted(p.name for p in out.iterdir()) == ["meta.json", "trace.csv"]  # no temporary file left


def test_a_failed_write_leaves_the_earlier_files_whole_and_no_temporary_file(tmp_path):
    write_run(tmp_path, ["t", "x"], np.array([[0.0, 1.0]]), {"status": "ok"})
    old = (tmp_path / "trace.csv").read_bytes(), (tmp_path / "meta.json").read_bytes()

    def dies(tmp):
        Path(tmp).write_text("half")
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        atomic_write_all([(tmp_path / "trace.csv", lambda tmp: Path(tmp).write_text("new trace")),
                          (tmp_path / "meta.json", dies)])
    assert ((tmp_path / "trace.csv").read_bytes(), (tmp_path / "meta.json").read_bytes()) == old
    assert sorted(os.listdir(tmp_path)) == ["meta.json", "trace.csv"]


def test_a_new_folder_under_a_writable_one_is_fine_and_not_made_by_the_check(tmp_path):
    out = tmp_path / "a" / "b"
    assert check_out_dir(out) == out
    assert not (tmp_path / "a").exists()


def test_a_sweep_into_a_file_is_refused_before_any_cell_runs(tmp_path):
    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    res = runner.invoke(app, ["sweep", str(STAND), "--grid", "duration=0.01,0.02", "--out", str(a_file)])
    assert res.exit_code == 2, res.output
    assert "is a file" in res.output.strip().splitlines()[-1]
    assert a_file.read_text() == "x"
