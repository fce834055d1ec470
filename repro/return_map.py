"""The gait's return map in forward speed: v at each support exchange against the one before.

Sec. V-C: the SWC gaits of Fig. 11 (f_xu = 0) are "not asymptotically stable, but Lyapunov
stable": a push moves the robot onto a neighbouring orbit, which it keeps; with eq. 23 on the
velocity (Fig. 12) the orbit is asymptotically stable. On the step-to-step map
v_k+1 = P(v_k) of the forward CoM speed at the support exchanges this reads: slope dP/dv = 1 at
the fixed point for Fig. 11, below 1 for Fig. 12.

Measured: each gait is run unpushed and with one short push of each of ``FORCES`` along its
forward axis (0.1 s at ``PUSH_AT``, Fig. 11's duration). v_k is the forward CoM velocity at the
k-th support exchange (a rise of the ``touchdowns`` column). The deviation from the unpushed run
at the same exchange, delta_k = v_k(pushed) - v_k(unpushed), removes the gait's own
step-to-step pattern (left/right, the speed ramp); the slope is the least-squares lambda of
delta_k+1 = lambda delta_k through the origin over the exchanges after the push (from the
second exchange after it: the first pair still holds the push), pooled over the pushes of both
signs; a pushed run that fell is kept in the table and left out of the fit. Its 95 % interval is a bootstrap over the pushed runs and their exchange pairs (resampled
with replacement, 2000 draws, seed 0), since pairs of one run are not independent.

``repro return-map`` (or ``python -m repro.return_map``) runs what is missing into
``runs/return_map/`` and writes ``data/studies/return_map.csv`` (one row per exchange) and
``data/studies/return_map_slopes.csv``, and the figure ``figures/return_map.png``.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

REPO = Path(__file__).resolve().parent.parent
GAITS = {"push_walking": {"push_at": 2.0, "duration": 4.5}, "speed_walking": {"push_at": 5.0, "duration": 7.5}}
FORCES = (-100.0, -50.0, 50.0, 100.0)  # N along the forward axis, 0.1 s: 0.07-0.13 m/s of CoM speed
PUSH_DURATION = 0.1  # s (Fig. 11)
BOOTSTRAP = 2000
FIRST_PAIR = 1  # exchanges after the push before pairs are counted (the first holds the push itself)


def run_name(gait: str, force: float) -> str:
    return f"{gait}+push{force:+g}" if force else f"{gait}+nopush"


def overrides(gait: str, force: float) -> list[str]:
    g = GAITS[gait]
    pushes = f"[{{start: {g['push_at']}, duration: {PUSH_DURATION}, force: [{force}, 0.0, 0.0]}}]" if force else "[]"
    return [f"duration={g['duration']}", "sim.loop=compiled", f"scenario.pushes={pushes}"]


def ensure_runs(root: Path, log=print) -> None:
    """Run every (gait, push) that ``root`` does not hold yet (in this process, one after another)."""
    from repro.config import load_config
    from repro.run import run_config

    for gait in GAITS:
        for f in (0.0, *FORCES):
            out = root / run_name(gait, f)
            if (out / "meta.json").exists():
                continue
            cfg = load_config(REPO / "configs" / f"{gait}.yaml", overrides(gait, f))
            res = run_config(cfg, out)
            log(f"{out.name}: {res.status} at t = {res.t_end:g} s")


def exchange_speeds(trace: pd.DataFrame, forward=(1.0, 0.0)) -> pd.DataFrame:
    """Forward CoM speed (m/s) at each support exchange: the rows where ``touchdowns`` rises."""
    td = trace.touchdowns.to_numpy()
    rows = np.flatnonzero(np.diff(td) > 0) + 1
    v = trace[["com_vx", "com_vy"]].to_numpy()[rows] @ np.asarray(forward)
    return pd.DataFrame({"k": td[rows].astype(int), "t": trace.t.to_numpy()[rows], "v": v})


def table(root: Path) -> pd.DataFrame:
    """One row per (gait, push, exchange): t, v, and delta = v - v at the same exchange unpushed."""
    from repro.traces import read_meta, read_trace

    out = []
    for gait, g in GAITS.items():
        base = exchange_speeds(read_trace(root / run_name(gait, 0.0) / "trace.csv")).set_index("k")
        for f in (0.0, *FORCES):
            run = root / run_name(gait, f)
            meta = read_meta(run / "meta.json")
            ex = exchange_speeds(read_trace(run / "trace.csv"))
            ex = ex[ex.k.isin(base.index)]
            ex["delta"] = ex.v.to_numpy() - base.loc[ex.k, "v"].to_numpy()
            ex.insert(0, "gait", gait)
            ex.insert(1, "push_N", f)
            ex["after_push"] = ex.t > g["push_at"] + PUSH_DURATION
            ex["status"] = meta["status"]
            out.append(ex)
    return pd.concat(out, ignore_index=True).sort_values(["gait", "push_N", "k"]).reset_index(drop=True)


def pairs(tab: pd.DataFrame, gait: str) -> pd.DataFrame:
    """(run, delta_k, delta_k+1) after the push, from the FIRST_PAIR-th exchange after it."""
    rows = []
    for f, r in tab[(tab.gait == gait) & (tab.push_N != 0) & (tab.status == "ok")].groupby("push_N"):
        r = r[r.after_push].sort_values("k")
        d = r.delta.to_numpy()[FIRST_PAIR:]
        rows += [(f, a, b) for a, b in zip(d[:-1], d[1:])]
    return pd.DataFrame(rows, columns=["push_N", "d0", "d1"])


@dataclass
class Slope:
    gait: str
    slope: float
    lo: float
    hi: float
    n_pairs: int
    n_runs: int


def slope(p: pd.DataFrame, gait: str, seed: int = 0) -> Slope:
    """lambda of delta_k+1 = lambda delta_k through the origin and its bootstrap 95 % interval."""
    def fit(d):
        return float((d.d0 * d.d1).sum() / (d.d0 * d.d0).sum())

    lam = fit(p)
    rng = np.random.default_rng(seed)
    groups = [g for _, g in p.groupby("push_N")]
    draws = []
    for _ in range(BOOTSTRAP):
        pick = [groups[i] for i in rng.integers(len(groups), size=len(groups))]
        d = pd.concat([g.iloc[rng.integers(len(g), size=len(g))] for g in pick])
        draws.append(fit(d))
    lo, hi = np.percentile(draws, [2.5, 97.5])
    return Slope(gait, lam, float(lo), float(hi), len(p), len(groups))


def study(root: Path = REPO / "runs" / "return_map", data: Path = REPO / "data" / "studies",
          figure: Path = REPO / "figures" / "return_map.png", log=print) -> list[Slope]:
    ensure_runs(root, log)
    tab = table(root)
    data.mkdir(parents=True, exist_ok=True)
    tab.to_csv(data / "return_map.csv", index=False, float_format="%.6g")
    slopes = [slope(pairs(tab, g), g) for g in GAITS]
    pd.DataFrame([s.__dict__ for s in slopes]).to_csv(data / "return_map_slopes.csv", index=False, float_format="%.4g")
    from repro.plots.passivity import return_map_figure

    return_map_figure(tab, slopes, figure)
    for s in slopes:
        log(f"{s.gait}: slope {s.slope:.3f} (95 % {s.lo:.3f}-{s.hi:.3f}), {s.n_pairs} pairs from {s.n_runs} pushed runs")
    log(f"wrote {data / 'return_map.csv'}, {data / 'return_map_slopes.csv'}, {figure}")
    return slopes


if __name__ == "__main__":
    study()


def report_section(report_dir: Path, data: Path = REPO / "data" / "studies", figures: Path = REPO / "figures") -> list[str]:
    """REPORT.md's paragraph on the return map (from the committed CSV) and the passivity figures present."""
    import os

    def rel(p: Path) -> str:
        return os.path.relpath(p, report_dir)

    lines = ["## Passivity and the gait's return map", "",
             "Each config's section above has the passivity certificate (`repro passivity runs/NAME --json F --figure F.png`, "
             "docs/passivity.md): the storage S = T + the controller's virtual springs (gravity compensated, eq. 13), the "
             "supply (the push at the pelvis, the moving references) and D(t) = supply - (S(t) - S(t_0)) >= -tol(t).", ""]
    figs = sorted((figures / "passivity").glob("*.png")) if (figures / "passivity").is_dir() else []
    lines += [f"![passivity {p.stem}]({rel(p)})" for p in figs] + ([""] if figs else [])
    slopes = data / "return_map_slopes.csv"
    lines += ["Return map (Sec. V-C: Fig. 11's gaits Lyapunov but not asymptotically stable, slope 1; Fig. 12's speed "
              "control, slope below 1): forward CoM speed at each support exchange after one 0.1 s push of "
              f"{', '.join(f'{f:+g}' for f in FORCES)} N, as the deviation from the unpushed run at the same exchange; "
              "slope of delta_k+1 = lambda delta_k with a bootstrap 95 % interval over the pushed runs and their pairs. "
              "Run: `repro return-map` (about 10 compiled walking runs, minutes; not in `make reproduce-all`).", ""]
    if slopes.is_file():
        df = pd.read_csv(slopes)
        lines += ["| gait | slope | 95 % interval | pairs | pushed runs |", "|---|---|---|---|---|"]
        lines += [f"| {r.gait} | {r.slope:.3f} | {r.lo:.3f}-{r.hi:.3f} | {int(r.n_pairs)} | {int(r.n_runs)} |" for r in df.itertuples()]
        lines.append("")
        tab = data / "return_map.csv"
        if tab.is_file():
            t = pd.read_csv(tab)
            fell = t[t.status != "ok"][["gait", "push_N"]].drop_duplicates()
            if len(fell):
                lines += ["Left out of the fit (fell): " + "; ".join(f"{r.gait} {r.push_N:+g} N" for r in fell.itertuples()) + ".", ""]
    else:
        lines += ["No committed results.", ""]
    fig = figures / "return_map.png"
    if fig.is_file():
        lines += [f"![return map]({rel(fig)})", ""]
    return lines
