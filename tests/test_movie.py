"""Movies of a run (repro.plots.movie, `repro animate`): frame count, marker placement, bad input, determinism.

One fresh 2 s squat run (about 2 s wall) feeds every test; its 51-frame movie takes about 1.5 s.
"""
from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from PIL import Image
from typer.testing import CliRunner

from repro.cli import app
from repro.config import load_config
from repro.errors import ReproError
from repro.plots.movie import (HEIGHT_PX, PALETTE, PUSH_HOLD, SCALE_PX, Z_RANGE, animate, convex_hull, frame_count,
                               frame_rows, push_at)
from repro.plots.walking import Push
from repro.run import run_config

REPO = Path(__file__).resolve().parent.parent
runner = CliRunner()
DURATION = 2.0  # s: the "fresh 2 s run"
MARKER_TOL_PX = 1.5  # the CoM disc is 6 px across, drawn without anti-aliasing: its centroid is within a pixel


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("squat_run")
    res = run_config(load_config(REPO / "configs" / "squat.yaml", [f"duration={DURATION}"]), out)
    assert res.status == "ok"
    return out


@pytest.fixture(scope="module")
def movie(run_dir, tmp_path_factory) -> Path:
    """`repro animate squat --run DIR --out m.gif`, as the issue asks."""
    out = tmp_path_factory.mktemp("movie") / "m.gif"
    res = runner.invoke(app, ["animate", "squat", "--run", str(run_dir), "--out", str(out)])
    assert res.exit_code == 0, res.output
    assert f"wrote {out}" in res.output
    return out


def _frames(path: Path, every: int = 1) -> list[Image.Image]:
    """Every ``every``-th frame of a GIF, as RGB (the first and, with every=-1, only the last)."""
    im = Image.open(path)
    ks = [im.n_frames - 1] if every == -1 else range(0, im.n_frames, every)
    out = []
    for k in ks:
        im.seek(k)
        out.append(im.convert("RGB"))
    return out


# --- frames and time ---------------------------------------------------------------------------

def test_frame_count_is_the_span_times_the_rate_plus_the_first_frame():
    assert frame_count(2.0, 25) == 51
    assert frame_count(22.0, 25) == 551
    assert frame_count(7.63, 25) == 191  # a fallen run: up to its last row
    assert frame_count(0.0399, 25) == 1


def test_each_frame_shows_the_last_row_at_or_before_its_time():
    t = np.arange(0, 1.0 + 1e-9, 0.005)  # 5 ms rows
    times, rows = frame_rows(t, 25)
    np.testing.assert_allclose(np.diff(times), 0.04)
    assert (t[rows] <= times + 1e-12).all() and (times - t[rows] < 0.005).all()


def test_the_movie_has_duration_times_fps_frames_each_one_frame_period_long(movie, run_dir):
    im = Image.open(movie)
    span = pd.read_csv(run_dir / "trace.csv")["t"].iloc[-1]
    assert im.n_frames == frame_count(span, 25) == 51
    durations = []
    for k in range(im.n_frames):
        im.seek(k)
        durations.append(im.info["duration"])
    assert set(durations) == {40}  # ms: real time at 25 fps
    assert im.size == (480, 270)


def test_another_frame_rate_gives_its_own_frame_count(run_dir, tmp_path):
    m = animate(_first_seconds(run_dir, tmp_path, 1.0), tmp_path / "m10.gif", fps=10)
    assert m.frames == Image.open(m.path).n_frames == frame_count(1.0, 10) == 11


# --- what is drawn where -----------------------------------------------------------------------

def _centroid(img: Image.Image, colour, box) -> np.ndarray:
    """Mean (column, row) of the pixels of exactly ``colour`` inside box = (col0, row0, col1, row1)."""
    a = np.asarray(img)[box[1]:box[3], box[0]:box[2]]
    rows, cols = np.nonzero((a == np.array(colour)).all(axis=-1))
    assert len(rows) > 10, f"no marker of colour {colour} in {box}"
    return np.array([cols.mean() + box[0], rows.mean() + box[1]])


def test_the_first_frames_com_marker_is_where_the_trace_puts_it(movie, run_dir):
    trace = pd.read_csv(run_dir / "trace.csv")
    first = _frames(movie, every=10 ** 6)[0]
    row_of = lambda z: HEIGHT_PX - (z - Z_RANGE[0]) * SCALE_PX  # px from the top; the views' bottom is the image's
    ground = row_of(0.0)
    # Independent of the drawing code: the side view spans columns 0-210 and the front view 212-332 at
    # SCALE_PX px/m, each centred on the CoM's mid-range (a squat's CoM moves less than 0.3 m: fixed camera).
    for axis, (c0, width) in (("x", (0, 210)), ("y", (212, 120))):
        centre = 0.5 * (trace[f"com_{axis}"].min() + trace[f"com_{axis}"].max())
        expected = np.array([c0 + width / 2 + (trace[f"com_{axis}"].iloc[0] - centre) * SCALE_PX,
                             row_of(trace["com_z"].iloc[0])])
        found = _centroid(first, PALETTE["com"], (c0, 0, c0 + width, int(ground) - 10))  # above the gCoM
        assert np.abs(found - expected).max() < MARKER_TOL_PX, (axis, found, expected)


