"""A search's tally: per candidate, how many of its cells pass the evaluation's rules (``repro tally``).

Each search in ``configs/studies/`` writes its ship rule in its header before its runs, and most rules start from one
count per candidate: the cells that pass. This module recounts it from the committed results
(``data/studies/<name>.csv``) with the evaluation's own rules (``repro.evaluation``), so that anyone can check a
search's choice, or tally a search of their own, without writing the count again:

- a schedule study (swept ``scenario.pushes.*.start+``, Fig. 11): a cell passes when it walks to the end; its pushes
  survived are counted as ``push_offsets``'s are (``repro.evaluation.pushes_survived``), each push of the study's
  base config shifted by the cell's offset;
- a speed study (swept ``scenario.speed``, Fig. 12): ``speed_reference``'s rule, the run walks to its end within
  ``WALK_SPEED_TOL`` of the reference over the last ``WALK_SPEED_WINDOW``;
- any other study (push instants at the base config's speed): the run walks to its end.

The candidates are the values of the swept keys that are not a cell's (``CELL_KEYS``: the speed, the push's start
and force, the schedule's offset). Tie-breaks (fewer fields changed, a flatter sole ...) are the rule's own and stay
with the reader. ``--against NAME`` adds the paired count against one candidate, cell by cell, with the sign test
that the later Fig. 11 rules use (``paired``).
"""
from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from repro.evaluation import DATA, OFFSET_KEY, PUSH_KEY, SPEED_KEY, START_KEY, pushes_survived, speed_pass

CELL_KEYS = (SPEED_KEY, PUSH_KEY, START_KEY, OFFSET_KEY)  # the keys that make a search's cells, not its candidates
STUDIES = Path(__file__).resolve().parent.parent / "configs" / "studies"


def schedule_of(name: str) -> list[tuple[float, float]]:
    """(start, duration) in s of each push of the study ``name``'s base config (configs/studies/NAME.yaml)."""
    from repro.config import load_config
    from repro.studies import load_study

    study = load_study(STUDIES / f"{name}.yaml")
    cfg = load_config(study.base)
    return [(p.start, p.duration) for p in cfg.scenario.pushes]


def cell_passes(d: pd.DataFrame, schedule: list[tuple[float, float]] | None = None) -> pd.DataFrame:
    """``d`` (a study's results) with ``passed`` (bool) per cell and, for a schedule study, ``pushes`` (the pushes of
    ``schedule`` survived, each shifted by the cell's offset)."""
    d = d.copy()
    if OFFSET_KEY in d:
        if schedule is None:
            raise ValueError(f"a schedule study ({OFFSET_KEY} swept) needs its base config's pushes")
        d["passed"] = d.status == "ok"
        d["pushes"] = pushes_survived(d, schedule)
    elif SPEED_KEY in d:
        d["passed"] = speed_pass(d)
    else:
        d["passed"] = d.status == "ok"
    return d


def candidate_keys(d: pd.DataFrame) -> list[str]:
    """The swept keys of a results table that name its candidates: the parameter columns before ``cell_id``, less
    ``CELL_KEYS``."""
    params = list(d.columns[:list(d.columns).index("cell_id")])
    return [k for k in params if k not in CELL_KEYS]


def tally(tables: dict[str, pd.DataFrame],
          schedules: dict[str, list[tuple[float, float]]] | None = None) -> pd.DataFrame:
    """Per candidate (the rows, indexed by its values), each study's passes and cells and, summed over the studies, the
    passes (``total``); a schedule study adds its pushes survived. The studies must sweep the same candidate keys."""
    schedules = schedules or {}
    keys = None
    parts = []
    for name, d in tables.items():
        k = candidate_keys(d)
        if keys is None:
            keys = k
        elif k != keys:
            raise ValueError(f"{name}: sweeps {k or 'no candidate keys'}, the others {keys or 'none'}")
        d = cell_passes(d, schedules.get(name))
        g = d.groupby(keys, sort=False) if keys else d.assign(candidate="all cells").groupby("candidate")
        part = pd.DataFrame({f"{name} passed": g.passed.sum().astype(int), f"{name} cells": g.passed.size()})
        if "pushes" in d:
            part[f"{name} pushes"] = g.pushes.sum().astype(int)
        parts.append(part)
    out = pd.concat(parts, axis=1)
    out["total"] = out[[c for c in out.columns if c.endswith(" passed")]].sum(axis=1).astype(int)
    return out


