"""Figure and numbers of the distribution study (configs/studies/distribution_push.yaml, docs/qp.md).

Reads a sweep folder only (``results.csv`` and each cell's ``trace.csv``), never simulates:

- per cell, from its trace: the fraction of logged ticks with a commanded pulling corner
  (``pull_corners > 0``), with a commanded force outside the contact's Coulomb cone
  (``cone_violations > 0``) and, for the QP, with a fallback (``qp_fallback > 0``), each over
  the rows up to the end of the run (a fall ends it);
- per distribution, support and push direction: the largest push survived with every smaller
  push of that direction survived too (``largest_survived_n``), and the largest survived at all.

Run: ``python -m repro.plots.distribution_push DIR [DIR2 ...] [--labels L1 L2 ...] [--out PNG]``.
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from repro.errors import ReproError
from repro.plots.common import COLUMN_WIDTH, REPO_ROOT, new_figure, save_png, styled
from repro.traces import read_trace

KEYS = {"distribution": "controller.distribution", "support": "scenario.support",
        "force": "scenario.push_force", "direction": "scenario.push_direction"}
STYLE = {"pinv": {"color": "black", "linestyle": "-", "marker": "o"},
         "qp": {"color": "tab:blue", "linestyle": "--", "marker": "s"}}
LABEL = {"pinv": "eq. 10 pseudo-inverse", "qp": "QP (unilateral + cone)"}
SUPPORT = {"both": "both feet", "left": "left foot"}


def cell_table(sweep_dir: Path) -> pd.DataFrame:
    """results.csv with the per-cell fractions computed from each cell's trace (see module docstring)."""
    sweep_dir = Path(sweep_dir)
    path = sweep_dir / "results.csv"
    if not path.is_file():
        raise ReproError(f"{path}: sweep results not found (run: repro sweep configs/studies/distribution_push.yaml)")
    df = pd.read_csv(path)
    missing = [k for k in KEYS.values() if k not in df.columns]
    if missing:
        raise ReproError(f"{path}: not this study's table, missing grid keys {missing}")
    df = df.rename(columns={v: k for k, v in KEYS.items()})
    rows = []
    for cell_id, status in zip(df.cell_id, df.status):
        trace_path = sweep_dir / "cells" / cell_id / "trace.csv"
        if status not in ("ok", "fell", "diverged") or not trace_path.is_file():
            rows.append({"pull_fraction": np.nan, "cone_fraction": np.nan, "fallback_fraction": np.nan,
                         "fallback_max": np.nan, "rows": 0})
            continue
        t = read_trace(trace_path)
        rows.append({"pull_fraction": float((t.pull_corners > 0).mean()),
                     "cone_fraction": float((t.cone_violations > 0).mean()),
                     "fallback_fraction": float((t.qp_fallback > 0).mean()) if t.qp_fallback.notna().any() else np.nan,
                     "fallback_max": float(t.qp_fallback.max()) if t.qp_fallback.notna().any() else np.nan,
                     "rows": len(t)})
    return pd.concat([df.reset_index(drop=True), pd.DataFrame(rows)], axis=1)


def largest_survived(cells: pd.DataFrame) -> pd.DataFrame:
    """Per (distribution, support, direction): largest push (N) survived together with every smaller one,
    and the largest survived at all (differs when survival is not monotone in the force)."""
    out = []
    for (d, s, a), g in cells.groupby(["distribution", "support", "direction"], sort=True):
        g = g.sort_values("force")
        ok = (g.status == "ok").to_numpy()
        forces = g.force.to_numpy(dtype=float)
        first_fall = np.flatnonzero(~ok)
        mono = forces[:first_fall[0]].max() if len(first_fall) and first_fall[0] > 0 else (0.0 if len(first_fall) else forces.max())
        out.append({"distribution": d, "support": s, "direction": a, "largest_survived_n": float(mono),
                    "largest_survived_any_n": float(forces[ok].max()) if ok.any() else 0.0})
    return pd.DataFrame(out)


