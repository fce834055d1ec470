"""Fig. 4(b) as a run: the swing sole and both hands as floating points on one foot (model II).

The paper draws Fig. 4(b) (one sole in contact, the other sole and both hands floating) but shows
no run of it. ``fig4b_reach_hands`` draws, per axis x, y, z, each floating body's measured
position against its target (left hand, right hand, swing sole), and the horizontal CoM against
the support sole's measured centre, as Fig. 10 does for the leg reach.

Differs from the paper: there is no such figure in the paper; the layout is ours.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from repro.errors import ReproError
from repro.plots.common import ACTUAL, COLUMN_WIDTH, finish_time_series, new_figure, read_run, styled
from repro.plots.reach import SOLE_CENTRE, reach_sides
from repro.plots.squat import _min_span

BODIES = (("lhand", "left hand", "tab:blue"), ("rhand", "right hand", "tab:green"), ("swing", "swing sole", "black"))


@styled
def fig4b_reach_hands(run_dir: Path, out_dir: Path) -> list[Path]:
    """figures/fig4b_reach_hands.png: hands and swing sole against their targets (x, y, z); CoM x, y against the sole."""
    run = read_run(run_dir)
    if "lhand_x" not in run.trace.columns:
        raise ReproError(f"{run.path}: trace has no hand columns (lhand_x ...): is this a reach_hands run?")
    support, swing = reach_sides(run)
    t = run.t
    fig = new_figure(COLUMN_WIDTH, 6.0)
    axes = fig.subplots(5, 1, sharex=True)
    for ax, a in zip(axes[:3], "xyz"):
        values = []
        for pre, label, color in BODIES:
            y = run.column(f"{swing}_{a}" if pre == "swing" else f"{pre}_{a}")
            y_des = run.column(f"swing_{a}_des" if pre == "swing" else f"{pre}_{a}_des")
            ax.plot(t, y, color=color, lw=1.0, label=label)
            ax.plot(t, y_des, color=color, lw=0.8, ls="--", label=f"{label} target")
            values += [y, y_des]
        _min_span(ax, np.concatenate(values), 0.04)
        ax.set_ylabel(f"${a}$ [m]")
    axes[0].legend(loc="center left", bbox_to_anchor=(1.0, 0.5), borderaxespad=0.4, title="solid: actual\ndashed: target")
    for ax, a in zip(axes[3:], "xy"):
        y, sole = run.column(f"com_{a}"), run.column(f"{support}_{a}")
        ax.plot(t, y, label=f"${a}_C$", **ACTUAL)
        ax.plot(t, sole, label="sole centre", **SOLE_CENTRE)
        _min_span(ax, np.concatenate([y, sole]), 0.04)
        ax.set_ylabel(f"${a}_C$ [m]")
        ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), borderaxespad=0.4)
    for ax in axes:
        ax.margins(x=0)
    return [finish_time_series(fig, axes, run, Path(out_dir) / "fig4b_reach_hands.png")]


def figures_reach_hands(run_dir: Path, out_dir: Path) -> list[Path]:
    """the figure of config reach_hands."""
    return fig4b_reach_hands(run_dir, out_dir)
