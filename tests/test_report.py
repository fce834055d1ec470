"""REPORT.md and README's results block (repro/report.py): deterministic, numbers from the metrics, the
README's head untouched. Run folders here are synthetic walks (tests/test_metrics_walking.py), no simulation."""
import json
import re
from pathlib import Path

import pytest

from repro.config import load_config
from repro.errors import ConfigError
from repro.assess import assess
from repro.report import (META_FILE, README_BEGIN, README_END, in_figure_order, collect, render, render_readme_block,
                          write_readme, write_report)
from repro.reproduce import Job
from repro.traces import read_meta, read_trace, write_meta

from test_metrics_walking import CONFIGS, _config, _meta, walk_trace

ROOT = Path(__file__).resolve().parent.parent
README_HEAD = "# repro: Hyon & Cheng (2006) on DART\n\n```\nmake reproduce-all\nmake test\n```\n\nThe first runs ...\n"


def _run_folder(base: Path, name: str, t_end: float | None = None, **meta_extra) -> Path:
    cfg = _config(name)
    d = walk_trace(cfg)
    status = "ok"
    if t_end is not None:
        d, status = d[d.t <= t_end + 1e-9], "fell"
    run = base / "runs" / name
    run.mkdir(parents=True, exist_ok=True)
    d.to_csv(run / "trace.csv", index=False, float_format="%.10g")
    meta = _meta(cfg, float(d.t.iloc[-1]), status, "CoM height below 60%" if status == "fell" else None)
    meta.update(git_commit="a" * 40, **meta_extra)
    write_meta(run / "meta.json", meta)
    return run


def _job(base: Path, name: str, cached: bool, key: str) -> Job:
    path = CONFIGS / f"{name}.yaml"
    cfg = load_config(path)
    return Job(name, path, base / "runs" / name, cfg.duration, cfg, key, None, cached, status="ok")


@pytest.fixture()
def project(tmp_path):
    _run_folder(tmp_path, "push_walking", t_end=4.705)
    _run_folder(tmp_path, "speed_walking")
    figs = {"push_walking": [tmp_path / "figures" / "fig11_push_walking.png"], "speed_walking": []}
    return tmp_path, figs


def test_the_report_is_the_same_text_for_the_same_traces(project):
    """Reused or rerun, another cache key, another wall time and commit in meta.json: the same bytes."""
    base, figs = project
    names = ("push_walking", "speed_walking")
    first = render([_job(base, n, False, "1" * 64) for n in names], figs, base, base / "reference")
    for n in names:
        meta = read_meta(base / "runs" / n / "meta.json")
        meta.update(wall_time_s=123.456, git_commit="b" * 40)
        write_meta(base / "runs" / n / "meta.json", meta)
    second = render([_job(base, n, True, "2" * 64) for n in names], figs, base, base / "reference")
    assert first == second
    for volatile in ("1111111111", "2222222222", "aaaaaaaaaa", "bbbbbbbbbb", "123.5", "wall time", "reused from the cache", "run now"):
        assert volatile not in first, volatile


def test_the_report_changes_when_a_trace_changes(project):
    base, figs = project
    jobs = [_job(base, "speed_walking", False, "1" * 64)]
    before = render(jobs, figs, base, base / "reference")
    trace = base / "runs" / "speed_walking" / "trace.csv"
    d = read_trace(trace)
    d.loc[d.t >= 11.0, "com_x"] += 0.01  # 1 cm further in the last second
    d.to_csv(trace, index=False, float_format="%.10g")
    assert render(jobs, figs, base, base / "reference") != before


def test_write_report_puts_what_varies_in_report_meta_json(project):
    base, figs = project
    jobs = [_job(base, "push_walking", True, "3" * 64)]
    write_report(jobs, figs, base / "REPORT.md", base / "reference")
    meta = json.loads((base / "runs" / META_FILE).read_text())
    run = meta["runs"]["push_walking"]
    assert run["cached"] is True and run["cache_key"] == "3" * 64 and run["git_commit"] == "a" * 40
    assert run["wall_time_s"] == 1.0 and run["volatile_metrics"]["wall time"]["value"] == 1.0
    assert re.match(r"\d{4}-\d\d-\d\dT", meta["written_at"])
    assert "written_at" not in (base / "REPORT.md").read_text()


