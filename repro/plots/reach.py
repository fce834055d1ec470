"""Figs. 9 and 10: continuous reaching with one leg while balancing on the other (Sec. V-B, model I).

Fig. 9 (paper): "Animation of a periodic reaching task by a leg with balance."
Fig. 10 (paper): "Simulation result of a reaching task by a leg: the target foot positions
indicated by x_F.d, y_F.d, z_F.d are given by 0.2 Hz sinusoidal functions. The horizontal
position of CoM x_C, y_C is regulated to the center of the foot." The text adds that the target
equilibrium, the centre of the supporting foot, "is slightly moving due to the slip", and x_C, y_C
are stabilised to the new one; so x_C, y_C are drawn against the support sole's measured centre
(trace ``lfoot_x``, ``lfoot_y`` when the support is the left foot), not against a fixed point.

Which foot swings comes from ``meta.json``'s ``config.scenario.support`` (the other one).

Differs from the paper: the figures themselves are lost from the text; the layouts (one stacked
panel per signal; one 5 s period of frames in a side-view row over a front-view row, the swing
target and its path marked) are our reading of the captions.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.lines import Line2D

from repro.errors import ReproError
from repro.plots.common import (ACTUAL, COLUMN_WIDTH, DESIRED, PAGE_WIDTH, Run, finish_time_series, nearest_rows,
                                new_figure, read_run, save_png, status_note, styled)
from repro.plots.squat import _min_span
from repro.plots.stick import (StickFigure, draw_balance_markers, draw_ground, draw_scale_bar, finish_frame_axes,
                               frame_legend, marker_legend_handles)

SOLE_CENTRE = {"color": "tab:blue", "linestyle": "-."}  # the support sole's measured centre
COM_DES = {"color": "0.5", "linestyle": ":"}  # the controller's CoM reference, when it differs from the sole
COM_DES_SHOWN = 0.002  # m: com_*_des is drawn too when it departs from the sole centre by more than this
TARGET = {"marker": "x", "ms": 5.0, "mew": 1.2, "color": "tab:blue", "ls": "none"}  # swing target, Fig. 9
TARGET_PATH = {"color": "tab:blue", "lw": 0.6, "ls": ":"}
FIG9_FRAMES = 8  # frames over one period of the reaching sinusoid
FIG9_SPACING = 0.5  # m between successive frames (side and front rows alike)


def reach_sides(run: Run) -> tuple[str, str]:
    """(support, swing) trace prefixes, e.g. ("lfoot", "rfoot"), from meta.json's config.scenario.support."""
    scenario = (run.meta.get("config") or {}).get("scenario") or {}
    support = scenario.get("support")
    if support not in ("left", "right"):
        raise ReproError(f"{run.path / 'meta.json'}: config.scenario.support = {support!r}: must be left or right "
                         f"(is this a reach run?)")
    return ("lfoot", "rfoot") if support == "left" else ("rfoot", "lfoot")


def reach_period(run: Run) -> tuple[float, float]:
    """(start of the sinusoid, s; its period, s) from config.scenario: shift_time + lift_time, 1 / frequency."""
    p = run.meta["config"]["scenario"]
    return float(p["shift_time"]) + float(p["lift_time"]), 1.0 / float(p["frequency"])


def frame_times(run: Run, n: int = FIG9_FRAMES) -> np.ndarray:
    """Times (s) of the Fig. 9 frames: ``n`` evenly over the last whole period of the sinusoid.

    A run too short for a whole period gets ``n`` frames spread from the lift-off (or from the
    start) to its end.
    """
    t0, T = reach_period(run)
    t_end = float(run.t[-1])
    periods = int(np.floor((t_end - t0) / T + 1e-9))
    if periods >= 1:
        start = t0 + (periods - 1) * T
        return start + T * np.arange(n) / n
    start = float(run.meta["config"]["scenario"]["shift_time"])
    if t_end <= start:
        start = float(run.t[0])
    return np.linspace(start, t_end, n)


