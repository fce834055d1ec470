"""Figs. 6 and 7: the balanced squat with torso swinging (Sec. V-B, model I).

Fig. 6 (paper): "Animation of a balanced squatting with torso swinging for 1-3 sec: two red
markers show CoM and gCoM, while yellow and green ones indicate the desired ZMP and actual ZMP."
Fig. 7 (paper): "Time evolution of the balanced squatting in Fig. 6: CoM (x_C, y_C, z_C) and ZMP
(x_P, y_P) are shown with their desired values (indicated by '.d')." The text adds that the
sinusoidal CoM-height and torso-orientation references are "as shown in Fig. 7", so the torso
pitch is plotted too, in a last panel.

Differs from the paper: the paper's figures are lost from the text; the layouts (one stacked
panel per signal; nine side-view frames side by side) are our reading of the captions.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from repro.plots.common import (ACTUAL, COLUMN_WIDTH, DESIRED, PAGE_WIDTH, Run, finish_time_series, nearest_rows,
                                new_figure, read_run, save_png, status_note, styled)
from repro.plots.stick import (StickFigure, draw_balance_markers, draw_ground, draw_scale_bar, draw_sole_zoom,
                               finish_frame_axes, frame_legend, marker_legend_handles)

# Fig. 7 panels: (trace column, desired column, symbol, unit, minimum span of the y axis).
# The minimum span keeps a signal that is nearly constant (y_C) from being blown up to noise.
FIG7_PANELS = [
    ("com_x", "com_x_des", "x_C", "m", 0.04),
    ("com_y", "com_y_des", "y_C", "m", 0.04),
    ("com_z", "com_z_des", "z_C", "m", 0.04),
    ("zmp_x", "zmp_x_des", "x_P", "m", 0.04),
    ("zmp_y", "zmp_y_des", "y_P", "m", 0.04),
    ("torso_pitch", "torso_pitch_des", r"\theta_T", "rad", 0.1),
]
FIG6_TIMES = np.linspace(1.0, 3.0, 9)  # s, the paper's 1-3 s window
FIG6_SPACING = 0.55  # m between successive frames along the ground
FIG6_ZOOM = 3.0  # magnification of the sole strip under each frame
FIG6_ZOOM_Z = -0.10  # m, height at which the strip is drawn


@styled
def fig7_squat(run_dir: Path, out_dir: Path) -> list[Path]:
    """figures/fig7_squat.png: CoM x, y, z, ZMP x, y and torso pitch against their references."""
    run = read_run(run_dir)
    t = run.t
    fig = new_figure(COLUMN_WIDTH, 6.2)
    axes = fig.subplots(len(FIG7_PANELS), 1, sharex=True)
    frames, _ = fig6_frame_rows(t)  # Fig. 6's window, within the run (a short run would stretch the axis)
    for ax, (col, des, sym, unit, span) in zip(axes, FIG7_PANELS):
        ax.axvspan(frames[0], frames[-1], color="0.92", lw=0, zorder=0)  # the frames of Fig. 6
        y, y_des = run.column(col), run.column(des)
        ax.plot(t, y, label=f"${sym}$", **ACTUAL)
        if np.isfinite(y_des).any():
            ax.plot(t, y_des, label=f"${sym}$.d", **DESIRED)
        _min_span(ax, np.concatenate([y, y_des]), span)
        ax.set_ylabel(f"${sym}$ [{unit}]")
        ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), borderaxespad=0.4)
        ax.margins(x=0)
    return [finish_time_series(fig, axes, run, Path(out_dir) / "fig7_squat.png")]


def fig6_frame_rows(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Frame times (s) over Fig. 6's 1-3 s and their trace rows; a short or fallen run gets as many over what there is."""
    times = FIG6_TIMES
    if t[-1] < FIG6_TIMES[-1]:
        start = FIG6_TIMES[0] if t[-1] > FIG6_TIMES[0] + 0.5 else t[0]
        times = np.linspace(start, t[-1], len(FIG6_TIMES))
    return times, nearest_rows(t, times)


@styled
def fig6_squat_frames(run_dir: Path, out_dir: Path) -> list[Path]:
    """figures/fig6_squat_frames.png: side-view frames over 1-3 s with CoM, gCoM and both ZMPs."""
    run = read_run(run_dir)
    stick = StickFigure.load(run.model_ref())
    times, rows = fig6_frame_rows(run.t)
    x0, x1 = -0.55, (len(rows) - 1) * FIG6_SPACING + 0.3  # m, frames start at 0
    z0, z1 = FIG6_ZOOM_Z - 0.11, 1.5  # m
    fig = new_figure(PAGE_WIDTH, PAGE_WIDTH * (z1 - z0) / (x1 - x0))  # equal scales in x and z
    ax = fig.add_axes([0, 0, 1, 1])
    centre = 0.5 * (run.column("lfoot_x") + run.column("rfoot_x"))[rows[0]]  # sole centres, world x, m
    for k, i in enumerate(rows):
        row = run.trace.iloc[i]
        offset = k * FIG6_SPACING - centre
        P = stick.positions(row)
        stick.draw(ax, P, view="side", offset=offset)
        draw_balance_markers(ax, row, view="side", offset=offset)
        draw_sole_zoom(ax, row, P, centre, FIG6_ZOOM_Z, FIG6_ZOOM, offset)
        ax.text(centre + offset, FIG6_ZOOM_Z - 0.05, f"{row['t']:.2f} s", ha="center", va="top")
    draw_ground(ax, x0 + 0.2, x1)
    draw_scale_bar(ax, x0 + 0.02, 1.25)
    strip_left = -FIG6_ZOOM * 0.1  # m: left of the first strip (half a sole, 0.075 m, magnified, and a gap)
    ax.text(strip_left, FIG6_ZOOM_Z, f"soles ×{FIG6_ZOOM:g}", ha="right", va="center", fontsize=6)
    finish_frame_axes(ax, x0, x1, z0, z1)
    handles = marker_legend_handles()
    frame_legend(fig, handles, 4)
    status_note(fig, run)
    return [save_png(fig, Path(out_dir) / "fig6_squat_frames.png")]


def figures_squat(run_dir: Path, out_dir: Path) -> list[Path]:
    """Both squat figures (the figure of config squat)."""
    return fig6_squat_frames(run_dir, out_dir) + fig7_squat(run_dir, out_dir)


def _min_span(ax, values: np.ndarray, span: float) -> None:
    """Autoscale, but show at least ``span`` around the data's middle."""
    v = values[np.isfinite(values)]
    if len(v) == 0:
        return
    lo, hi = float(v.min()), float(v.max())
    pad = 0.08 * (hi - lo)
    if hi - lo + 2 * pad < span:
        mid = 0.5 * (lo + hi)
        ax.set_ylim(mid - span / 2, mid + span / 2)
    else:
        ax.set_ylim(lo - pad, hi + pad)
