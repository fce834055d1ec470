"""Robustness studies (issue 24): success rates with 95 % Wilson intervals, tracking errors, breaking points.

Reads the committed results ``data/studies/robustness*.csv`` (copies of each sweep's results.csv,
``make robustness`` reruns them) and the study files ``configs/studies/robustness*.yaml``; writes one
figure per study (survival rate against the study's x key with its Wilson interval, one line per
value of the other grid key) and the REPORT section ``robustness_section``.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from repro.config import yaml_load

ROOT = Path(__file__).resolve().parent.parent
Z95 = 1.959964  # two-sided 95 % normal quantile
HOLDS = 0.9  # a level "holds" when at least 90 % of its seeds survive
TRACKING = {"squat": "rms_com_err_z", "reach": "rms_com_err_y", "stand_push": "max_com_err_x", "walking": "rms_com_err_y"}


def wilson(k: int, n: int, z: float = Z95) -> tuple[float, float]:
    """95 % Wilson score interval of a success rate k / n: (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n)."""
    if n == 0:
        return math.nan, math.nan
    p = k / n
    centre, half = p + z * z / (2 * n), z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, (centre - half) / (1 + z * z / n)), min(1.0, (centre + half) / (1 + z * z / n))  # [0, 1] to the last bit


def studies(study_dir: Path | None = None, data_dir: Path | None = None) -> list[tuple[dict, pd.DataFrame]]:
    """(study spec, its committed results) for every robustness study with results."""
    out = []
    for path in sorted((study_dir or ROOT / "configs" / "studies").glob("robustness*.yaml")):
        spec = yaml_load(path.read_text())
        csv = (data_dir or ROOT / "data" / "studies") / f"{spec['name']}.csv"
        if csv.is_file():
            out.append((spec, pd.read_csv(csv)))
    return out


def summary(spec: dict, df: pd.DataFrame) -> pd.DataFrame:
    """One row per grid level (all seeds): seeds, survived, rate and its Wilson interval, median and 90th
    percentile of the tracking error (mm, over all seeds' runs up to their end)."""
    keys = list(spec["grid"])
    scenario = yaml_load((ROOT / spec["base"]).read_text())["scenario"]["type"]
    err = TRACKING[scenario]
    rows = []
    for level, g in df.groupby(keys, sort=False):
        level = level if isinstance(level, tuple) else (level,)
        k, n = int(g.survived.sum()), len(g)
        lo, hi = wilson(k, n)
        rows.append({**dict(zip(keys, level)), "seeds": n, "survived": k, "rate": k / n, "lo": lo, "hi": hi,
                     "err": err, "err_median_mm": 1e3 * g[err].median(), "err_p90_mm": 1e3 * g[err].quantile(0.9)})
    order = {key: {v: i for i, v in enumerate(spec["grid"][key])} for key in keys}
    table = pd.DataFrame(rows)
    return table.sort_values(keys, key=lambda s: s.map(lambda v: _rank(order[s.name], v))).reset_index(drop=True)


def _rank(order: dict, v) -> int:
    for key, i in order.items():
        if np.isclose(float(key), float(v)):
            return i
    return len(order)


def breaking_point(spec: dict, table: pd.DataFrame) -> str:
    """'holds up to LEVEL (rate), breaks at LEVEL (rate)' along the study's x key, mild to severe as in its grid."""
    x = spec["x"]
    others = [k for k in spec["grid"] if k != x]
    parts = []
    for level, g in (table.groupby(others, sort=False) if others else [((), table)]):
        held = None
        for _, r in g.iterrows():
            if r.rate < HOLDS:
                where = f"{', '.join(f'{k} = {v:g}' for k, v in zip(others, np.atleast_1d(level)))}: " if others else ""
                rate = f"{r.survived}/{r.seeds} survived, {100 * r.rate:.0f} % [{100 * r.lo:.0f}, {100 * r.hi:.0f}]"
                if held is not None:
                    parts.append(f"{where}holds up to {x} = {held:g} (next level {r[x]:g}: {rate})")
                else:
                    parts.append(f"{where}fails already at the mildest level tried, {x} = {r[x]:g} ({rate})")
                break
            held = r[x]
        else:
            where = f"{', '.join(f'{k} = {v:g}' for k, v in zip(others, np.atleast_1d(level)))}: " if others else ""
            parts.append(f"{where}holds at every level tried (up to {x} = {held:g}, {100 * g.rate.iloc[-1]:.0f} % survived)")
    return "; ".join(parts)


def figure(spec: dict, table: pd.DataFrame, out: Path) -> Path:
    """Survival rate against the study's x key with 95 % Wilson intervals, one line per other grid level; not drawn
    again from the same spec and table (``repro.rendered.cached_figure``)."""
    from repro.rendered import cached_figure

    return cached_figure(out, {"spec": spec, "table": table.to_csv()}, lambda o: _draw(spec, table, o))


def _draw(spec: dict, table: pd.DataFrame, out: Path) -> Path:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    x = spec["x"]
    others = [k for k in spec["grid"] if k != x]
    fig, ax = plt.subplots(figsize=(5.5, 3.5))
    for level, g in (table.groupby(others, sort=False) if others else [((), table)]):
        label = ", ".join(f"{k.split('.')[-1]} = {v:g}" for k, v in zip(others, np.atleast_1d(level))) or None
        xs = np.arange(len(g)) if x == "sim.contact.stiffness" else g[x].to_numpy(float)
        ax.errorbar(xs, g.rate, yerr=[g.rate - g.lo, g.hi - g.rate], marker="o", capsize=3, label=label)
        if x == "sim.contact.stiffness":
            ax.set_xticks(xs, [f"{v:g}" for v in g[x]])
    ax.set_ylim(-0.05, 1.05)
    ax.set_xlabel((spec.get("labels") or {}).get(x, x))
    ax.set_ylabel(f"survived, of {int(table.seeds.iloc[0])} seeds (95 % Wilson)")
    ax.set_title(spec["name"], fontsize=9)
    if others:
        ax.legend(fontsize=8)
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def _fmt(v) -> str:
    return f"{v:g}" if isinstance(v, (int, float, np.floating, np.integer)) else str(v)


def robustness_section(report_dir: Path, study_dir: Path | None = None, data_dir: Path | None = None) -> list[str]:
    """The REPORT section "Robustness": per study a table of success rates and tracking errors, where it
    breaks, its figure; the paper's controller and the joint-PD baseline side by side where both ran."""
    found = studies(study_dir, data_dir)
    lines = ["## Robustness (issue 24)", "",
             "Seeded Monte-Carlo studies (`configs/studies/robustness*.yaml`, `make robustness` reruns them; "
             "results `data/studies/robustness*.csv`). Each row of a table is one perturbation level over its seeds; "
             f"a level *holds* when >= {HOLDS:.0%} of its seeds survive. Rates with 95 % Wilson intervals; tracking "
             "error: median and 90th percentile over the seeds (every run, up to its end), mm. Every cell also has "
             "2 N m (std) of actuator noise per control tick (`perturb.torque_noise`), drawn from its seed.", ""]
    if not found:
        return lines + ["No committed results.", ""]
    total = sum(len(df) for _, df in found)
    lines += [f"{len(found)} studies, {total} cells.", ""]
    for spec, df in found:
        table = summary(spec, df)
        who = "joint-PD baseline" if spec.get("controller") else "paper's controller"
        keys = list(spec["grid"])
        fig = figure(spec, table, ROOT / spec.get("figure", f"figures/studies/{spec['name']}.png"))
        lines += [f"### {spec['name']} ({who})", "", f"*{spec.get('description', '')}*", "",
                  "| " + " | ".join(keys) + " | survived | rate [95 % CI] | " + f"{table.err.iloc[0]} median / p90 [mm] |",
                  "|" + "---|" * (len(keys) + 3)]
        for _, r in table.iterrows():
            lines.append("| " + " | ".join(_fmt(r[k]) for k in keys) + f" | {r.survived}/{r.seeds} | "
                         f"{100 * r.rate:.0f} % [{100 * r.lo:.0f}, {100 * r.hi:.0f}] | {r.err_median_mm:.1f} / {r.err_p90_mm:.1f} |")
        lines += ["", f"Where it breaks: {breaking_point(spec, table)}.", "",
                  f"![{spec['name']}]({Path(fig).resolve().relative_to(ROOT) if report_dir.resolve() == ROOT else fig})", ""]
    pairs = [(s, d, b, bd) for s, d in found for b, bd in found if b["name"] == s["name"] + "_jointpd"]
    if pairs:
        lines += ["### Paper's controller vs joint-PD baseline", "", "| study | level | paper | joint PD |", "|---|---|---|---|"]
        for s, d, b, bd in pairs:
            ta, tb = summary(s, d), summary(b, bd)
            keys = list(s["grid"])
            for (_, ra), (_, rb) in zip(ta.iterrows(), tb.iterrows()):
                level = ", ".join(f"{k} = {_fmt(ra[k])}" for k in keys)
                lines.append(f"| {s['name']} | {level} | {ra.survived}/{ra.seeds} [{100 * ra.lo:.0f}, {100 * ra.hi:.0f} %] | "
                             f"{rb.survived}/{rb.seeds} [{100 * rb.lo:.0f}, {100 * rb.hi:.0f} %] |")
        lines.append("")
    return lines
