"""REPORT.md and README.md's results: for each paper figure, the paper's claim, the numbers measured on the trace, a verdict.

Every number comes from a trace through ``repro.metrics`` (none is typed in). Verdicts follow
the spirit of ReScience's [Re] label: reproduced, partly reproduced, not reproduced (and "not
assessed" for a scenario without a metrics function). Each section embeds its figures and says
whether the run still matches its stored reference (``repro.regress``).

Deterministic: the same traces (and references and figure lists) give the same bytes. What
differs between two runs of the same trace (wall times, cache keys, whether a run was reused,
the commit that ran it, the date) goes to ``report_meta.json`` in the runs folder instead.

README.md gets the same summary table and the same per-figure tables (``write_readme``),
between the markers ``README_BEGIN`` and ``README_END``; the rest of the file is left as it is.
"""
from __future__ import annotations

import hashlib
import os
import re
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path

from repro.errors import ConfigError
from repro.assess import assess
from repro.metrics import Assessment
from repro.regress import ReferenceMissing, compare_run
from repro.traces import atomic_write, read_meta, read_trace, write_meta

IMAGE_SUFFIXES = (".png", ".svg", ".jpg", ".gif")
META_FILE = "report_meta.json"  # beside the run folders: what is not deterministic
README_BEGIN = "<!-- results:begin -->"
README_END = "<!-- results:end -->"

INTRO = (
    "Every number is computed from a trace by `repro/metrics.py`, none is typed in. The paper states no numbers, so "
    "each threshold is fixed from the paper and physics before the runs (the reasons are beside each constant in "
    "`repro/metrics.py`). Each figure's criteria are split into the paper's **claims** (what would be false if the "
    "figure were wrong) and **sanity checks** of the simulation (Newton, the energy book, the measured ZMP inside "
    "the support polygon, which corner springs cannot violate). The verdict counts claims only, in the spirit of "
    "ReScience's [Re] label: *reproduced* (every claim holds), *partly reproduced*, *not reproduced* "
    "(the run did not complete, or no claim holds)."
)


def _write_text(path: Path, text: str) -> None:
    atomic_write(path, lambda tmp: Path(tmp).write_text(text))


def _rel(path: Path, start: Path) -> str:
    return Path(os.path.relpath(Path(path).resolve(), Path(start).resolve())).as_posix()


