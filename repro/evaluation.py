"""Walking evaluation that does not hang on one instant (issue 20, item 5; docs/evaluation.md).

Reads the committed results of the evaluation studies (``data/studies/<name>.csv``, copies of each sweep's
results.csv; ``make evaluation`` reruns them), applies each study's pass rule and writes the REPORT section
``evaluation_section`` and its figures. The pass rules were fixed before the runs, from the issue's "done when"
and the paper's figures. None of them is a threshold chosen after seeing the results:

- ``push_offsets``: Fig. 11's five-push schedule, shifted whole over 16 offsets spanning one stride, is survived
  when the run walks to the end (status ok at its duration). Target: >= 14 of 16 (``OFFSETS_TARGET``).
- ``push_phase_speed_walking``: Fig. 12's -1500 N push, started at 8 instants 40 ms apart, is survived when the run
  walks to 12 s. Target: >= 7 of 8 (``INSTANTS_TARGET``).
- ``speed_reference``: for a reference of 0.4-1.5 m/s, unpushed and after Fig. 12's push, the run walks to 12 s and
  its mean forward CoM speed over the last 2 s is within 0.1 m/s of the reference (``repro.metrics.WALK_SPEED_TOL``
  over ``WALK_SPEED_WINDOW``).
- ``push_map_walking``: one 0.1 s push, 8 directions x 6 impulses (25-150 N s) x 8 phases of the stride; a cell
  survives when its run walks to the end. The 50 %-survival impulse of a direction (``half_survival_impulse``)
  comes from the survival rate over the 8 phases at each impulse. Beside it: the standing joint-PD baseline
  (``jointpd_push``, one phase, 5-60 N s), the printed SWC, which falls at 1.3 s, before any push of the map, and the
  stepping layer's map on the same grid (``push_map_walking_stepping``).

- ``push_phase_speed_map_stepping`` (a measurement, no target of its own): Fig. 12's push at each of
  speed_reference's 12 speeds x push_phase_speed_walking's 8 instants on the stepping layer, each cell judged as
  ``speed_reference``'s (``speed_map_lines``).

The first three are shown for both shipped gaits side by side, SWC and the stepping layer (``push_offsets_stepping``,
``push_phase_speed_walking_stepping``, ``speed_reference_stepping``: the same grids and rules), each count with its
Wilson 95 % interval (``repro.robustness.wilson``, as the robustness studies').
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd

from repro.metrics import WALK_SPEED_TOL, WALK_SPEED_WINDOW
from repro.robustness import wilson

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "data" / "studies"
FIGURES = ROOT / "figures" / "studies"
OFFSETS_TARGET = 14  # of 16 schedule offsets survived (issue 20, "done when"; the goal is 16)
INSTANTS_TARGET = 7  # of 8 push instants survived (issue 20, Fig. 12)
HALF = 0.5  # survival rate that defines the push-recovery map's threshold impulse
PUSH_DURATION = 0.1  # s, every push of the map and of the baseline (Fig. 11)
SURVIVED_AFTER = 1.0  # s: in a schedule that fell, a push counts as survived when the run went on this long past its end
SPEED_KEY, PUSH_KEY = "scenario.speed", "scenario.pushes.0.force.0"
SPEED_COLUMN = "mean_forward_com_speed_over_the_last_2_s_m_s"
OFFSET_KEY = "scenario.pushes.*.start+"
START_KEY = "scenario.pushes.0.start"
PRINTED_REFERENCE = ROOT / "data" / "reference" / "push_walking_printed.json"


def half_survival_impulse(impulse: np.ndarray, rate: np.ndarray) -> tuple[float, str]:
    """(J_50 in N s, how it was found) from survival rates at increasing impulses.

    J_50 is interpolated linearly between the last impulse of the first run of rates >= 0.5 (from the smallest
    impulse up) and the next impulse, where the rate first drops below 0.5: J_50 = J_i + (r_i - 0.5) / (r_i - r_i+1)
    (J_i+1 - J_i). Rates >= 0.5 at every impulse give the largest impulse tried and "not reached" (a lower bound);
    a rate below 0.5 already at the smallest gives that impulse and "below the grid" (an upper bound).
    """
    order = np.argsort(impulse)
    J, r = np.asarray(impulse, float)[order], np.asarray(rate, float)[order]
    if r[0] < HALF:
        return float(J[0]), f"below the grid (< {J[0]:g} N s)"
    for i in range(len(J) - 1):
        if r[i + 1] < HALF:
            return float(J[i] + (r[i] - HALF) / (r[i] - r[i + 1]) * (J[i + 1] - J[i])), "interpolated"
    return float(J[-1]), f"not reached (>= {J[-1]:g} N s)"


def _count(k: int, n: int) -> str:
    """"k/n (lo-hi %)": a count with its Wilson 95 % interval."""
    lo, hi = wilson(k, n)
    return f"{k}/{n} ({100 * lo:.0f}-{100 * hi:.0f} %)"


def _counts(counts: dict[str, tuple[int, int]]) -> str:
    """"label k/n (lo-hi %)", ...: each count with its Wilson 95 % interval."""
    return ", ".join(f"{label} {_count(k, n)}" for label, (k, n) in counts.items())


def pushes_survived(d: pd.DataFrame, schedule: list[tuple[float, float]]) -> pd.Series:
    """``push_offsets``'s push count, per row of a schedule study: of the pushes ``schedule`` ((start, duration) in s,
    each shifted by the row's OFFSET_KEY), all when the run walked to its end, else those it went on SURVIVED_AFTER s
    past."""
    ok = d.status == "ok"
    return sum((ok | (d.t_end >= start + d[OFFSET_KEY] + duration + SURVIVED_AFTER)).astype(int)
               for start, duration in schedule)


def speed_pass(d: pd.DataFrame) -> pd.Series:
    """``speed_reference``'s pass rule, per row: the run walked to its end and its mean forward speed over the last
    WALK_SPEED_WINDOW is within WALK_SPEED_TOL of the reference."""
    return (d.status == "ok") & ((d[SPEED_COLUMN] - d[SPEED_KEY]).abs() <= WALK_SPEED_TOL)


INTERVAL_NOTE = ("In brackets, each count's Wilson 95 % interval (`repro.robustness.wilson`): the survival rates over "
                 "many such cells that the count does not rule out. With 8-16 cells the intervals are 19-57 points "
                 "wide, so counts one or two apart do not tell two gaits apart.")


def _side_by_side(dfs: dict[str, pd.DataFrame], key: str) -> list[tuple[float, list]]:
    """Per value of ``key`` in any of ``dfs`` (sorted, rounded to 1e-9), each frame's row there (None: no such cell)."""
    xs = sorted({round(float(v), 9) for d in dfs.values() for v in d[key]})
    out = []
    for x in xs:
        rows = []
        for d in dfs.values():
            m = d[np.isclose(d[key].to_numpy(float), x, rtol=0.0, atol=1e-9)]
            rows.append(m.iloc[0] if len(m) else None)
        out.append((x, rows))
    return out


