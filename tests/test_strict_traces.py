"""Traces and references are read strictly (issue 22): a cut, malformed or corrupt file is exit 2 naming it and its first bad line;
a reference shorter than the span compared, or with other columns, is a mismatch, never "within tolerance"."""
import gzip
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from typer.testing import CliRunner

from repro.cli import app
from repro.regress import compare, load_tolerances
from repro.traces import BASE_COLUMNS, BadTrace, csv_text, read_trace

ROOT = Path(__file__).resolve().parent.parent
runner = CliRunner()


def _trace_text(n=5):
    rows = np.arange(n * len(BASE_COLUMNS), dtype=float).reshape(n, -1) / 7.0
    rows[:, 0] = np.arange(n) * 0.01
    return csv_text(list(BASE_COLUMNS), rows)


BROKEN = {
    "cut mid-row": (lambda text: text[:-7], "line 6: cut short"),
    "a short row": (lambda text: text.replace("\n0.02,", "\n", 1), "line 4:"),
    "a malformed number": (lambda text: text.replace("\n0.03,", "\n0.03x,", 1), "line 5: t = '0.03x': not a number"),
    "empty": (lambda text: "", "empty"),
    "no trace columns": (lambda text: "a,b\n1,2\n", "missing columns"),
}


@pytest.mark.parametrize("case", list(BROKEN))
def test_a_broken_trace_names_the_file_and_its_first_bad_line(tmp_path, case):
    make, words = BROKEN[case]
    path = tmp_path / "trace.csv"
    path.write_text(make(_trace_text()))
    with pytest.raises(BadTrace) as err:
        read_trace(path)
    assert str(err.value).startswith(str(path)) and words in str(err.value)


def test_a_whole_trace_reads_back_with_its_nans(tmp_path):
    path = tmp_path / "trace.csv"
    rows = np.ones((3, len(BASE_COLUMNS)))
    rows[1, 5] = np.nan
    path.write_text(csv_text(list(BASE_COLUMNS), rows))
    back = read_trace(path).to_numpy()
    assert np.array_equal(np.isnan(back), np.isnan(rows)) and np.nanmax(np.abs(back - rows)) == 0


@pytest.mark.parametrize("case,data,words", [("truncated gzip", lambda b: b[: len(b) // 2], "cut short"),
                                             ("not gzip", lambda b: b"garbage\x00\xff", "cannot be read")])
def test_a_corrupt_gz_is_bad_input(tmp_path, case, data, words):
    path = tmp_path / "squat.csv.gz"
    path.write_bytes(data(gzip.compress(_trace_text(50).encode())))
    with pytest.raises(BadTrace, match=words):
        read_trace(path)


def _reference_dir(tmp_path, write):
    ref = tmp_path / "reference"
    ref.mkdir()
    shutil.copy(ROOT / "data" / "reference" / "tolerances.yaml", ref)
    write(ref / "squat.csv.gz")
    return ref


@pytest.mark.parametrize("case", ["truncated gzip", "garbage", "empty", "column-less"])
def test_regress_against_a_broken_reference_exits_2_naming_it(tmp_path, case):
    good = gzip.compress(_trace_text(20).encode())
    data = {"truncated gzip": good[: len(good) // 2], "garbage": b"\x00\x01garbage", "empty": b"",
            "column-less": gzip.compress(b"\n")}[case]
    ref = _reference_dir(tmp_path, lambda p: p.write_bytes(data))
    res = runner.invoke(app, ["regress", "squat", "--duration", "0.05", "--reference-dir", str(ref)])
    assert res.exit_code == 2, res.output
    last = res.output.strip().splitlines()[-1]
    assert str(ref / "squat.csv.gz") in last and "Traceback" not in res.output and "Aborted" not in res.output


def _frame(t_end, extra=()):
    t = np.round(np.arange(0, t_end + 1e-9, 0.01), 6)
    cols = {"t": t, "com_x": np.zeros_like(t)}
    cols.update({c: np.zeros_like(t) for c in extra})
    return pd.DataFrame(cols)


def test_a_reference_shorter_than_the_span_compared_is_a_mismatch():
    tols = load_tolerances()
    cmp = compare(_frame(1.0), _frame(0.09), tols, "squat")
    assert not cmp.ok and "reference ends at t = 0.090 s" in cmp.lines()[1]
    assert compare(_frame(1.0), _frame(0.09), tols, "squat", until=0.05).ok  # the span compared is inside it
    assert not compare(_frame(1.0), _frame(0.09), tols, "squat", until=0.5).ok


def test_a_reference_with_other_columns_is_a_mismatch():
    tols = load_tolerances()
    assert not compare(_frame(0.1, extra=["com_y"]), _frame(0.1), tols).ok  # a column the reference lacks
    assert not compare(_frame(0.1), _frame(0.1, extra=["com_y"]), tols).ok  # a column the run lacks
    assert compare(_frame(0.1), _frame(0.1), tols).ok


def test_regress_with_a_reference_cut_at_a_row_boundary_is_a_mismatch_not_within_tolerance(tmp_path):
    full = ROOT / "data" / "reference" / "squat.csv.gz"
    lines = gzip.decompress(full.read_bytes()).decode().split("\n")
    ref = _reference_dir(tmp_path, lambda p: p.write_bytes(gzip.compress(("\n".join(lines[:4]) + "\n").encode())))
    res = runner.invoke(app, ["regress", "squat", "--duration", "0.06", "--reference-dir", str(ref)])
    assert res.exit_code == 1, res.output
    assert "within tolerance" not in res.output and "reference ends at t = 0.020 s" in res.output


def test_plot_of_a_trace_cut_mid_row_exits_2_naming_the_file_and_line(tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    (run / "trace.csv").write_text(_trace_text()[:-7])
    (run / "meta.json").write_text('{"status": "ok"}\n')
    res = runner.invoke(app, ["plot", "squat", "--run", str(run), "--out", str(tmp_path / "figures")])
    assert res.exit_code == 2, res.output
    line = res.output.strip().splitlines()[-1]
    assert str(run / "trace.csv") in line and "line 6" in line
    assert not (tmp_path / "figures").exists()
