"""Figures of a parameter sweep, from its results table only (never simulating).

One grid key gives a line plot of the metric against it (one line per combination of the
other swept keys); two give a heat map (the mean over any other swept key, said in the
title). Cells that fell, diverged or raised are marked, since their metric covers only the
part of the run before the fall.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
from pydantic import BaseModel

from repro.config import SCENARIOS, Config
from repro.errors import ReproError
from repro.plots.common import COLUMN_WIDTH, new_figure, save_png, styled
from repro.sweep import GENERIC_METRICS, RUN_COLUMNS

MAX_LINES = 8  # more combinations of the other keys than this: plot their mean instead


def field_unit(dotted: str) -> str:
    """The unit recorded in the config schema for a dotted key (``controller.com.kp_z`` -> N/m)."""
    keys = dotted.split(".")
    model, info = Config, None
    for depth, key in enumerate(keys):
        if model is None:
            return ""
        if depth == 1 and keys[0] == "scenario":
            fields = {n: f for s in SCENARIOS.values() for n, f in s.model_fields.items()}
        else:
            fields = model.model_fields
        info = fields.get(key)
        if info is None:
            return ""
        ann = info.annotation
        model = ann if isinstance(ann, type) and issubclass(ann, BaseModel) else None
    return (info.description or "") if info is not None else ""


def _label(key: str, labels: dict[str, str] | None = None) -> str:
    """An axis label: the study's own for this key, else the key and the unit from the schema."""
    if labels and key in labels:
        return labels[key]
    unit = GENERIC_METRICS.get(key) or field_unit(key)
    unit = unit.split(",")[0].strip()
    return f"{key} [{unit}]" if unit else key


def _log_scale(values: np.ndarray) -> bool:
    v = np.asarray(values, dtype=float)
    return bool(v.size > 2 and np.all(v > 0) and v.max() / v.min() >= 10.0)


def _check(table: pd.DataFrame, keys: list[str], metric: str, source: str) -> list[str]:
    if "cell_id" not in table.columns:
        raise ReproError(f"{source}: not a sweep results table (no cell_id column)")
    cols = list(table.columns)
    params = cols[:cols.index("cell_id")]  # layout of repro.sweep.results_table: params, run columns, metrics
    for k in keys:
        if k not in params:
            raise ReproError(f"{source}: {k!r} is not a swept key (swept: {', '.join(params)})")
    if metric not in table.columns or metric in params or metric in RUN_COLUMNS:
        metrics = [c for c in cols if c not in params and c not in RUN_COLUMNS]
        raise ReproError(f"{source}: no metric {metric!r} (metrics: {', '.join(metrics)})")
    return [p for p in params if p not in keys and table[p].nunique() > 1]


@styled
def plot_line(table: pd.DataFrame, x: str, metric: str, out: Path, source: str = "results.csv",
              labels: dict[str, str] | None = None, mark: dict | None = None) -> Path:
    """The metric against one swept key; failed cells drawn as red crosses, ``mark[x]`` as a dotted line."""
    others = _check(table, [x], metric, source)
    fig = new_figure(COLUMN_WIDTH, 2.4)
    ax = fig.add_subplot(1, 1, 1)
    groups = list(table.groupby(others, sort=True)) if others else [((), table)]
    title = ""
    if len(groups) > MAX_LINES:
        table = table.groupby(x, as_index=False).agg({metric: "mean", "status": lambda s: "ok" if (s == "ok").all() else "fell"})
        groups, title = [((), table)], f"mean over {', '.join(others)}"
    for name, g in groups:
        g = g.sort_values(x)
        name = name if isinstance(name, tuple) else (name,)
        label = ", ".join(f"{k} = {v}" for k, v in zip(others, name)) or None
        ax.plot(g[x], g[metric], marker="o", markersize=3, label=label)
        bad = g[g["status"] != "ok"]
        if len(bad):
            ax.plot(bad[x], bad[metric], linestyle="none", marker="x", color="tab:red", markersize=5)
    if pd.api.types.is_numeric_dtype(table[x]) and _log_scale(table[x].to_numpy()):
        ax.set_xscale("log")
    if mark and x in mark:
        ax.axvline(mark[x], color="0.5", linestyle=":", linewidth=0.8)
    ax.set_xlabel(_label(x, labels))
    ax.set_ylabel(_label(metric, labels))
    if title:
        ax.set_title(title)
    if len(groups) > 1:
        ax.legend()
    return save_png(fig, out)