def _gaits(data_dir: Path, swc: str, stepping: str) -> dict[str, pd.DataFrame]:
    """One evaluation study's committed results by gait: "SWC" (``swc``) and "stepping layer" (``stepping``), the ones
    that exist."""
    out = {}
    for label, name in (("SWC", swc), ("stepping layer", stepping)):
        df = _read(name, data_dir)
        if df is not None:
            out[label] = df
    return out


def _ends_table(dfs: dict[str, pd.DataFrame], key: str, x_format: str, cell, xlabel: str, ylabel: str,
                out: Path) -> tuple[list[str], Path]:
    """The table rows "| x | one cell per gait |" over ``key``'s values (``cell(row)``, empty where a gait has no such
    run) and the figure of each gait's run ends (t_end, s) against them."""
    table = _side_by_side(dfs, key)
    rows = [f"| {x:{x_format}} | " + " | ".join("" if r is None else cell(r) for r in runs) + " |" for x, runs in table]
    ends = {g: np.array([np.nan if runs[i] is None else runs[i].t_end for _, runs in table]) for i, g in enumerate(dfs)}
    return rows, _figure_line(np.array([x for x, _ in table]), ends, xlabel, ylabel, out)


def _schedule() -> list[dict]:
    """Fig. 11's pushes as configs/push_walking.yaml sets them (start, duration in s; force in N)."""
    from repro.config import yaml_load

    return yaml_load((ROOT / "configs" / "push_walking.yaml").read_text())["scenario"]["pushes"]


def _read(name: str, data_dir: Path) -> pd.DataFrame | None:
    p = data_dir / f"{name}.csv"
    return pd.read_csv(p) if p.is_file() else None