def test_readme_block_replaces_only_between_the_markers_and_holds_the_metrics(project):
    base, figs = project
    jobs = [_job(base, n, False, None) for n in ("speed_walking", "push_walking")]
    readme = base / "README.md"
    readme.write_text(README_HEAD + "\n## Use\n\ntext\n")
    write_readme(jobs, figs, readme, base / "REPORT.md", base / "reference")
    once = readme.read_text()
    assert once.startswith(README_HEAD + "\n## Use\n\ntext\n\n## Results\n\n" + README_BEGIN)
    assert once.count(README_BEGIN) == 1 and once.rstrip().endswith(README_END)
    write_readme(jobs, figs, readme, base / "REPORT.md", base / "reference")
    assert readme.read_text() == once  # idempotent: the block is replaced, not appended
    readme.write_text(once + "\n## After\n")
    write_readme(jobs, figs, readme, base / "REPORT.md", base / "reference")
    assert readme.read_text() == once + "\n## After\n"
    for name in ("push_walking", "speed_walking"):
        a = assess(read_trace(base / "runs" / name / "trace.csv"), read_meta(base / "runs" / name / "meta.json"))
        for m in a.metrics:
            if not m.volatile:
                assert re.search(rf"\| {re.escape(m.name)} \| {re.escape(m.value_text())} \|", once), (name, m.name)
    # paper figure order (Fig. 11 before Fig. 12), the verdicts and the figure embedded relative to the README
    assert once.index("### Fig. 11: `push_walking`") < once.index("### Fig. 12: `speed_walking`")
    assert "| [push_walking](REPORT.md#push_walking) | Fig. 11 | not reproduced |" in once
    assert "![fig11_push_walking](figures/fig11_push_walking.png)" in once


def test_a_readme_with_one_marker_is_bad_input(project):
    base, figs = project
    readme = base / "README.md"
    readme.write_text(README_HEAD + README_BEGIN + "\n")
    with pytest.raises(ConfigError, match="README.md"):
        write_readme([_job(base, "push_walking", False, None)], figs, readme, base / "REPORT.md", base / "reference")


def test_entries_are_in_the_paper_figure_order(project):
    base, figs = project
    entries = collect([_job(base, n, False, None) for n in ("speed_walking", "push_walking")], figs, base / "reference")
    labels = [e.figure for e in entries]
    assert labels == ["Fig. 12", "Fig. 11"] and [e.figure for e in in_figure_order(entries)] == ["Fig. 11", "Fig. 12"]


def test_the_repository_readme_opens_with_the_two_commands_and_has_one_results_block():
    text = (ROOT / "README.md").read_text()
    assert text.startswith("# repro: Hyon & Cheng (2006) on DART\n\n```\nmake reproduce-all\nmake test\n```\n")
    assert text.count(README_BEGIN) == 1 and text.count(README_END) == 1 and text.index(README_BEGIN) < text.index(README_END)


def test_render_readme_block_and_report_agree_on_the_verdicts(project):
    base, figs = project
    jobs = [_job(base, n, False, None) for n in ("push_walking", "speed_walking")]
    report = render(jobs, figs, base, base / "reference")
    block = render_readme_block(jobs, figs, base, base / "REPORT.md", base / "reference")
    for verdict in re.findall(r"\*\*Verdict: ([a-z ]+)\.\*\*", report):
        assert f"**Verdict: {verdict}.**" in block
    assert block.count("**Verdict:") == report.count("**Verdict:") == 2


def test_a_figure_run_as_printed_and_with_the_stepping_layer_is_shown_as_a_pair(project):
    """push_walking_printed (Fig. 11 as printed) comes just before push_walking, which the summary labels as the
    stepping-layer version; a figure without a printed twin keeps its plain label."""
    base, figs = project
    _run_folder(base, "push_walking_printed", t_end=1.295)
    names = ("speed_walking", "push_walking", "push_walking_printed")
    text = render([_job(base, n, False, None) for n in names], figs, base, base / "reference")
    rows = [line for line in text.splitlines() if line.startswith("| [")]
    assert [r.split("]")[0][3:] for r in rows] == ["push_walking_printed", "push_walking", "speed_walking"]
    assert "| Fig. 11 as printed |" in rows[0] and "| Fig. 11, with departures |" in rows[1]
    assert "| Fig. 12 |" in rows[2]


def test_a_figure_with_the_stepping_layer_comes_after_its_twins_with_its_own_label(project):
    """push_walking_stepping (Fig. 11 with the stepping layer) comes just after push_walking_printed and push_walking,
    labelled as the stepping-layer version, with a verdict of its own."""
    base, figs = project
    _run_folder(base, "push_walking_printed", t_end=1.295)
    _run_folder(base, "push_walking_stepping", t_end=5.31)
    names = ("push_walking_stepping", "speed_walking", "push_walking", "push_walking_printed")
    text = render([_job(base, n, False, None) for n in names], figs, base, base / "reference")
    rows = [line for line in text.splitlines() if line.startswith("| [")]
    assert [r.split("]")[0][3:] for r in rows] == ["push_walking_printed", "push_walking", "push_walking_stepping",
                                                   "speed_walking"]
    assert "| Fig. 11, with the stepping layer |" in rows[2] and "| Fig. 11, with departures |" in rows[1]
