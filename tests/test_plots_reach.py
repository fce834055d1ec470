"""Figs. 9-10 (leg reach): figures from a short real reach run, and the choice of frames and feet.

One 3 s reach run (about 3 s wall: the lift-off at 1.5 s and 1 s of the sinusoid) feeds the
figure tests; the frame times and the swing-foot choice are checked on made-up metadata.
"""
from __future__ import annotations

import struct
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from repro.config import load_config
from repro.errors import ReproError
from repro.scenarios import figures

FIGURES = figures()
from repro.plots.common import Run
from repro.plots.reach import fig9_reach_frames, fig10_reach, frame_times, reach_period, reach_sides
from repro.run import run_config

REPO = Path(__file__).resolve().parent.parent
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def png_size(path: Path) -> tuple[int, int]:
    """(width, height) in pixels from a PNG's IHDR chunk; fails unless the file is a PNG."""
    head = path.read_bytes()[:24]
    assert head[:8] == PNG_SIGNATURE and head[12:16] == b"IHDR", f"{path}: not a PNG"
    return struct.unpack(">II", head[16:24])


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("reach_run")
    res = run_config(load_config(REPO / "configs" / "reach.yaml", ["duration=3"]), out)
    assert res.status == "ok"
    return out


def fake_run(t_end: float, support: str = "left", shift=1.5, lift=0.5, frequency=0.2) -> Run:
    t = np.arange(0.0, t_end + 1e-9, 0.005)
    meta = {"config": {"scenario": {"type": "reach", "support": support, "shift_time": shift, "lift_time": lift,
                                    "frequency": frequency}}}
    return Run(Path("fake"), pd.DataFrame({"t": t}), meta)


# --- frames and feet ---------------------------------------------------------------------------

def test_frames_cover_the_last_whole_period_at_equal_phases():
    run = fake_run(22.0)  # sinusoid from 2 s, period 5 s: whole periods end at 7, 12, 17, 22 s
    t0, T = reach_period(run)
    assert (t0, T) == (2.0, 5.0)
    times = frame_times(run, 8)
    np.testing.assert_allclose(times, 17.0 + 0.625 * np.arange(8), atol=1e-12)
    phase = ((times - t0) % T) / T
    np.testing.assert_allclose(phase, np.arange(8) / 8, atol=1e-12)


def test_frames_of_a_run_without_a_whole_period_span_from_lift_off_to_the_end():
    times = frame_times(fake_run(4.0), 8)  # lift-off at 1.5 s, only 2 s of sinusoid
    np.testing.assert_allclose(times[[0, -1]], [1.5, 4.0], atol=1e-12)
    times = frame_times(fake_run(1.0), 5)  # ended before the lift-off
    np.testing.assert_allclose(times[[0, -1]], [0.0, 1.0], atol=1e-12)


def test_the_swing_foot_is_the_one_not_supporting():
    assert reach_sides(fake_run(3.0, "left")) == ("lfoot", "rfoot")
    assert reach_sides(fake_run(3.0, "right")) == ("rfoot", "lfoot")


def test_a_run_that_is_not_a_reach_is_a_one_line_error():
    run = fake_run(3.0)
    del run.meta["config"]["scenario"]["support"]
    with pytest.raises(ReproError, match="config.scenario.support"):
        reach_sides(run)


# --- figures -----------------------------------------------------------------------------------

def test_reach_figures_are_written_as_pngs_of_paper_size(run_dir, tmp_path):
    written = FIGURES["reach"](run_dir, tmp_path)
    assert sorted(p.name for p in written) == ["fig10_reach.png", "fig9_reach_frames.png"]
    w10, h10 = png_size(tmp_path / "fig10_reach.png")
    assert 900 <= w10 <= 1400 and h10 > w10  # one column, five stacked panels
    w9, h9 = png_size(tmp_path / "fig9_reach_frames.png")
    assert 1900 <= w9 <= 2400 and w9 / 2 < h9 < w9  # full page width, two rows of frames


def test_reach_figures_are_not_blank_and_show_the_targets(run_dir, tmp_path):
    import matplotlib.image as mpimg

    for path in fig9_reach_frames(run_dir, tmp_path) + fig10_reach(run_dir, tmp_path):
        img = mpimg.imread(path)[..., :3]
        dark = (img.mean(axis=2) < 0.3).mean()
        assert 0.005 < dark < 0.3, f"{path.name}: {dark:.3%} dark pixels"
        red = ((img[..., 0] > 0.7) & (img[..., 1] < 0.4) & (img[..., 2] < 0.4)).mean()
        assert red > 1e-4, f"{path.name}: no red (desired values / CoM markers)"
        blue = ((img[..., 2] > 0.6) & (img[..., 0] < 0.3) & (img[..., 1] < 0.6)).mean()
        assert blue > 1e-4, f"{path.name}: no blue (swing target / sole centre)"


def test_reach_figures_are_deterministic(run_dir, tmp_path):
    for fig in (fig9_reach_frames, fig10_reach):
        assert fig(run_dir, tmp_path / "a")[0].read_bytes() == fig(run_dir, tmp_path / "b")[0].read_bytes()


def test_cli_plot_of_a_run_that_does_not_fit_exits_2(run_dir, tmp_path):
    from typer.testing import CliRunner

    from repro.cli import app

    (tmp_path / "run").mkdir()
    (tmp_path / "run" / "trace.csv").write_bytes((run_dir / "trace.csv").read_bytes())
    meta = (run_dir / "meta.json").read_text().replace('"support": "left"', '"support": "both"')
    (tmp_path / "run" / "meta.json").write_text(meta)
    res = CliRunner().invoke(app, ["plot", "reach", "--run", str(tmp_path / "run"), "--out", str(tmp_path / "f")])
    assert res.exit_code == 2, res.output
    assert "config.scenario.support" in res.output and len(res.output.strip().splitlines()) == 1