def push_map_table(df: pd.DataFrame) -> pd.DataFrame:
    """Survival rate over the phases per (direction in deg, impulse in N s), from a map's results."""
    f = np.array([json.loads(v)[:2] for v in df["scenario.pushes.0.force"]], dtype=float)  # N, (f_x, f_y)
    out = pd.DataFrame({"direction": np.round(np.degrees(np.arctan2(f[:, 1], f[:, 0]))) % 360,
                        "impulse": np.round(np.hypot(f[:, 0], f[:, 1]) * PUSH_DURATION), "survived": df.survived})  # N s; the forces are rounded to 0.1 N
    return out.groupby(["direction", "impulse"], as_index=False).agg(rate=("survived", "mean"), n=("survived", "size"))


def jointpd_table(df: pd.DataFrame) -> pd.DataFrame:
    """The standing joint-PD baseline (jointpd_push: one phase) in the map's terms."""
    out = pd.DataFrame({"direction": df["scenario.push_direction"] % 360,
                        "impulse": df["scenario.push_force"] * PUSH_DURATION, "survived": df.survived})
    return out.groupby(["direction", "impulse"], as_index=False).agg(rate=("survived", "mean"), n=("survived", "size"))


def thresholds(table: pd.DataFrame) -> pd.DataFrame:
    """J_50 (N s) and how it was found, per direction of a map table."""
    rows = []
    for d, g in table.groupby("direction"):
        j, how = half_survival_impulse(g.impulse.to_numpy(), g.rate.to_numpy())
        rows.append({"direction": d, "J50": j, "how": how})
    return pd.DataFrame(rows)


def _j50_text(j: float, how: str) -> str:
    """J_50 as the table shows it (N s): a value, or a bound when the grid does not straddle 50 %."""
    if how.startswith("below"):
        return f"< {j:g} (below the grid)"
    if how.startswith("not reached"):
        return f">= {j:g} (not reached)"
    return f"{j:.1f}"


def _printed_falls_at() -> float | None:
    """t_end (s) of the stored printed-SWC reference run (Fig. 11 as printed, unpushed until 4 s), or None."""
    if PRINTED_REFERENCE.is_file():
        return float(json.loads(PRINTED_REFERENCE.read_text())["t_end"])
    return None


def _figure_map(curves: dict[str, pd.DataFrame], out: Path) -> Path:
    """Polar plot of J_50 per direction for each controller (a lower bound drawn hollow); not drawn again from the
    same curves (``repro.rendered.cached_figure``)."""
    from repro.rendered import cached_figure

    return cached_figure(out, {k: v.to_csv() for k, v in curves.items()}, lambda o: _draw_map(curves, o))


def _draw_map(curves: dict[str, pd.DataFrame], out: Path) -> Path:
    from repro.plots.common import new_figure, save_png

    fig = new_figure(4.2, 3.6)
    ax = fig.add_subplot(1, 1, 1, projection="polar")
    for (label, th), marker in zip(curves.items(), "os^"):
        a = np.radians(np.append(th.direction.to_numpy(float), th.direction.iloc[0]))
        j = np.append(th.J50.to_numpy(float), th.J50.iloc[0])
        line, = ax.plot(a, j, marker=marker, ms=4, lw=1.0, label=label)
        bound = th.how.str.startswith("not reached").to_numpy()
        ax.plot(np.radians(th.direction[bound].to_numpy(float)), th.J50[bound], marker, ms=7, mfc="none",
                color=line.get_color())
    ax.set_theta_zero_location("N")  # 0 deg (a push towards +x, from behind) at the top
    ax.set_rlabel_position(200)
    ax.set_title("impulse survived at 50 % [N s] vs push direction\n(0 deg: towards +x; 90 deg: towards +y)", fontsize=8)
    ax.legend(loc="lower center", bbox_to_anchor=(0.5, -0.32), fontsize=7, ncol=1)
    return save_png(fig, out)


def _figure_line(x, ys: dict[str, np.ndarray], xlabel: str, ylabel: str, out: Path, ref=None,
                 fell: dict[str, np.ndarray] | None = None) -> Path:
    """One line per ``ys`` entry against ``x``; ``fell`` marks the runs that fell (a cross over the point); not drawn
    again from the same numbers (``repro.rendered.cached_figure``)."""
    from repro.rendered import cached_figure

    inputs = {"x": np.asarray(x, dtype=float).tolist(), "ys": {k: np.asarray(v, dtype=float).tolist() for k, v in ys.items()},
              "labels": [xlabel, ylabel], "ref": ref is not None,
              "fell": None if fell is None else {k: np.asarray(v).tolist() for k, v in fell.items()}}
    return cached_figure(out, inputs, lambda o: _draw_line(x, ys, xlabel, ylabel, o, ref, fell))