def sign_test(wins: int, losses: int) -> float:
    """The one-sided exact sign test: P(X >= wins) for X ~ Binomial(wins + losses, 1/2), the chance that a candidate no
    better than its reference wins at least this many of the cells where the two differ (1 when they never differ)."""
    n = wins + losses
    return sum(math.comb(n, k) for k in range(wins, n + 1)) / 2 ** n


def paired(tables: dict[str, pd.DataFrame], against: str,
           schedules: dict[str, list[tuple[float, float]]] | None = None) -> pd.DataFrame:
    """Per candidate, cell by cell against the candidate ``against`` (the same cell keys of the same study), summed over
    the studies: ``wins`` (it passes where ``against`` does not), ``losses`` (the reverse) and ``p``, the one-sided
    exact sign test of the wins (``sign_test``): the check the rules of rescreen_schedule_search and the searches after
    it fix before their runs. The studies must sweep one candidate key; ``against`` is one of its values as printed."""
    schedules = schedules or {}
    wins: dict = {}
    losses: dict = {}
    for name, d in tables.items():
        keys = candidate_keys(d)
        if len(keys) != 1:
            raise ValueError(f"{name}: a paired tally needs one candidate key, the study sweeps {keys or 'none'}")
        d = cell_passes(d, schedules.get(name))
        cand = d[keys[0]].astype(str)
        if against not in set(cand):
            raise ValueError(f"{name}: no candidate {against!r} (candidates: {', '.join(dict.fromkeys(cand))})")
        cells = [k for k in CELL_KEYS if k in d]
        if not cells:  # the cell ids are config hashes, which differ between candidates: nothing to match cells by
            raise ValueError(f"{name}: a paired tally needs a cell key ({', '.join(CELL_KEYS)}), the study sweeps none")
        ref = d[cand == against].set_index(cells).passed
        for c in dict.fromkeys(cand):
            g = d[cand == c].set_index(cells).passed
            r = ref.reindex(g.index)
            if r.isna().any():
                raise ValueError(f"{name}: candidate {c!r} has cells that {against!r} has not")
            r = r.astype(bool)
            wins[c] = wins.get(c, 0) + int((g & ~r).sum())
            losses[c] = losses.get(c, 0) + int((~g & r).sum())
    out = pd.DataFrame({"wins": wins, "losses": losses})
    out["p"] = [sign_test(w, l) for w, l in zip(out.wins, out.losses)]
    out.index.name = "candidate"
    return out


def paired_lines(table: pd.DataFrame, against: str) -> list[str]:
    """``paired``'s table as Markdown."""
    rows = [f"| candidate | passes where {against} fails | fails where {against} passes | p (one-sided sign test) |",
            "|---|---|---|---|"]
    for c, r in table.iterrows():
        rows.append(f"| {c} | {int(r.wins)} | {int(r.losses)} | {r.p:.4g} |")
    return rows


def read_study(name_or_path: str) -> tuple[str, pd.DataFrame]:
    """(name, results) of ``data/studies/NAME.csv``, or of a results.csv (or a sweep folder holding one) given as a
    path."""
    p = Path(name_or_path)
    if p.is_dir():
        p = p / "results.csv"
    if p.suffix == ".csv" and p.is_file():
        name = p.parent.name if p.name == "results.csv" else p.stem
        return name, pd.read_csv(p)
    q = DATA / f"{name_or_path}.csv"
    if q.is_file():
        return name_or_path, pd.read_csv(q)
    raise FileNotFoundError(f"{name_or_path}: no such study results (data/studies/{name_or_path}.csv) or results.csv")


def lines(table: pd.DataFrame) -> list[str]:
    """The tally as a Markdown table, the candidates in their order in the results."""
    head = [*(table.index.names if table.index.names != [None] else ["candidate"]), *table.columns]
    rows = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for idx, r in table.iterrows():
        idx = idx if isinstance(idx, tuple) else (idx,)
        rows.append("| " + " | ".join([*(str(v) for v in idx), *(str(int(v)) for v in r)]) + " |")
    return rows
