"""REPORT.md: for each paper figure, the paper's claim, the numbers measured on the trace, a verdict.

Every number comes from a trace through ``repro.metrics`` (none is typed in). Verdicts follow
the spirit of ReScience's [Re] label: reproduced, partly reproduced, not reproduced (and "not
assessed" for a scenario without a metrics function). Each section embeds its figures and says
whether the run still matches its stored reference (``repro.regress``).
"""
from __future__ import annotations

import os
from pathlib import Path

from repro.metrics import Assessment, assess
from repro.regress import ReferenceMissing, compare_run
from repro.traces import _atomic_write, read_meta, read_trace

IMAGE_SUFFIXES = (".png", ".svg", ".jpg", ".gif")


def _rel(path: Path, start: Path) -> str:
    return Path(os.path.relpath(Path(path).resolve(), Path(start).resolve())).as_posix()


def _cell(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def _met(passed: bool | None) -> str:
    return {True: "yes", False: "**no**", None: ""}[passed]


def section(job, figures: list[Path], report_dir: Path, reference_dir: Path | None) -> tuple[list[str], Assessment | None, str]:
    """Markdown lines of one config's section, its assessment and its one-line regression summary."""
    lines = [f"## {job.name}", ""]
    trace_path, meta_path = job.run_dir / "trace.csv", job.run_dir / "meta.json"
    if job.status == "error" or not trace_path.is_file() or not meta_path.is_file():
        lines += [f"No trace: {job.error or 'the run wrote no trace'}. Verdict: **not reproduced** (not run).", ""]
        return lines, None, "no run"
    trace, meta = read_trace(trace_path), read_meta(meta_path)
    a = assess(trace, meta)
    desc = meta["config"].get("description", "")
    how = "reused from the cache" if job.cached else "run now"
    claim = a.claim or f"(not written: no metrics function for scenario type `{a.scenario}` in `repro.metrics.METRICS`)"
    lines += [f"*{_cell(desc)}*", "",
              f"**Paper's claim.** {claim}", "",
              f"**Run.** `{_rel(job.config_path, report_dir)}`, {meta['config']['duration']:g} s asked, "
              f"status `{meta['status']}` at t = {meta['t_end']:g} s"
              + (f" ({meta['fall_reason']})" if meta.get("fall_reason") else "")
              + f"; trace `{_rel(trace_path, report_dir)}` ({how}, cache key `{(job.key or '-')[:12]}`, commit "
              f"`{(meta.get('git_commit') or '?')[:10]}`).", ""]
    lines += ["| measured | value | criterion | met | note |", "|---|---|---|---|---|"]
    lines += [f"| {_cell(m.name)} | {_cell(m.value_text())} | {_cell(m.criterion)} | {_met(m.passed)} | {_cell(m.note)} |"
              for m in a.metrics]
    lines.append("")
    lines += [f"**Verdict: {a.verdict}.**", ""]
    try:
        cmp = compare_run(job.name, job.run_dir, reference_dir)
        reg = "matches" if cmp.ok else "**differs from**"
        w = cmp.worst if cmp.ok else (cmp.failures[0] if cmp.failures else None)
        unit = "" if w is None or w.tolerance.unit == "1" else f" {w.tolerance.unit}"
        if w is None or (cmp.ok and w.deviation == 0):
            detail = " (identical)" if w is not None else ""
        else:
            detail = f" (worst column `{w.column}`: {w.deviation:.3g}{unit} of {w.tolerance.tolerance:g}{unit} at t = {w.t:.2f} s)"
        problems = f"; {cmp.problems[0]}" if cmp.problems else ""
        lines += [f"**Regression.** The trace {reg} its stored reference `{cmp.reference}`{detail}{problems}.", ""]
        summary = "matches" if cmp.ok else "differs"
    except ReferenceMissing:
        lines += [f"**Regression.** No stored reference yet (`repro regress {job.name} --update` makes one).", ""]
        summary = "no reference"
    shown = [p for p in figures if p.suffix.lower() in IMAGE_SUFFIXES]
    others = [p for p in figures if p not in shown]
    for p in shown:
        lines += [f"![{p.stem}]({_rel(p, report_dir)})", ""]
    if others:
        lines += ["Other figure files: " + ", ".join(f"[{p.name}]({_rel(p, report_dir)})" for p in others), ""]
    if not figures:
        lines += ["(no figure: this config has no plot function in `repro.plots.FIGURES`)", ""]
    return lines, a, summary


def render(jobs, figures: dict[str, list[Path]], report_dir: Path, reference_dir: Path | None = None) -> str:
    """The whole report as Markdown."""
    body, rows = [], []
    for job in jobs:
        lines, a, reg = section(job, figures.get(job.name, []), report_dir, reference_dir)
        body += lines
        if a is None:
            rows.append(f"| [{job.name}](#{job.name}) | | not reproduced (not run) | | {reg} |")
        else:
            checks = a.criteria
            met = f"{sum(bool(m.passed) for m in checks)} / {len(checks)}" if a.assessed else ""
            fig = job.name
            rows.append(f"| [{job.name}](#{fig}) | {_cell(_figure_of(job))} | {a.verdict} | {met} | {reg} |")
    head = [
        "# Reproduction report: Hyon & Cheng (2006) on DART", "",
        "Written by `make reproduce-all` (`repro reproduce-all`) from the traces of `runs/`; every number "
        "is computed from a trace by `repro/metrics.py`, none is typed in. The paper states no numbers, so "
        "each criterion is the project's acceptance threshold for that figure. Verdicts in the spirit of "
        "ReScience's [Re] label: *reproduced* (every criterion met), *partly reproduced*, *not reproduced* "
        "(the run did not complete, or no criterion met).", "",
        "| config | paper figure | verdict | criteria met | vs stored reference |", "|---|---|---|---|---|",
        *rows, "",
    ]
    return "\n".join(head + body).rstrip() + "\n"


def _figure_of(job) -> str:
    """The paper figure: the config description's "Fig. N:" prefix, else the scenario's ``figure``."""
    from repro.scenarios import SCENARIOS

    try:
        cfg = read_meta(job.run_dir / "meta.json")["config"]
    except (OSError, KeyError, ValueError):
        return ""
    head = cfg.get("description", "").split(":", 1)[0].strip()
    if head.startswith("Fig"):
        return head
    kind = cfg["scenario"]["type"]
    return getattr(SCENARIOS.get(kind), "figure", "") or kind


def write_report(jobs, figures: dict[str, list[Path]], path: Path, reference_dir: Path | None = None) -> Path:
    """Render and write the report atomically; returns its path."""
    path = Path(path)
    text = render(jobs, figures, path.parent, reference_dir)
    _atomic_write(path, lambda fh: fh.write(text))
    return path