def _draw_line(x, ys: dict[str, np.ndarray], xlabel: str, ylabel: str, out: Path, ref=None,
               fell: dict[str, np.ndarray] | None = None) -> Path:
    from repro.plots.common import new_figure, save_png

    many = len(ys) > 2  # the legend goes to the right of the axes, off the data
    fig = new_figure(5.2 if many else 3.5, 2.3)
    ax = fig.add_axes((0.12, 0.19, 0.52, 0.76)) if many else fig.add_subplot(1, 1, 1)
    for (label, y), marker in zip(ys.items(), "os^Dv<>p"):
        ax.plot(x, y, marker=marker, ms=4, lw=0.8, label=label)
        if fell is not None and fell[label].any():
            ax.plot(np.asarray(x)[fell[label]], y[fell[label]], "x", color="black", ms=6,
                    label="fell (speed of its last 2 s)" if label == next(iter(ys)) else None)
    if ref is not None:
        ax.plot(x, x, color="0.5", lw=0.6, ls="--", label="reference")
        ax.fill_between(x, x - WALK_SPEED_TOL, x + WALK_SPEED_TOL, color="0.85", lw=0, label=f"+-{WALK_SPEED_TOL:g} m/s")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if many:
        ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)
    else:
        ax.legend(fontsize=6)
    return save_png(fig, out)


def speed_map_lines(df: pd.DataFrame) -> list[str]:
    """The REPORT lines of ``push_phase_speed_map_stepping`` (a measurement, no ship rule): Fig. 12's push at every
    speed reference x push instant, one row per speed (P: the speed rule passed, s: survived but off the speed, f:
    fell; the rule of ``speed_reference``), each speed's passes with their Wilson interval."""
    d = df.copy()
    d["pass"] = speed_pass(d)
    starts, speeds = np.sort(d[START_KEY].unique()), np.sort(d[SPEED_KEY].unique())
    lines = ["### Fig. 12: the push at every speed and instant (push_phase_speed_map_stepping)", "",
             f"A measurement, not a ship rule: `speed_walking_stepping` pushed -1500 N for 0.1 s at each of {len(speeds)} "
             f"speed references x {len(starts)} instants, each cell judged as speed_reference's (walks to 12 s within "
             f"{WALK_SPEED_TOL:g} m/s of the reference over the last {WALK_SPEED_WINDOW:g} s). **Passed "
             f"{int(d['pass'].sum())} of {len(d)}** ({int((d.status == 'ok').sum())} survived). P: passed, s: survived "
             "off the speed, f: fell.", "",
             "| reference [m/s] | " + " | ".join(f"{t:.2f} s" for t in starts) + " | passed |",
             "|---|" + "---|" * (len(starts) + 1)]
    for v in speeds:
        row = d[d[SPEED_KEY] == v]
        cells = []
        for t in starts:
            r = row[row[START_KEY] == t]
            cells.append("" if not len(r) else "P" if r["pass"].iloc[0] else "s" if r.status.iloc[0] == "ok" else "f")
        lines.append(f"| {v:g} | " + " | ".join(cells) + f" | {_count(int(row['pass'].sum()), len(row))} |")
    return lines + ["", INTERVAL_NOTE, ""]


def _link(path: Path, report_dir: Path) -> str:
    path, report_dir = Path(path).resolve(), Path(report_dir).resolve()
    return str(path.relative_to(report_dir)) if path.is_relative_to(report_dir) else str(path)


