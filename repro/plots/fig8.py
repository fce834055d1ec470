"""Fig. 8: the squat on the full-body model II (Sec. V-B).

Fig. 8 (paper): "Squatting on a full-body humanoid simulator [23]"; the text: "Note that the
contact forces are distributed to whole-body including the arms (the arm joints are moving)."
``fig8_squat_full_body`` draws frames over 1-3 s (as Fig. 6) in a side-view row over a front-view
row, where the arms hang clear of the trunk, and below them the CoM and ZMP against their
references and the arm joint angles over time.

The cross-check of model I's squat under both contact models is ``repro.plots.contact_models``.

Differs from the paper: the paper's Fig. 8 is lost from the text and has only frames; the layout
(side and front rows, time series under them) is our reading.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from repro.errors import ReproError
from repro.plots.common import ACTUAL, DESIRED, PAGE_WIDTH, new_figure, read_run, save_png, status_note, styled
from repro.plots.squat import _min_span, fig6_frame_rows
from repro.plots.stick import (StickFigure, draw_balance_markers, draw_ground, draw_scale_bar, finish_frame_axes,
                               frame_legend, marker_legend_handles)

FIG8_SPACING = 0.6  # m between successive frames (side and front rows alike)
ARM_JOINTS = ("shoulder_pitch", "elbow_pitch", "wrist_pitch")  # the left arm's joints that move most, plotted
ARM_STYLES = ("-", "--", ":")
# time-series panels: (trace column, desired column, symbol, unit, minimum span of the y axis)
FIG8_PANELS = [
    ("com_z", "com_z_des", "z_C", "m", 0.04),
    ("com_x", "com_x_des", "x_C", "m", 0.04),
    ("zmp_x", "zmp_x_des", "x_P", "m", 0.04),
]


def _arm_columns(run) -> list[str]:
    cols = [f"q_left_{j}" for j in ARM_JOINTS]
    missing = [c for c in cols if c not in run.trace.columns]
    if missing:
        raise ReproError(f"{run.path}: trace has no arm joints ({missing[0]}...): Fig. 8 needs model II")
    return cols


@styled
def fig8_squat_full_body(run_dir: Path, out_dir: Path) -> list[Path]:
    """figures/fig8_squat_full_body.png: frames (side over front) and the CoM, ZMP and arm joints in time."""
    run = read_run(run_dir)
    arms = _arm_columns(run)
    stick = StickFigure.load(run.model_ref())
    times, rows = fig6_frame_rows(run.t)
    x0, x1 = -0.5, (len(rows) - 1) * FIG8_SPACING + 0.35  # m, frames centred at k * spacing
    z0, z1 = -0.12, 1.62  # m, each row (the head reaches about 1.5 m)
    frames_h = PAGE_WIDTH * 2 * (z1 - z0) / (x1 - x0)  # in, equal scales in both directions
    series_h = 2.6  # in
    fig = new_figure(PAGE_WIDTH, frames_h + series_h)
    top = series_h / (frames_h + series_h)
    for r, (view, h) in enumerate((("side", 0), ("front", 1))):
        ax = fig.add_axes([0, top + (1 - top) * 0.5 * (1 - r), 1, (1 - top) * 0.5])
        centre = 0.5 * (run.column(f"lfoot_{'xy'[h]}") + run.column(f"rfoot_{'xy'[h]}"))[rows[0]]  # m
        for k, i in enumerate(rows):
            row = run.trace.iloc[i]
            offset = k * FIG8_SPACING - centre
            stick.draw(ax, stick.positions(row), view=view, offset=offset)
            draw_balance_markers(ax, row, view=view, offset=offset)
            if view == "front":
                ax.text(k * FIG8_SPACING, -0.05, f"{row['t']:.2f} s", ha="center", va="top")
        draw_ground(ax, x0 + 0.2, x1)
        ax.text(x0 + 0.02, 1.6, f"{'ab'[r]}) {view} view", ha="left", va="top")
        ax.text(x0 + 0.02, 1.52, f"({'xy'[h]} to the right)", ha="left", va="top", fontsize=6)
        if view == "side":
            draw_scale_bar(ax, x0 + 0.02, 1.3)
        finish_frame_axes(ax, x0, x1, z0, z1)
    handles = marker_legend_handles()
    frame_legend(fig, handles, 4)
    # time series: CoM z, CoM x, ZMP x with references, and the left arm's joints
    t = run.t
    grid = fig.add_gridspec(2, 2, left=0.08, right=0.98, bottom=0.06 * 7 / (frames_h + series_h) + 0.01,
                            top=top - 0.05, hspace=0.3, wspace=0.22)
    axes = [fig.add_subplot(grid[i, j]) for i in range(2) for j in range(2)]
    for ax, (col, des, sym, unit, span) in zip(axes, FIG8_PANELS):
        ax.axvspan(times[0], times[-1], color="0.92", lw=0, zorder=0)  # the frames above
        y, y_des = run.column(col), run.column(des)
        ax.plot(t, y, label=f"${sym}$", **ACTUAL)
        if np.isfinite(y_des).any():
            ax.plot(t, y_des, label=f"${sym}$.d", **DESIRED)
        _min_span(ax, np.concatenate([y, y_des]), span)
        ax.set_ylabel(f"${sym}$ [{unit}]")
        ax.legend(loc="lower right", ncol=2, bbox_to_anchor=(1.0, 0.98), borderaxespad=0.0)
        ax.margins(x=0)
    ax = axes[3]
    ax.axvspan(times[0], times[-1], color="0.92", lw=0, zorder=0)
    for col, ls in zip(arms, ARM_STYLES):
        ax.plot(t, run.column(col), color="black", ls=ls, label=col[2:].replace("left_", "").replace("_", " "))
    ax.set_ylabel("left arm [rad]")
    ax.legend(loc="lower right", ncol=3, bbox_to_anchor=(1.0, 0.98), borderaxespad=0.0)
    ax.margins(x=0)
    for ax in axes[2:]:
        ax.set_xlabel("time [s]")
    for ax in axes[:2]:
        ax.tick_params(labelbottom=False)
    status_note(fig, run)
    return [save_png(fig, Path(out_dir) / "fig8_squat_full_body.png")]


def figures_squat_full_body(run_dir: Path, out_dir: Path) -> list[Path]:
    """Fig. 8 (the figure of config squat_full_body)."""
    return fig8_squat_full_body(run_dir, out_dir)
