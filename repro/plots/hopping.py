"""Continuous hopping as a run (Sec. V-C's text claim, no figure in the paper).

``hopping_fig`` draws, against time, the CoM height with the height spring's rest z0 (eq. 23's
reference), each sole's contact flag with the flight phases shaded (both flags 0), and the hop energy
E against its target E* (the energy rule of ``repro.scenarios.hopping``); a fourth panel zooms on
two hops.

Differs from the paper: there is no such figure in the paper; the layout is ours.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from repro.errors import ReproError
from repro.metrics import flight_phases
from repro.plots.common import ACTUAL, COLUMN_WIDTH, DESIRED, finish_time_series, new_figure, read_run, styled

ZOOM = 1.0  # s of the zoom panel, ending at the last flight's landing


def _shade_flights(ax, t: np.ndarray, phases) -> None:
    for a, b, _ in phases:
        ax.axvspan(t[a], t[b - 1], color="tab:orange", alpha=0.25, lw=0)


@styled
def hopping_fig(run_dir: Path, out_dir: Path) -> list[Path]:
    """figures/hopping.png: CoM height, contact flags with the flights shaded, hop energy; a zoom on the last hops."""
    run = read_run(run_dir)
    if "hop_energy" not in run.trace.columns:
        raise ReproError(f"{run.path}: trace has no hop_energy column: is this a hopping run?")
    t = run.t
    phases = flight_phases(run.trace, run.meta["log_period"])
    fig = new_figure(COLUMN_WIDTH, 5.2)
    axes = fig.subplots(4, 1)
    z, z_des = run.column("com_z"), run.column("com_z_des")
    for ax in (axes[0], axes[3]):
        _shade_flights(ax, t, phases)
        ax.plot(t, z, label="$z_C$", **ACTUAL)
        ax.plot(t, z_des, label=r"$z_0$ (eq. 23)", **DESIRED)
        ax.set_ylabel("$z_C$ [m]")
    axes[0].legend(loc="center left", bbox_to_anchor=(1.0, 0.5), borderaxespad=0.4, title="shaded: flight")
    ax = axes[1]
    _shade_flights(ax, t, phases)
    ax.step(t, run.column("lfoot_contact") + 1.5, where="post", color="tab:blue", lw=0.8, label="left sole")
    ax.step(t, run.column("rfoot_contact"), where="post", color="tab:green", lw=0.8, label="right sole")
    ax.set_yticks([0, 1, 1.5, 2.5], ["0", "1", "0", "1"])
    ax.set_ylabel("contact")
    ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), borderaxespad=0.4)
    ax = axes[2]
    ax.plot(t, run.column("hop_energy"), label="$E$", **ACTUAL)
    ax.plot(t, run.column("hop_energy_des"), label="$E^*$", **DESIRED)
    ax.set_ylabel("$E$ [J]")
    ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), borderaxespad=0.4)
    for ax in axes[:3]:
        ax.set_xlim(t[0], t[-1])
        ax.tick_params(labelbottom=False)
    axes[2].tick_params(labelbottom=True)
    end = t[phases[-1][1] - 1] + 0.1 if phases else t[-1]
    axes[3].set_xlim(max(t[0], end - ZOOM), end)
    return [finish_time_series(fig, axes, run, Path(out_dir) / "hopping.png", hspace=0.25)]


def figures_hopping(run_dir: Path, out_dir: Path) -> list[Path]:
    """the figure of config hopping."""
    return hopping_fig(run_dir, out_dir)