def test_the_top_view_shows_the_gcom_at_the_trace_com(movie, run_dir):
    trace = pd.read_csv(run_dir / "trace.csv")
    last = _frames(movie, every=-1)[0]
    found = _centroid(last, PALETTE["com"], (336, 124, 476, 264))  # the top view: 140 px square, 6 px above the bottom
    centre = 0.5 * (trace[["com_x", "com_y"]].min() + trace[["com_x", "com_y"]].max())
    dx, dy = (trace[["com_x", "com_y"]].iloc[-1] - centre) * 300.0  # TOP_SCALE_PX
    # the desired ZMP diamond sits under the gCoM disc and may hide some of it: 2 px
    assert np.abs(found - [336 + 70 + dx, 264 - 70 - dy]).max() < 2.0


def test_the_convex_hull_of_two_soles_keeps_only_the_outer_corners():
    left = np.array([[0, 0.1], [0, 0.2], [0.2, 0.2], [0.2, 0.1]])
    right = left - [0.05, 0.3]
    hull = convex_hull(np.vstack([left, right, [[0.1, 0.0]]]))  # an inside point is dropped
    assert len(hull) == 6  # the inner corners (0, 0.1), (0.15, -0.1) and the inside point are dropped
    area = 0.5 * (np.dot(hull[:, 0], np.roll(hull[:, 1], -1)) - np.dot(hull[:, 1], np.roll(hull[:, 0], -1)))
    # counter-clockwise (positive area): the bounding box 0.25 x 0.4 m less two corner triangles 0.05 x 0.3 m
    assert area == pytest.approx(0.25 * 0.4 - 2 * 0.5 * 0.05 * 0.3)


def test_a_short_push_stays_on_screen_for_the_hold_and_is_marked_as_ended():
    p = Push(4.0, 0.1, (-1500.0, 0.0))
    assert push_at([p], 3.99) is None
    assert push_at([p], 4.05) == (p, True)
    assert push_at([p], 4.2) == (p, False)  # ended, still shown
    assert push_at([p], 4.0 + PUSH_HOLD + 0.01) is None


# --- bad input -----------------------------------------------------------------------------------

def _first_seconds(run_dir: Path, tmp_path: Path, seconds: float) -> Path:
    """A copy of the run cut to its first ``seconds`` (a short movie for the slower paths)."""
    d = tmp_path / "short" / run_dir.name
    d.mkdir(parents=True)
    shutil.copy(run_dir / "meta.json", d / "meta.json")
    trace = pd.read_csv(run_dir / "trace.csv")
    trace[trace["t"] <= seconds + 1e-9].to_csv(d / "trace.csv", index=False)
    return d


def _without(run_dir: Path, tmp_path: Path, column: str) -> Path:
    d = tmp_path / f"no_{column}"
    d.mkdir()
    shutil.copy(run_dir / "meta.json", d / "meta.json")
    pd.read_csv(run_dir / "trace.csv").drop(columns=[column]).to_csv(d / "trace.csv", index=False)
    return d


@pytest.mark.parametrize("column", ["com_z", "q_left_knee_pitch", "rfoot_contact"])
def test_a_trace_without_a_needed_column_is_exit_2_with_one_line_naming_file_and_column(run_dir, tmp_path, column):
    d = _without(run_dir, tmp_path, column)
    out = tmp_path / "m.gif"
    res = runner.invoke(app, ["animate", "squat", "--run", str(d), "--out", str(out)])
    assert res.exit_code == 2, res.output
    lines = [ln for ln in res.output.strip().splitlines() if ln.strip()]
    assert len(lines) == 1, res.output
    assert str(d / "trace.csv") in lines[0] and column in lines[0]
    assert not out.exists()


def test_a_run_of_another_config_or_a_bad_rate_is_bad_input(run_dir, tmp_path):
    res = runner.invoke(app, ["animate", "reach", "--run", str(run_dir), "--out", str(tmp_path / "m.gif")])
    assert res.exit_code == 2 and "config.name is 'squat', not 'reach'" in res.output
    with pytest.raises(ReproError, match="fps must divide 100"):
        animate(run_dir, tmp_path / "m.gif", fps=30)