@styled
def fig10_reach(run_dir: Path, out_dir: Path) -> list[Path]:
    """figures/fig10_reach.png: swing-foot x, y, z against their targets; CoM x, y against the sole centre."""
    run = read_run(run_dir)
    support, swing = reach_sides(run)
    t = run.t
    fig = new_figure(COLUMN_WIDTH, 5.4)
    axes = fig.subplots(5, 1, sharex=True)
    shade = frame_times(run)
    for ax in axes:
        ax.axvspan(shade[0], shade[0] + reach_period(run)[1], color="0.92", lw=0, zorder=0)  # the frames of Fig. 9
    for ax, a in zip(axes[:3], "xyz"):
        y, y_des = run.column(f"{swing}_{a}"), run.column(f"swing_{a}_des")
        ax.plot(t, y, label=f"${a}_F$", **ACTUAL)
        ax.plot(t, y_des, label=f"${a}_F$.d", **DESIRED)
        _min_span(ax, np.concatenate([y, y_des]), 0.04)
        ax.set_ylabel(f"${a}_F$ [m]")
    for ax, a in zip(axes[3:], "xy"):
        y, sole = run.column(f"com_{a}"), run.column(f"{support}_{a}")
        ax.plot(t, y, label=f"${a}_C$", **ACTUAL)
        ax.plot(t, sole, label="sole centre", **SOLE_CENTRE)
        values = [y, sole]
        des = run.column(f"com_{a}_des")
        if np.nanmax(np.abs(des - sole)) > COM_DES_SHOWN:
            ax.plot(t, des, label=f"${a}_C$.d", **COM_DES)
            values.append(des)
        _min_span(ax, np.concatenate(values), 0.04)
        ax.set_ylabel(f"${a}_C$ [m]")
    for ax in axes:
        ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), borderaxespad=0.4)
        ax.margins(x=0)
    return [finish_time_series(fig, axes, run, Path(out_dir) / "fig10_reach.png")]


@styled
def fig9_reach_frames(run_dir: Path, out_dir: Path) -> list[Path]:
    """figures/fig9_reach_frames.png: one period of reaching, side view over front view, target marked."""
    run = read_run(run_dir)
    support, _ = reach_sides(run)
    stick = StickFigure.load(run.model_ref())
    times = frame_times(run)
    rows = nearest_rows(run.t, times)
    period = (run.t >= times[0]) & (run.t <= times[0] + reach_period(run)[1])  # the target's path
    target = np.column_stack([run.column(f"swing_{a}_des") for a in "xyz"])
    x0, x1 = -0.5, (len(rows) - 1) * FIG9_SPACING + 0.3  # m, frames centred at k * spacing
    z0, z1 = -0.13, 1.5  # m, each row
    width = x1 - x0
    height = 2 * (z1 - z0)
    fig = new_figure(PAGE_WIDTH, PAGE_WIDTH * height / width)  # equal scales in both directions
    for r, (view, h) in enumerate((("side", 0), ("front", 1))):
        ax = fig.add_axes([0, 0.5 * (1 - r), 1, 0.5])
        centre = run.column(f"{support}_{'xy'[h]}")[rows[0]]  # support sole centre, world, m
        for k, i in enumerate(rows):
            row = run.trace.iloc[i]
            offset = k * FIG9_SPACING - centre
            stick.draw(ax, stick.positions(row), view=view, offset=offset)
            draw_balance_markers(ax, row, view=view, offset=offset)
            ax.plot(target[period, h] + offset, target[period, 2], zorder=7, **TARGET_PATH)
            ax.plot([target[i, h] + offset], [target[i, 2]], zorder=8, **TARGET)
            if view == "front":
                ax.text(k * FIG9_SPACING, -0.06, f"{row['t']:.2f} s", ha="center", va="top")
        draw_ground(ax, x0 + 0.2, x1)
        ax.text(x0 + 0.02, 1.45, f"{'ab'[r]}) {view} view", ha="left", va="top")
        ax.text(x0 + 0.02, 1.37, f"({'xy'[h]} to the right)", ha="left", va="top", fontsize=6)
        if view == "side":
            draw_scale_bar(ax, x0 + 0.02, 1.1)
        finish_frame_axes(ax, x0, x1, z0, z1)
    handles = marker_legend_handles() + [Line2D([], [], **TARGET, label="swing target $r_F$.d")]
    frame_legend(fig, handles, 5)
    status_note(fig, run)
    return [save_png(fig, Path(out_dir) / "fig9_reach_frames.png")]


def figures_reach(run_dir: Path, out_dir: Path) -> list[Path]:
    """Both reach figures (the figure of config reach)."""
    return fig9_reach_frames(run_dir, out_dir) + fig10_reach(run_dir, out_dir)