def _cell(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def _met(passed: bool | None) -> str:
    return {True: "yes", False: "**no**", None: ""}[passed]


@dataclass
class Entry:
    """One config as the report sees it: its run's meta and assessment, the regression check, its figures."""

    job: object  # repro.reproduce.Job
    figures: list[Path]
    meta: dict | None = None  # None: no trace
    assessment: Assessment | None = None
    trace_sha256: str = ""
    regression: str = ""  # the paragraph's sentence
    regression_summary: str = "no run"  # matches | differs | no reference | no run
    figure: str = ""  # "Fig. 11", from the description or the scenario
    volatile: dict = field(default_factory=dict)  # numbers kept out of the report


def collect(jobs, figures: dict[str, list[Path]], reference_dir: Path | None = None) -> list[Entry]:
    """Read each job's trace once: its assessment, regression check and figure label.

    A variant job (``job.parent``, repro.metrics.variant_runs) gets no entry of its own: its trace
    and meta go to its parent's assessment."""
    variants: dict[str, dict] = {}
    for job in jobs:
        if getattr(job, "parent", None) is not None and (job.run_dir / "trace.csv").is_file() and (job.run_dir / "meta.json").is_file():
            variants.setdefault(job.parent, {})[job.name.split("+", 1)[1]] = (read_trace(job.run_dir / "trace.csv"),
                                                                                 read_meta(job.run_dir / "meta.json"))
    out = []
    for job in jobs:
        if getattr(job, "parent", None) is not None:
            continue
        e = Entry(job, list(figures.get(job.name, [])))
        trace_path, meta_path = job.run_dir / "trace.csv", job.run_dir / "meta.json"
        if job.status == "error" or not trace_path.is_file() or not meta_path.is_file():
            out.append(e)
            continue
        e.meta = read_meta(meta_path)
        e.assessment = assess(read_trace(trace_path), e.meta, variants.get(job.name))
        e.trace_sha256 = hashlib.sha256(trace_path.read_bytes()).hexdigest()
        e.regression, e.regression_summary = _regression(job, reference_dir)
        e.figure = _figure_of(e.meta["config"])
        e.volatile = {m.name: {"value": float(m.value), "unit": m.unit, "note": m.note}
                      for m in e.assessment.metrics if m.volatile}
        out.append(e)
    return out


def _regression(job, reference_dir: Path | None) -> tuple[str, str]:
    """The regression sentence and its one-word summary."""
    try:
        cmp = compare_run(job.name, job.run_dir, reference_dir)
    except ReferenceMissing:
        return f"No stored reference yet (`repro regress {job.name} --update` makes one).", "no reference"
    reg = "matches" if cmp.ok else "**differs from**"
    w = cmp.worst if cmp.ok else (cmp.failures[0] if cmp.failures else None)
    unit = "" if w is None or w.tolerance.unit == "1" else f" {w.tolerance.unit}"
    if w is None or (cmp.ok and w.deviation == 0):
        detail = " (identical)" if w is not None else ""
    else:
        detail = f" (worst column `{w.column}`: {w.deviation:.3g}{unit} of {w.tolerance.tolerance:g}{unit} at t = {w.t:.2f} s)"
    problems = f"; {cmp.problems[0]}" if cmp.problems else ""
    return f"The trace {reg} its stored reference `{cmp.reference}`{detail}{problems}.", ("matches" if cmp.ok else "differs")


def _figure_of(cfg: dict) -> str:
    """The paper figure: the config description's "Fig. N:" prefix, else the scenario's ``figure``."""
    from repro.scenarios import SCENARIOS

    head = cfg.get("description", "").split(":", 1)[0].strip()
    if head.startswith("Fig"):
        return head
    kind = cfg["scenario"]["type"]
    return getattr(SCENARIOS.get(kind), "figure", "") or kind


PRINTED = "_printed"  # a config named X_printed is figure X's controller as printed; X is the one with the project's departures
STEPPING = "_stepping"  # a config named X_stepping is figure X with the stepping layer (scenario.stepping, docs/walking.md)


def in_figure_order(entries: list[Entry]) -> list[Entry]:
    """Entries by the paper's figure number (Figs. 6-7, Fig. 8, ...), then those of no paper figure, by name;
    a figure's as-printed config (``X_printed``) just before its counterpart ``X``, its stepping-layer config
    (``X_stepping``) just after."""
    def key(e: Entry):
        m = re.match(r"Figs?\. (\d+)", e.figure)
        base = e.job.name.removesuffix(PRINTED).removesuffix(STEPPING)
        rank = 0 if e.job.name.endswith(PRINTED) else 2 if e.job.name.endswith(STEPPING) else 1
        return (int(m.group(1)) if m else 10 ** 6, base, rank)
    return sorted(entries, key=key)


def _figure_cell(e: Entry, names: set[str]) -> str:
    """The summary's figure label; a figure run both ways says which is which (as printed / with the project's departures, docs/walking.md)."""
    if e.job.name.endswith(STEPPING):
        return f"{e.figure}, with the stepping layer"
    if e.job.name + PRINTED in names:
        return f"{e.figure}, with departures"
    return e.figure


def _rows(metrics) -> list[str]:
    return [f"| {_cell(m.name)} | {_cell(m.value_text())} | {_cell(m.criterion)} | {_met(m.passed)} | {_cell(m.note)} |"
            for m in metrics if not m.volatile]


def metrics_table(a: Assessment) -> list[str]:
    """The paper's claims (they make the verdict), then the simulation's sanity checks and the other
    numbers, each in its own table (volatile ones left out)."""
    head = ["| {} | value | criterion | met | note |", "|---|---|---|---|---|"]
    claims = a.claims
    label = "claim" if a.paper_figure else "measured (a project experiment: no paper claim)"
    lines = [head[0].format(label), head[1], *_rows(claims), ""]
    if a.sanity_checks:
        lines += ["Sanity checks of the simulation (they test DART and the logging, not the controller; not counted in the verdict):", "",
                  head[0].format("sanity check"), head[1], *_rows(a.sanity_checks), ""]
    info = [m for m in a.metrics if m.passed is None and not m.volatile]
    if info:
        lines += [head[0].format("other numbers"), head[1], *_rows(info), ""]
    return lines


def _criteria_met(a: Assessment) -> str:
    checks = a.claims
    return f"{sum(bool(m.passed) for m in checks)} / {len(checks)}" if a.assessed and a.paper_figure else ""


def _sanity_met(a: Assessment) -> str:
    checks = a.sanity_checks
    return f"{sum(bool(m.passed) for m in checks)} / {len(checks)}" if checks else ""


def _figure_lines(figures: list[Path], base: Path) -> list[str]:
    shown = [p for p in figures if p.suffix.lower() in IMAGE_SUFFIXES]
    others = [p for p in figures if p not in shown]
    lines = []
    for p in shown:
        if p.suffix.lower() == ".gif":  # a movie (repro.plots.movie), in real time
            lines += [f"**Movie** ([{p.name}]({_rel(p, base)}), real time): side, front and top views with the CoM, "
                      "both ZMPs, the support polygon, the contact force and the pushes.", ""]
        lines += [f"![{p.stem}]({_rel(p, base)})", ""]
    if others:
        lines += ["Other figure files: " + ", ".join(f"[{p.name}]({_rel(p, base)})" for p in others), ""]
    if not figures:
        lines += ["(no figure: this config has no figure in its scenario's registry entry, `repro.scenarios`)", ""]
    return lines


def _run_line(e: Entry, base: Path) -> str:
    job, meta = e.job, e.meta
    return (f"**Run.** `{_rel(job.config_path, base)}`, {meta['config']['duration']:g} s asked, "
            f"status `{meta['status']}` at t = {meta['t_end']:g} s"
            + (f" ({meta['fall_reason']})" if meta.get("fall_reason") else "")
            + f"; trace `{_rel(job.run_dir / 'trace.csv', base)}` (SHA-256 `{e.trace_sha256[:12]}`).")


def _body(e: Entry, base: Path, heading: str, regression: bool) -> list[str]:
    """One config's section: description, claim, run, numbers, verdict, (regression,) figures."""
    lines = [heading, ""]
    if e.assessment is None:
        return lines + [f"No trace: {e.job.error or 'the run wrote no trace'}. Verdict: **not reproduced** (not run).", ""]
    a = e.assessment
    claim = a.claim or f"(not written: no metrics function for scenario type `{a.scenario}` in its registry entry, `repro.scenarios`)"
    lines += [f"*{_cell(e.meta['config'].get('description', ''))}*", "", (f"**Paper's claim.** {claim}" if a.paper_figure else f"**What is measured.** {claim}"), "",
              _run_line(e, base), ""]
    lines += metrics_table(a)
    if a.paper_figure:
        lines += [f"**Verdict: {a.verdict}** ({_criteria_met(a)} claims hold; sanity checks {_sanity_met(a) or 'none'}).", ""]
    else:
        lines += ["**No paper verdict:** a project experiment, reported with its numbers.", ""]
    if regression:
        lines += [f"**Regression.** {e.regression}", ""]
    return lines + _figure_lines(e.figures, base)


def section(job, figures: list[Path], report_dir: Path, reference_dir: Path | None) -> tuple[list[str], Assessment | None, str]:
    """Markdown lines of one config's REPORT.md section, its assessment and its one-line regression summary."""
    [e] = collect([job], {job.name: figures}, reference_dir)
    return _body(e, Path(report_dir), f"## {job.name}", True), e.assessment, e.regression_summary


def _is_paper(e: Entry) -> bool:
    return e.assessment is None or e.assessment.paper_figure


def _summary_table(entries: list[Entry], link) -> list[str]:
    """The paper figures' verdicts (claims only, sanity checks beside), then the project's experiments without one."""
    rows = ["| config | paper figure | verdict | claims hold | sanity checks pass | vs stored reference |",
            "|---|---|---|---|---|---|"]
    names = {e.job.name for e in entries}
    for e in entries:
        if not _is_paper(e):
            continue
        if e.assessment is None:
            rows.append(f"| {link(e)} | | not reproduced (not run) | | | {e.regression_summary} |")
        else:
            rows.append(f"| {link(e)} | {_cell(_figure_cell(e, names))} | {e.assessment.verdict} | {_criteria_met(e.assessment)} | "
                        f"{_sanity_met(e.assessment)} | {e.regression_summary} |")
    rows.append("")
    others = [e for e in entries if not _is_paper(e)]
    if others:
        rows += ["Project experiments (not paper figures: their numbers, no paper verdict):", "",
                 "| config | status | vs stored reference |", "|---|---|---|"]
        rows += [f"| {link(e)} | `{e.meta['status']}` at t = {e.meta['t_end']:g} s | {e.regression_summary} |" for e in others]
        rows.append("")
    return rows


def render(jobs, figures: dict[str, list[Path]], report_dir: Path, reference_dir: Path | None = None,
           entries: list[Entry] | None = None) -> str:
    """The whole report as Markdown (deterministic: no times, cache keys or commits)."""
    entries = in_figure_order(entries if entries is not None else collect(jobs, figures, reference_dir))
    head = ["# Reproduction report: Hyon & Cheng (2006) on DART", "",
            "Written by `make reproduce-all` (`repro reproduce-all`) from the traces of `runs/`. " + INTRO
            + f" Wall times, cache keys and the commit of each run are in `runs/{META_FILE}`.", ""]
    head += _summary_table(entries, lambda e: f"[{e.job.name}](#{e.job.name})")
    body = [line for e in entries for line in _body(e, Path(report_dir), f"## {e.job.name}", True)]
    from repro.robustness import robustness_section
    robustness = robustness_section(Path(report_dir))  # first: it draws the figures studies_section links to
    from repro.evaluation import evaluation_section
    evaluation = evaluation_section(Path(report_dir))  # draws the figures studies_section links to
    body += evaluation + studies_section(Path(report_dir)) + robustness + _return_map_section(Path(report_dir))
    return "\n".join(head + body).rstrip() + "\n"


def _return_map_section(report_dir: Path) -> list[str]:
    from repro.return_map import report_section

    return report_section(report_dir)


def studies_section(report_dir: Path, study_dir: Path | None = None, runs_dir: Path | None = None) -> list[str]:
    """One paragraph per study in ``configs/studies/``, its numbers read from its ``results.csv``.

    The study runs are not part of ``make reproduce-all`` (they take minutes): each paragraph says
    the command that makes them and reports the committed results, ``data/studies/<name>.csv``
    (a copy of the sweep's ``results.csv``, refreshed deliberately like a reference trace).
    """
    import pandas as pd

    from repro.config import yaml_load

    root = Path(__file__).resolve().parent.parent
    study_dir = study_dir or root / "configs" / "studies"
    runs_dir = runs_dir or root / "data" / "studies"
    lines = ["## Parameter studies", ""]
    for path in sorted(study_dir.glob("*.yaml")):
        spec = yaml_load(path.read_text()) or {}
        name = spec.get("name", path.stem)
        metric = spec.get("metric", "")
        lines += [f"### {name}", "", f"*{_cell(spec.get('description', ''))}*", "",
                  f"Run: `repro sweep {_rel(path, root)}`, then `repro plot-sweep runs/studies/{name}`.", ""]
        results = runs_dir / f"{name}.csv"
        if results.is_file():
            df = pd.read_csv(results)
            counts = ", ".join(f"{n} {s}" for s, n in sorted(df["status"].value_counts().items()))
            text = f"{len(df)} cells: {counts}."
            if metric in df.columns and df[metric].notna().any():
                m = df[metric]
                text += f" `{metric}` from {m.min():.4g} to {m.max():.4g}."
                if metric == "survived":
                    swept = {**(spec.get("grid") or {}), **({"candidate": 1} if spec.get("candidates") else {})}
                    keys = [c for c in df.columns if c in swept]
                    ok = df[df[metric] == 1][keys].to_dict("records")
                    if len(ok) > 12:
                        text += f" {int((df[metric] == 1).sum())} cells survived" + (
                            " (see the figure)." if spec.get("figure") else f" (`{_rel(results, root)}`).")
                    else:
                        text += " Survived: " + ("; ".join(", ".join(f"{k} = {v:g}" if isinstance(v, float) else f"{k} = {v}" for k, v in r.items()) for r in ok) or "none") + "."
            lines += [text, ""]
        else:
            lines += ["No committed results.", ""]
        fig = spec.get("figure")
        if fig and (root / fig).is_file():
            lines += [f"![{name}]({_rel(root / fig, report_dir)})", ""]
    return lines


def render_readme_block(jobs, figures: dict[str, list[Path]], readme_dir: Path, report_path: Path,
                        reference_dir: Path | None = None, entries: list[Entry] | None = None) -> str:
    """README's results, between the markers: the summary table, then per paper figure its claim, numbers, verdict, figures."""
    entries = in_figure_order(entries if entries is not None else collect(jobs, figures, reference_dir))
    report = _rel(report_path, readme_dir)
    lines = [README_BEGIN,
             "<!-- generated by `repro report --readme` (run by `make reproduce-all`) from runs/: do not edit by hand -->", "",
             f"Measured on this repository's runs; the full report, with the regression checks, is [{report}]({report}). "
             + INTRO, ""]
    lines += _summary_table(entries, lambda e: f"[{e.job.name}]({report}#{e.job.name})")
    for e in entries:
        title = f"### {e.figure}: `{e.job.name}`" if e.figure else f"### `{e.job.name}`"
        lines += _body(e, Path(readme_dir), title, False)
    return "\n".join(lines).rstrip() + "\n" + README_END


def replace_block(text: str, block: str, path: Path) -> str:
    """``text`` with the part from README_BEGIN to README_END replaced by ``block`` (appended under
    "## Results" when there are no markers)."""
    i, j = text.find(README_BEGIN), text.find(README_END)
    if i < 0 and j < 0:
        return text.rstrip("\n") + "\n\n## Results\n\n" + block + "\n"
    if i < 0 or j < i:
        raise ConfigError(f"{path}: {README_BEGIN} and {README_END} must both be there, in that order")
    return text[:i] + block + text[j + len(README_END):]


def write_readme(jobs, figures: dict[str, list[Path]], readme_path: Path, report_path: Path,
                 reference_dir: Path | None = None, entries: list[Entry] | None = None) -> Path:
    """Rewrite README.md's results block in place (atomically); returns its path."""
    readme_path = Path(readme_path)
    block = render_readme_block(jobs, figures, readme_path.parent, report_path, reference_dir, entries)
    text = replace_block(readme_path.read_text(), block, readme_path)
    _write_text(readme_path, text)
    return readme_path


def report_meta(entries: list[Entry], report_path: Path) -> dict:
    """What REPORT.md leaves out: the date, and per run whether it was reused, its cache key, commit and wall time."""
    runs = {}
    for e in entries:
        job = e.job
        runs[job.name] = {"cached": bool(job.cached), "cache_key": job.key, "status": job.status, "error": job.error,
                          "git_commit": (e.meta or {}).get("git_commit"), "wall_time_s": (e.meta or {}).get("wall_time_s"),
                          "trace_sha256": e.trace_sha256 or None, "volatile_metrics": e.volatile}
    return {"report": str(report_path), "written_at": datetime.now(timezone.utc).isoformat(timespec="seconds"), "runs": runs}


def write_report(jobs, figures: dict[str, list[Path]], path: Path, reference_dir: Path | None = None,
                 meta_path: Path | None = None, entries: list[Entry] | None = None) -> Path:
    """Render and write the report atomically, and ``report_meta.json`` (default: beside the run folders); returns its path.

    ``entries``: ``collect(jobs, figures, reference_dir)`` when the caller has it (the README block renders the same)."""
    path = Path(path)
    entries = collect(jobs, figures, reference_dir) if entries is None else entries
    text = render(jobs, figures, path.parent, reference_dir, entries)
    _write_text(path, text)
    if meta_path is None and jobs:
        meta_path = Path(jobs[0].run_dir).parent / META_FILE
    if meta_path is not None:
        Path(meta_path).parent.mkdir(parents=True, exist_ok=True)
        write_meta(Path(meta_path), report_meta(entries, path))
    return path
