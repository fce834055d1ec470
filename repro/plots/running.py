"""Running as a run (Sec. V-C's "2 m/s walking (running)", no figure in the paper).

``running_fig`` draws, against time, the forward CoM speed with its reference (eq. 23) and the
2 +- 0.2 m/s band of the claim, the CoM height with the height spring's rest, and each sole's contact
flag, the flight phases (both flags 0) shaded in every panel.

Differs from the paper: there is no such figure in the paper; the layout is ours.
"""
from __future__ import annotations

from pathlib import Path

from repro.errors import ReproError
from repro.metrics import RUN_SPEED, RUN_SPEED_TOL, flight_phases
from repro.plots.common import ACTUAL, COLUMN_WIDTH, DESIRED, finish_time_series, new_figure, read_run, styled
from repro.plots.hopping import _shade_flights


@styled
def running_fig(run_dir: Path, out_dir: Path) -> list[Path]:
    """figures/running.png: forward CoM speed, CoM height and contact flags against time, flights shaded."""
    run = read_run(run_dir)
    if "hop_energy" not in run.trace.columns or "touchdowns" not in run.trace.columns:
        raise ReproError(f"{run.path}: trace has no hop_energy or touchdowns column: is this a running run?")
    t = run.t
    phases = flight_phases(run.trace, run.meta["log_period"])
    fig = new_figure(COLUMN_WIDTH, 4.0)
    axes = fig.subplots(3, 1, sharex=True)
    for ax in axes:
        _shade_flights(ax, t, phases)
    ax = axes[0]
    ax.axhspan(RUN_SPEED - RUN_SPEED_TOL, RUN_SPEED + RUN_SPEED_TOL, color="tab:green", alpha=0.15, lw=0, label="claim")
    ax.plot(t, run.column("com_vx"), label=r"$\dot x_C$", **ACTUAL)
    ax.plot(t, run.column("com_vx_des"), label="reference", **DESIRED)
    ax.set_ylabel(r"$\dot x_C$ [m/s]")
    ax = axes[1]
    ax.plot(t, run.column("com_z"), label="$z_C$", **ACTUAL)
    ax.plot(t, run.column("com_z_des"), label="$z_0$", **DESIRED)
    ax.set_ylabel("$z_C$ [m]")
    ax = axes[2]
    ax.step(t, run.column("lfoot_contact") + 1.5, where="post", color="tab:blue", lw=0.8, label="left sole")
    ax.step(t, run.column("rfoot_contact"), where="post", color="tab:green", lw=0.8, label="right sole")
    ax.set_yticks([0, 1, 1.5, 2.5], ["0", "1", "0", "1"])
    ax.set_ylabel("contact")
    for ax in axes:
        ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), borderaxespad=0.4)
        ax.margins(x=0)
    axes[0].get_legend().set_title("shaded: flight")
    return [finish_time_series(fig, axes, run, Path(out_dir) / "running.png")]


def figures_running(run_dir: Path, out_dir: Path) -> list[Path]:
    """the figure of config running."""
    return running_fig(run_dir, out_dir)