def evaluation_section(report_dir: Path, data_dir: Path | None = None, figures_dir: Path | None = None) -> list[str]:
    """The REPORT section "Walking evaluation": each study's pass rule, its table or counts, its figure."""
    data_dir, figures_dir = data_dir or DATA, figures_dir or FIGURES
    lines = ["## Walking evaluation (issue 20)", "",
             "Studies that judge the walking over many push instants rather than one (`make evaluation` reruns them, "
             "results `data/studies/<name>.csv`, rules in docs/evaluation.md). The pass rules were fixed before the runs. "
             "They were run on the shipped walking configs, SWC (`push_walking`, `speed_walking`) and the stepping layer "
             "(`push_walking_stepping`, `speed_walking_stepping`), compiled loop, torque limits as each config sets them.", ""]
    printed = _printed_falls_at()
    off = _gaits(data_dir, "push_offsets", "push_offsets_stepping")
    if off:
        schedule = [(q["start"], q["duration"]) for q in _schedule()]
        off = {g: d.assign(pushes=pushes_survived(d, schedule)) for g, d in off.items()}
        lines += ["### Fig. 11: the five-push schedule at 16 offsets (push_offsets, push_offsets_stepping)", "",
                  f"**Survived: {_counts({g: (int(d.survived.sum()), len(d)) for g, d in off.items()})}** (target >= "
                  f"{OFFSETS_TARGET}/16; a schedule is survived when the run walks to the end, 19 s). SWC is "
                  "`push_walking` (eq. 22 with the shipped departures), the stepping layer `push_walking_stepping`"
                  + (f"; the printed SWC (`push_walking_printed`) falls at {printed:g} s, before the first push, at "
                     "every offset" if printed is not None else "") + ".", "",
                  "| offset [s] | " + " | ".join(f"{g}: status, t_end [s], pushes survived" for g in off) + " |",
                  "|---|" + "---|" * len(off)]
        rows, path = _ends_table(off, OFFSET_KEY, ".3f", lambda r: f"{r.status}, {r.t_end:g}, {r.pushes}",
                                 "schedule offset [s]", "run ends [s] (19: survived)", figures_dir / "push_offsets.png")
        lines += rows
        lines += ["", f"A push counts as survived when the run goes on at least {SURVIVED_AFTER:g} s past its end. "
                  + INTERVAL_NOTE, "", f"![push_offsets]({_link(path, report_dir)})", ""]
    ph = _gaits(data_dir, "push_phase_speed_walking", "push_phase_speed_walking_stepping")
    if ph:
        lines += ["### Fig. 12: the -1500 N push at 8 instants 40 ms apart (push_phase_speed_walking, "
                  "push_phase_speed_walking_stepping)", "",
                  f"**Survived: {_counts({g: (int(d.survived.sum()), len(d)) for g, d in ph.items()})}** (target >= "
                  f"{INSTANTS_TARGET}/8; survived = walks to 12 s). SWC is `speed_walking`, the stepping layer "
                  "`speed_walking_stepping`.", "",
                  "| push start [s] | " + " | ".join(f"{g}: status, t_end [s], mean forward speed, last 2 s [m/s]"
                                                    for g in ph) + " |", "|---|" + "---|" * len(ph)]
        rows, path = _ends_table(ph, START_KEY, ".2f", lambda r: f"{r.status}, {r.t_end:g}, {r[SPEED_COLUMN]:.3f}",
                                 "push start [s]", "run ends [s] (12: survived)", figures_dir / "push_phase_speed_walking.png")
        lines += rows
        lines += ["", INTERVAL_NOTE, "", f"![push_phase_speed_walking]({_link(path, report_dir)})", ""]
    sp = _gaits(data_dir, "speed_reference", "speed_reference_stepping")
    if sp:
        for g, d in sp.items():
            d = sp[g] = d.copy()
            d["pass"] = speed_pass(d)
        counts = {f"{g} {'unpushed' if pushed == 0 else 'after the push'}":
                  (int(d[d[PUSH_KEY] == pushed]["pass"].sum()), int((d[PUSH_KEY] == pushed).sum()))
                  for g, d in sp.items() for pushed in (0.0, -1500.0)}
        lines += ["### Fig. 12: speed reference 0.4-1.5 m/s (speed_reference, speed_reference_stepping)", "",
                  f"Pass: walks to 12 s and the mean forward CoM speed over the last {WALK_SPEED_WINDOW:g} s is within "
                  f"{WALK_SPEED_TOL:g} m/s of the reference. **Passed: {_counts(counts)}.** SWC is `speed_walking`, the "
                  "stepping layer `speed_walking_stepping`, each with `--set scenario.speed=...`.", "",
                  "| reference [m/s] | " + " | ".join(f"{g}, {w}: speed [m/s], status" for g in sp
                                                      for w in ("unpushed", "after the push")) + " |",
                  "|---|" + "---|" * (2 * len(sp))]
        ys, fell = {}, {}
        for g, d in sp.items():
            for push, h in d.groupby(PUSH_KEY):
                label = f"{g}, {'unpushed' if push == 0 else f'push {push:g} N'}"
                h = h.sort_values(SPEED_KEY)
                ys[label], fell[label] = h[SPEED_COLUMN].to_numpy(float), (h.status != "ok").to_numpy()
        x = np.sort(np.unique(np.concatenate([d[SPEED_KEY].unique() for d in sp.values()])))
        for v in x:
            cells = []
            for g, d in sp.items():
                for push in (0.0, -1500.0):
                    r = d[(d[SPEED_KEY] == v) & (d[PUSH_KEY] == push)]
                    if len(r):
                        r = r.iloc[0]
                        cells.append(f"{r[SPEED_COLUMN]:.3f}, {r.status}{'' if r.status == 'ok' else f' at {r.t_end:g} s'}"
                                     f"{' (pass)' if r['pass'] else ''}")
                    else:
                        cells.append("")
            lines.append(f"| {v:g} | " + " | ".join(cells) + " |")
        path = _figure_line(x, ys, "speed reference [m/s]", "mean speed, last 2 s [m/s]", figures_dir / "speed_reference.png",
                            ref=True, fell=fell)
        lines += ["", INTERVAL_NOTE, "", f"![speed_reference]({_link(path, report_dir)})", ""]
    sm = _read("push_phase_speed_map_stepping", data_dir)
    if sm is not None:
        lines += speed_map_lines(sm)
    mp = _read("push_map_walking", data_dir)
    if mp is not None:
        walk = thresholds(push_map_table(mp))
        curves = {"SWC with the shipped departures (push_walking)": walk}
        ms = _read("push_map_walking_stepping", data_dir)
        stepping = thresholds(push_map_table(ms)) if ms is not None else None
        if stepping is not None:
            curves["stepping layer (push_walking_stepping)"] = stepping
        pd_df = _read("jointpd_push", data_dir)
        base = thresholds(jointpd_table(pd_df)) if pd_df is not None else None
        if base is not None:
            curves["joint PD, standing (jointpd_push)"] = base
        lines += ["### Push-recovery map (push_map_walking)", "",
                  f"One 0.1 s push on the base after 2 s of walking (direction 0 deg: towards +x, a push from behind; "
                  f"90 deg: towards +y); 8 directions x 6 impulses (25-150 N s) x 8 phases over "
                  f"one stride: {len(mp)} runs, {int(mp.survived.sum())} survived. J_50, the 50 %-survival impulse of a "
                  "direction, is interpolated linearly between the impulses whose survival rates over the 8 phases "
                  "straddle 50 %. The standing joint-PD baseline comes from `jointpd_push` (one phase, 5-60 N s, unlimited "
                  "torques). "
                  + (f"The printed SWC (`push_walking_printed`) falls at {printed:g} s unpushed, before any push of the map "
                     "(the earliest is at 2.0 s), so its J_50 is 0 in every direction." if printed is not None else "")
                  + (f" The stepping layer's map (`push_map_walking_stepping`, push_walking_stepping on the same grid and "
                     f"rule): {len(ms)} runs, {int(ms.survived.sum())} survived." if stepping is not None else ""), "",
                  "| direction [deg] | J_50 walking, SWC [N s] | J_50 walking, stepping layer [N s] | J_50 joint PD, standing [N s] |",
                  "|---|---|---|---|"]

        def at(table, d) -> str:
            row = table[table.direction == d] if table is not None else None
            return _j50_text(row.J50.iloc[0], row.how.iloc[0]) if row is not None and len(row) else ""
        for _, r in walk.iterrows():
            lines.append(f"| {r.direction:g} | {_j50_text(r.J50, r.how)} | {at(stepping, r.direction)} | "
                         f"{at(base, r.direction)} |")
        path = _figure_map(curves, figures_dir / "push_map_walking.png")
        lines += ["", f"![push_map_walking]({_link(path, report_dir)})", ""]
    lines += feasibility_lines(data_dir, report_dir, figures_dir)
    if len(lines) == 3:
        lines += ["No committed results.", ""]
    return lines