# --- determinism -------------------------------------------------------------------------------

def test_the_same_trace_gives_the_same_bytes(run_dir, tmp_path):
    a = animate(run_dir, tmp_path / "a.gif", fps=5)
    b = animate(run_dir, tmp_path / "b.gif", fps=5)
    assert a.path.read_bytes() == b.path.read_bytes()


def test_every_pixel_is_a_palette_colour(movie):
    packed = lambda rgb: (np.asarray(rgb, dtype=np.int64) * [65536, 256, 1]).sum(axis=-1)
    colours = set(np.unique(np.concatenate([packed(f).ravel() for f in _frames(movie, every=10)])).tolist())
    assert colours <= set(packed(list(PALETTE.values())).tolist())


# --- reproduce-all and the report --------------------------------------------------------------

def test_reproduce_all_makes_a_movie_per_paper_figure_config_and_the_report_shows_it(run_dir, tmp_path, monkeypatch):
    import repro.plots.movie as movie_module
    from repro.report import _figure_lines
    from repro.reproduce import Job, make_movies

    short = _first_seconds(run_dir, tmp_path, 0.4)
    jobs = [Job("squat", REPO / "configs" / "squat.yaml", short, 0.4, None, None, None, status="ok"),
            Job("tiny", REPO / "configs" / "squat.yaml", short, 0.4, None, None, None, status="ok")]
    logs: list[str] = []
    movies, errors = make_movies(jobs, tmp_path / "movies", logs.append)
    assert list(movies) == ["squat"] and not errors  # "tiny" has no paper figure: no movie
    assert Image.open(tmp_path / "movies" / "squat.gif").n_frames == frame_count(0.4, 25) == 11
    assert any(m.startswith("movie squat: ") and m.endswith("frames") for m in logs)  # progress lines
    lines = _figure_lines([movies["squat"]], tmp_path)
    assert "![squat](movies/squat.gif)" in lines and any(ln.startswith("**Movie** ([squat.gif]") for ln in lines)
    monkeypatch.setattr(movie_module, "MAX_BYTES", 1000)
    _, errors = make_movies(jobs[:1], tmp_path / "movies", logs.append)
    assert len(errors) == 1 and "over the" in errors[0] and "squat.gif" in errors[0]


def test_figures_and_movies_are_drawn_again_only_when_what_they_show_changed(run_dir, tmp_path):
    """``repro.reproduce.RenderCache``: the same trace draws nothing (the files keep their bytes and times); a changed
    trace, a figure edited or deleted by hand, or ``force`` draws again; the report's order of the files is kept."""
    from repro.reproduce import Job, make_figures, make_movies

    short = _first_seconds(run_dir, tmp_path, 0.2)
    jobs = [Job("squat", REPO / "configs" / "squat.yaml", short, 0.2, None, None, None, status="ok")]
    figs_dir, movies_dir = tmp_path / "figures", tmp_path / "figures" / "movies"
    logs: list[str] = []
    first, errors = make_figures(jobs, figs_dir, logs.append)
    movies, movie_errors = make_movies(jobs, movies_dir, logs.append)
    assert not errors and not movie_errors and len(first["squat"]) >= 2
    stamps = {p: p.stat().st_mtime_ns for p in [*first["squat"], movies["squat"]]}
    logs.clear()
    again, _ = make_figures(jobs, figs_dir, logs.append)
    movies_again, _ = make_movies(jobs, movies_dir, logs.append)
    assert again["squat"] == first["squat"] and movies_again["squat"] == movies["squat"]  # same files, same order
    assert {p: p.stat().st_mtime_ns for p in stamps} == stamps
    assert any("figures up to date" in m for m in logs) and any("movie up to date" in m for m in logs)

    first["squat"][0].write_bytes(b"edited by hand")  # an edited figure is drawn again; the others are not
    make_figures(jobs, figs_dir, logs.append)
    assert first["squat"][0].read_bytes() != b"edited by hand" and first["squat"][0].stat().st_mtime_ns != stamps[first["squat"][0]]

    trace = short / "trace.csv"  # a changed trace draws the figures and the movie again
    lines = trace.read_text().splitlines()
    trace.write_text("\n".join(lines[:-1]) + "\n")
    before = movies["squat"].stat().st_mtime_ns
    make_movies(jobs, movies_dir, logs.append)
    assert movies["squat"].stat().st_mtime_ns != before
    before = movies["squat"].stat().st_mtime_ns
    make_movies(jobs, movies_dir, logs.append, force=True)
    assert movies["squat"].stat().st_mtime_ns != before