@styled
def figure(runs: list[tuple[str, pd.DataFrame]], out: Path) -> Path:
    """One row per support. A column per sweep (``runs``: (label, cells) pairs, e.g. two gain sets):
    the largest survived push vs its direction, pinv and QP. Last column: fraction of logged ticks
    commanding a pulling corner, mean over the directions, vs the push magnitude (every sweep)."""
    supports = [s for s in SUPPORT if any(s in set(c.support) for _, c in runs)]
    fmax = max(c.force.max() for _, c in runs)
    fig = new_figure(2 * COLUMN_WIDTH, 1.9 * len(supports) + 0.3)
    axes = fig.subplots(len(supports), len(runs) + 1, squeeze=False)
    dash = ["-", "--", ":", "-."]
    for row, s in enumerate(supports):
        ax_p = axes[row][-1]
        for k, (label, cells) in enumerate(runs):
            best = largest_survived(cells)
            ax_s = axes[row][k]
            for d in ("pinv", "qp"):
                b = best[(best.distribution == d) & (best.support == s)].sort_values("direction")
                if len(b):
                    ax_s.plot(b.direction, b.largest_survived_n, label=LABEL[d], markersize=3, **STYLE[d])
                c = cells[(cells.distribution == d) & (cells.support == s)]
                if len(c):
                    m = c.groupby("force", as_index=False)["pull_fraction"].mean()
                    ax_p.plot(m.force, 100 * m.pull_fraction, label=f"{d}, {label}", markersize=3,
                              color=STYLE[d]["color"], marker=STYLE[d]["marker"], linestyle=dash[k % len(dash)])
            ax_s.set_xticks(sorted(set(cells.direction)), [f"{a:g}" for a in sorted(set(cells.direction))])
            ax_s.set_xlabel("push direction [deg]")
            ax_s.set_ylabel("largest survived push [N]")
            ax_s.set_ylim(0, 1.08 * fmax)
            ax_s.set_title(f"{SUPPORT[s]}, {label}")
            if row == 0 and k == 0:
                ax_s.legend(loc="upper left")
        ax_p.set_xlabel("push magnitude [N]")
        ax_p.set_ylabel("ticks pulling [%]")
        ax_p.set_title(f"{SUPPORT[s]}: mean over directions")
        if row == 0:
            ax_p.legend(loc="center right", fontsize=5)
    fig.tight_layout()
    return save_png(fig, out)


def summary_markdown(cells: pd.DataFrame) -> str:
    """The study's numbers as Markdown tables (pasted into docs/qp.md)."""
    best = largest_survived(cells)
    lines = ["| support | distribution | " + " | ".join(f"{a:g} deg" for a in sorted(set(best.direction))) + " |",
             "|---|---|" + "---|" * len(set(best.direction))]
    for s in SUPPORT:
        for d in ("pinv", "qp"):
            b = best[(best.support == s) & (best.distribution == d)].sort_values("direction")
            if not len(b):
                continue
            vals = [f"{m:g}" + ("" if m == a else f" ({a:g})") for m, a in zip(b.largest_survived_n, b.largest_survived_any_n)]
            lines.append(f"| {SUPPORT[s]} | {d} | " + " | ".join(vals) + " |")
    lines += ["", "| support | distribution | cells survived | ticks pulling [%] | ticks outside cone [%] | ticks with QP fallback [%] | max fallback level |",
              "|---|---|---|---|---|---|---|"]
    for s in SUPPORT:
        for d in ("pinv", "qp"):
            c = cells[(cells.support == s) & (cells.distribution == d)]
            if not len(c):
                continue
            w = c.rows / c.rows.sum()  # tick-weighted over the cells
            fb = "n/a" if d == "pinv" else f"{100 * (w * c.fallback_fraction).sum():.2f}"
            fbm = "n/a" if d == "pinv" else f"{c.fallback_max.max():g}"
            lines.append(f"| {SUPPORT[s]} | {d} | {(c.status == 'ok').sum()} / {len(c)} | {100 * (w * c.pull_fraction).sum():.2f} | "
                         f"{100 * (w * c.cone_fraction).sum():.2f} | {fb} | {fbm} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep_dirs", type=Path, nargs="+", help="sweep folders of this study (e.g. two gain sets)")
    ap.add_argument("--labels", nargs="+", default=None, help="one label per sweep folder")
    ap.add_argument("--out", type=Path, default=REPO_ROOT / "figures" / "studies" / "distribution_push.png")
    args = ap.parse_args(argv)
    labels = args.labels or [d.name for d in args.sweep_dirs]
    if len(labels) != len(args.sweep_dirs):
        print(f"error: --labels: {len(labels)} labels for {len(args.sweep_dirs)} sweep folders")
        return 2
    runs = []
    for label, d in zip(labels, args.sweep_dirs):
        try:
            cells = cell_table(d)
        except ReproError as exc:
            print(f"error: {exc}")
            return 2
        print(f"read {d / 'results.csv'} and {int((cells.rows > 0).sum())} cell traces ({label})")
        print(summary_markdown(cells))
        runs.append((label, cells))
    print(f"wrote {figure(runs, args.out)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