def feasibility_lines(data_dir: Path, report_dir: Path, figures_dir: Path) -> list[str]:
    """The REPORT subsection on what the schedule asks of model I (``repro.feasibility``'s committed tables)."""
    from repro.feasibility import core as fz

    lipm, swing = _read("feasibility_lipm", data_dir), _read("feasibility_swing", data_dir)
    if lipm is None or swing is None:
        return []
    lines = ["### What Fig. 11's schedule asks of model I (repro.feasibility)", "",
             "Computed from the model and the schedule, not from a run of the controller (`python -m repro.feasibility`, "
             "docs/walking.md, \"What the schedule asks of model I\"). **The point-mass bound:** a LIPM at the CoM height "
             "of push_walking_stepping, point feet, instant exchanges every T, neutral placement (whatever speed a push "
             "gives persists), the five pushes shifted over 16 offsets of one stride; survived = no placement farther "
             "than the reach from the stance foot.", "",
             "| step time T [s] | reach [m] | schedules survived | longest step [m] | longest swing D [m] |",
             "|---|---|---|---|---|"]
    for _, r in lipm.iterrows():
        lines.append(f"| {r.step_time_s:g} | {r.max_step_m:g} | {int(r.survived)}/{int(r.offsets)} | "
                     f"{r.longest_step_m:.2f} | {r.longest_swing_m:.2f} |")
    full = lipm[lipm.survived == lipm.offsets]
    lines += ["", "**The swing leg's budget:** model I's bodies, the swing sole rest to rest over D in T (quintic), both "
              "soles flat, the CoM or the pelvis held on its line; the centre-of-pressure shift the swing asks "
              "from where the CoM's steady path puts it (its centroidal momentum over the weight, and with the pelvis held "
              "the CoM's own deviation), beside the sole's room of "
              f"{fz.SOLE_HALF:g} m either way from its centre. '-': a sole out of reach.", "",
              "| T [s] | D [m] | speed [m/s] | CoP shift, CoM held [m] | CoP shift, pelvis held [m] | horizontal force / "
              "weight, pelvis held | HAT pitch to cancel it [rad] |", "|---|---|---|---|---|---|---|"]
    com, pel = (swing[swing.hold == h].set_index(["step_time_s", "distance_m"]) for h in ("com", "pelvis"))

    def span(r):
        return "-" if pd.isna(r.cop_forward_m) else f"{max(r.cop_forward_m, r.cop_backward_m):.3f}"

    for (T, D), p in pel.iterrows():
        c = com.loc[(T, D)]
        lines.append(f"| {T:g} | {D:g} | {p.speed_m_s:.2f} | {span(c)} | {span(p)} | "
                     f"{'-' if pd.isna(p.horizontal_per_weight) else f'{p.horizontal_per_weight:.2f}'} | "
                     f"{'-' if pd.isna(p.hat_pitch_rad) else f'{p.hat_pitch_rad:.2f}'} |")
    if len(full):
        # the least the schedule asks: the bound's fully surviving rows, each at the longest swing it used
        asks = []
        for _, r in full.iterrows():
            g = pel.loc[r.step_time_s]
            g = g[g.cop_forward_m.notna()]
            dp = np.interp(r.longest_swing_m, g.index.to_numpy(float),
                           np.maximum(g.cop_forward_m, g.cop_backward_m).to_numpy(float), right=np.nan)
            if np.isfinite(dp):
                asks.append((r.step_time_s, r.max_step_m, r.longest_swing_m, float(dp)))
        if asks:
            T, L, D, dp = min(asks, key=lambda a: a[3])
            lines += ["", f"Of the bound's rows that survive all 16 offsets, the least demanding swing is at T = {T:g} s "
                      f"(reach {L:g} m): swings up to {D:.2f} m, which, with the CoM on its straight line, ask a CoP shift "
                      f"of {dp:.2f} m with the pelvis held (the less demanding hold; linear between the grid's distances), "
                      f"{dp / fz.SOLE_HALF:.1f} times the sole's room."]
    speed = _read("feasibility_speed", data_dir)
    if speed is not None:
        lines += ["", "**Steady walking at Fig. 12's speeds:** the same budget for the steady gait at each speed (D = 2 v T), "
                  f"the step time of {', '.join(f'{t:g}' for t in fz.SPEED_STEP_TIMES)} s that asks the least.", "",
                  "| speed [m/s] | least CoP shift, pelvis held [m] (at T [s]) | least CoP shift, CoM held [m] (at T [s]) "
                  "| fits the sole, pelvis held |", "|---|---|---|---|"]
        for _, r in speed.iterrows():
            com_cell = "- (out of reach)" if pd.isna(r.cop_com_m) else f"{r.cop_com_m:.3f} ({r.step_time_com_s:g})"
            lines.append(f"| {r.speed_m_s:g} | {r.cop_pelvis_m:.3f} ({r.step_time_pelvis_s:g}) | {com_cell} | "
                         f"{'yes' if r.fits_pelvis_held else 'no'} |")
        fits = speed[speed.fits_pelvis_held.astype(bool)]
        if len(fits):
            lines += ["", f"The fastest steady speed whose swing fits the sole with the pelvis held: "
                      f"{fits.speed_m_s.max():g} m/s (with the CoM held: "
                      f"{speed[speed.cop_com_m <= fz.SOLE_HALF].speed_m_s.max():g} m/s)."]
    steps = _read("feasibility_steps", data_dir)
    if steps is not None:
        lines += ["", "**Over all planar motions** (`repro.feasibility.nlp`): the two holds fix how the rest of the body "
                  "moves; a trajectory optimisation (CasADi, IPOPT) lets every sagittal coordinate move instead. One step "
                  "of a steady periodic gait on 40 knots, both soles flat, the stance sole fixed, the pelvis upright, the "
                  "swing sole leaving and landing at rest, Lagrange's equations of the URDF's bodies (checked against "
                  "DART's inverse dynamics), friction at most the configs' mu = 1, the normal force 0.05-3 weights, the "
                  "centre of pressure anywhere on the 0.15 m sole; it minimises the largest joint torque over its URDF "
                  "effort. 'found' = IPOPT converged to a step within the sole and the efforts (a found step exists in "
                  "the model; one not found would be evidence, not proof).", "",
                  "| D [m] | T [s] | speed [m/s] | found | largest torque / effort | largest F_x / F_z | least F_z / weight "
                  "| HAT pitch excursion [rad] |", "|---|---|---|---|---|---|---|---|"]
        for _, r in steps.drop_duplicates(["distance_m", "step_time_s"]).iterrows():
            lines.append(f"| {r.distance_m:g} | {r.step_time_s:g} | {r.speed_m_s:.2f} | "
                         f"{'yes' if bool(r.exists) else 'no'} | {r.torque_ratio:.2f} | {r.friction:.2f} | "
                         f"{r.normal_min:.2f} | {r.hat_pitch_rad:.2f} |")
        found = steps[steps.exists.astype(bool)]
        lines += ["", f"Found: {len(found.drop_duplicates(['distance_m', 'step_time_s']))} of "
                  f"{len(steps.drop_duplicates(['distance_m', 'step_time_s']))} steps, the point-mass bound's longest "
                  "swings included. So model I's flat feet do not forbid steady steps of the lengths and times that "
                  "Fig. 11's pushes (by the point-mass bound) and Fig. 12's speeds need, if the CoM's path is planned "
                  "with the swing; a CoM on the LIPM's straight path, as above, leaves the swing's momentum to the sole. "
                  "A push's transient is not a steady step: below."]
    rec = _read("feasibility_recovery", data_dir)
    if rec is not None:
        lines += ["", "**A push and what follows** (`solve_push_recovery`): the same model over 6 steps of 0.25 s; until "
                  "the push the knots are the steady gait's (no anticipation), then every foothold is free within 0.7 m "
                  "of the stance sole, the CoM stays above 90 % of the steady gait's mean height (a walk, not a crouch), "
                  "the torques within the efforts, and the last step must be a steady one (the gait ends at a steady "
                  "speed, whatever it is). 0.1 s on the pelvis.", "",
                  "| push [N] | start [s] | walking before [m/s] | found | largest torque / effort | speed after [m/s] "
                  "| longest step [m] | lowest CoM [m] | HAT pitch excursion [rad] | largest F_x / F_z |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        for _, r in rec.iterrows():
            lines.append(f"| {r.push_n:g} | {r.push_start_s:g} | {r.speed_before_m_s:g} | "
                         f"{'yes' if bool(r.exists) else 'no'} | {r.torque_ratio:.2f} | {r.final_speed_m_s:.2f} | "
                         f"{r.longest_step_m:.2f} | {r.lowest_com_m:.2f} | {r.hat_pitch_rad:.2f} | {r.friction:.2f} |")
        lines += ["", f"Found: {int(rec.exists.astype(bool).sum())} of {len(rec)}. The lateral pushes (3-5) need the "
                  "lateral plane, which this model leaves out."]
    path = fz.figure(swing, lipm, figures_dir / "feasibility.png")
    lines += ["", f"![feasibility]({_link(path, report_dir)})", ""]
    return lines
