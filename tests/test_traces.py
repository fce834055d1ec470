"""Trace writing: atomic writes (an interrupted run leaves no half-written file) and the CSV bytes."""
import os
from pathlib import Path

import pytest

from repro.traces import atomic_write


def test_an_interrupted_write_leaves_the_old_file_and_no_temporary(tmp_path):
    path = tmp_path / "trace.csv"
    path.write_text("good\n")

    def half(tmp):
        Path(tmp).write_text("half a")
        raise KeyboardInterrupt  # Ctrl-C in the middle of writing

    with pytest.raises(KeyboardInterrupt):
        atomic_write(path, half)
    assert path.read_text() == "good\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["trace.csv"]


def test_a_finished_write_replaces_the_file_with_ordinary_permissions(tmp_path):
    path = tmp_path / "sub" / "meta.json"  # the folder is made
    atomic_write(path, lambda tmp: Path(tmp).write_text("{}\n"))
    umask = os.umask(0)
    os.umask(umask)
    assert path.read_text() == "{}\n"
    assert path.stat().st_mode & 0o777 == 0o666 & ~umask  # not mkstemp's private 0600


def test_a_figure_is_written_atomically_with_ordinary_permissions(tmp_path):
    """Figures go through the same writer: readable by others (the PNGs used to be mkstemp's 0600)."""
    from repro.plots.common import new_figure, save_png

    fig = new_figure(2.0, 1.5)
    fig.add_subplot(1, 1, 1).plot([0, 1], [0, 1])
    path = save_png(fig, tmp_path / "f.png")
    umask = os.umask(0)
    os.umask(umask)
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert path.stat().st_mode & 0o777 == 0o666 & ~umask
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f.png"]


def test_csv_text_is_the_bytes_pandas_writes():
    """csv_text equals pandas' to_csv with FLOAT_FORMAT on values of every kind: NaN, +-inf, -0, subnormal, large, small."""
    import numpy as np
    import pandas as pd

    from repro.traces import FLOAT_FORMAT, csv_text

    rng = np.random.default_rng(7)
    rows = rng.normal(0, 1, (200, 9)) * 10.0 ** rng.integers(-12, 12, (200, 9))
    rows[::7, 1] = np.nan
    rows[3, :] = [np.inf, -np.inf, -0.0, 5e-324, 1e300, -1.5e-7, 123456789012.0, 0.1, np.nan]
    cols = ["t", "com_x", "q_a", "b", "c", "d", "e", "f", "g"]
    expected = pd.DataFrame(rows, columns=cols).to_csv(index=False, float_format=FLOAT_FORMAT)
    assert csv_text(cols, rows) == expected
    assert csv_text(["a,b", "c"], rows[:, :2]) == pd.DataFrame(rows[:, :2], columns=["a,b", "c"]).to_csv(
        index=False, float_format=FLOAT_FORMAT)