def x_tick_style(labels: list[str], width_chars: int = 36) -> dict:
    """Tick label keywords for a heat map's x axis: slanted when the labels would not fit side by side.

    About ``width_chars`` characters fit across the column-wide axis; more than 9 cells, or cells
    whose widest label times their count exceeds that, get labels slanted by 45 deg, anchored at
    their tick.
    """
    if len(labels) > 9 or len(labels) * max((len(t) for t in labels), default=0) > width_chars:
        return {"rotation": 45, "ha": "right", "rotation_mode": "anchor"}
    return {"rotation": 0}


def _tick_labels(values) -> list[str]:
    """A heat map axis's tick labels: numbers in %g, anything else as its string."""
    return [f"{v:g}" if isinstance(v, (int, float)) else str(v) for v in values]


@styled
def plot_heatmap(table: pd.DataFrame, x: str, y: str, metric: str, out: Path, source: str = "results.csv",
                 labels: dict[str, str] | None = None, mark: dict | None = None) -> Path:
    """The metric over two swept keys, each cell annotated; cells that did not finish ok hatched.

    ``mark``: ``{x: value, y: value}`` of a cell to outline (e.g. the paper's values).
    """
    others = _check(table, [x, y], metric, source)
    if x == y:
        raise ReproError(f"{source}: --x and --y are both {x!r}")
    table = _null_first(table, (x, y))
    grid = table.pivot_table(index=y, columns=x, values=metric, aggfunc="mean", dropna=False, observed=False)
    ok = table.assign(_ok=(table["status"] == "ok").astype(float)).pivot_table(index=y, columns=x, values="_ok",
                                                                               aggfunc="min", observed=False)
    xs, ys = list(grid.columns), list(grid.index)
    fig = new_figure(COLUMN_WIDTH, 2.8)
    ax = fig.add_subplot(1, 1, 1)
    z = grid.to_numpy(dtype=float)
    im = ax.imshow(np.ma.masked_invalid(z), origin="lower", aspect="auto", cmap="viridis")
    finite = z[np.isfinite(z)]
    mid = 0.5 * (finite.min() + finite.max()) if finite.size else 0.0
    for i in range(len(ys)):
        for j in range(len(xs)):
            failed = ok.reindex(index=ys, columns=xs).to_numpy()[i, j] < 1.0
            text = "n/a" if not np.isfinite(z[i, j]) else f"{z[i, j]:.3g}"
            if failed:
                ax.add_patch(_hatch(j, i))
                text += "\n(fell)"
            ax.text(j, i, text, ha="center", va="center", fontsize=6,
                    color="white" if np.isfinite(z[i, j]) and z[i, j] < mid else "black")
    if mark and x in mark and y in mark and mark[x] in xs and mark[y] in ys:
        from matplotlib.patches import Rectangle

        ax.add_patch(Rectangle((xs.index(mark[x]) - 0.5, ys.index(mark[y]) - 0.5), 1.0, 1.0, fill=False,
                               edgecolor="white", linewidth=1.5))
    xlabels = _tick_labels(xs)
    ax.set_xticks(range(len(xs)), xlabels, **x_tick_style(xlabels))
    ax.set_yticks(range(len(ys)), _tick_labels(ys))
    ax.set_xlabel(_label(x, labels))
    ax.set_ylabel(_label(y, labels))
    if others:
        ax.set_title(f"mean over {', '.join(others)}")
    fig.colorbar(im, ax=ax, label=_label(metric, labels))
    return save_png(fig, out)


def _null_first(table: pd.DataFrame, keys) -> pd.DataFrame:
    """A key swept over null (a switch off) and numbers: its values as ordered categories, "null" first, so that the
    heat map has a row or column for it (pandas drops NaN from a pivot's index)."""
    table = table.copy()
    for k in keys:
        if table[k].isna().any():
            values = sorted(table[k].dropna().unique().tolist())
            table[k] = pd.Categorical(table[k].astype(object).where(table[k].notna(), "null"),
                                      categories=["null"] + values, ordered=True)
    return table


def _hatch(j: int, i: int):
    from matplotlib.patches import Rectangle

    return Rectangle((j - 0.5, i - 0.5), 1.0, 1.0, fill=False, hatch="///", edgecolor="tab:red", linewidth=0.0)


def plot_sweep(table: pd.DataFrame, x: str, metric: str, out: Path, y: str | None = None,
               source: str = "results.csv", labels: dict[str, str] | None = None, mark: dict | None = None) -> Path:
    """A line plot (``y`` None) or a heat map of ``metric`` from a sweep's results table.

    ``labels`` maps a key or metric to its axis label, ``mark`` names a cell to outline (a
    study's ``labels`` and ``mark``).
    """
    if y is None:
        return plot_line(table, x, metric, out, source, labels, mark)
    return plot_heatmap(table, x, y, metric, out, source, labels, mark)
