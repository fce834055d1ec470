"""`repro reproduce-all` (repro/reproduce.py, repro/report.py): the config registry, the run cache,
and REPORT.md numbers that come from the traces."""
import importlib
import json
import re
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from repro.cli import app
from repro.config import load_config
from repro.assess import assess
from repro.reproduce import (CACHE_FILE, cache_key, discover_configs, imported_sources, plan, reproduce_all, simulation_sources,
                             source_hashes, why_not_cached)
from repro.traces import read_meta, read_trace

ROOT = Path(__file__).resolve().parent.parent
SQUAT = ROOT / "configs" / "squat.yaml"
SHORT = ["duration=0.3"]  # s: enough for a trace, a cache and a report


def test_every_config_in_configs_is_registered_under_its_own_name():
    """References, figures and runs are keyed by the file's stem; the config's name must agree."""
    found = discover_configs()
    assert set(found) == {p.stem for p in (ROOT / "configs").glob("*.yaml")} and "squat" in found
    for name, path in found.items():
        assert load_config(path).name == name, f"{path}: name must be {name!r}"


def test_post_processing_is_not_a_simulation_source():
    rel = {p.relative_to(ROOT / "repro").as_posix() for p in simulation_sources()}
    assert {"run.py", "control/gaf.py", "sim/contact.py", "config.py"} <= rel
    assert not rel & {"metrics.py", "report.py", "reproduce.py", "regress.py", "cli.py"}
    assert not any(r.startswith("plots/") for r in rel)


def test_imported_sources_are_what_this_process_imported():
    importlib.import_module("repro.run")  # pulls in the controller, the simulator and the scenarios

    used = imported_sources()
    assert {"run.py", "control/controller.py", "sim/world.py"} <= set(used)
    assert "metrics.py" not in used  # imported by this test file, but post-processing
    assert all(m.split("/")[0] != "plots" for m in used)


@pytest.fixture(scope="module")
def project(tmp_path_factory):
    """A one-config project (a copy of the squat named 'tiny', which has no plot function), run once."""
    base = tmp_path_factory.mktemp("project")
    (base / "configs").mkdir()
    raw = yaml.safe_load(SQUAT.read_text())
    raw["name"] = "tiny"
    (base / "configs" / "tiny.yaml").write_text(yaml.safe_dump(raw))
    logs: list[str] = []
    kw = dict(config_dir=base / "configs", runs_dir=base / "runs", figures_dir=base / "figures",
              report_path=base / "REPORT.md", reference_dir=base / "reference", workers=1, log=logs.append)
    first = reproduce_all(overrides=SHORT, **kw)
    return base, kw, first, logs


def test_first_call_runs_and_writes_trace_cache_and_report(project):
    base, _, first, logs = project
    job = first.jobs[0]
    assert first.ok and not job.cached and job.status == "ok"
    for f in ("trace.csv", "meta.json", CACHE_FILE):
        assert (base / "runs" / "tiny" / f).is_file()
    assert (base / "REPORT.md").is_file()
    assert any("tiny: no figure in its scenario's registry entry: figure skipped" in m for m in logs)
    cache = json.loads((base / "runs" / "tiny" / CACHE_FILE).read_text())
    assert cache["key"] == job.key and "run.py" in cache["sources"]


def test_second_call_reuses_the_run(project):
    base, kw, _, _ = project
    trace = base / "runs" / "tiny" / "trace.csv"
    before = trace.stat().st_mtime_ns
    second = reproduce_all(overrides=SHORT, **kw)
    assert second.jobs[0].cached and trace.stat().st_mtime_ns == before


def test_another_config_or_force_reruns(project):
    base, kw, _, _ = project
    [job] = plan(discover_configs(base / "configs"), base / "runs", overrides=["duration=0.2"])
    assert not job.cached and why_not_cached(job) == "changed: config"
    [job] = plan(discover_configs(base / "configs"), base / "runs", force=True, overrides=SHORT)
    assert not job.cached


def test_a_changed_source_file_invalidates_the_cache(project, tmp_path):
    """The cache records the hash of every file the run imported; one changed hash is a miss, named."""
    base, _, _, _ = project
    runs = tmp_path / "runs"
    (runs / "tiny").mkdir(parents=True)
    for f in ("trace.csv", "meta.json"):
        (runs / "tiny" / f).write_bytes((base / "runs" / "tiny" / f).read_bytes())
    cache = json.loads((base / "runs" / "tiny" / CACHE_FILE).read_text())
    [job] = plan(discover_configs(base / "configs"), base / "runs", overrides=SHORT)
    assert job.cached and source_hashes(cache["sources"]) == cache["sources"]
    cache["sources"]["control/gaf.py"] = "0" * 64  # as if the run had seen another gaf.py than today's
    cache["key"], cache["parts"] = cache_key(load_config(base / "configs" / "tiny.yaml", SHORT), cache["sources"])
    (runs / "tiny" / CACHE_FILE).write_text(json.dumps(cache))
    [job] = plan(discover_configs(base / "configs"), runs, overrides=SHORT)
    assert not job.cached and why_not_cached(job) == "changed: sources control/gaf.py"


def test_report_numbers_are_the_metrics_of_the_trace(project):
    base, _, _, _ = project
    run = base / "runs" / "tiny"
    a = assess(read_trace(run / "trace.csv"), read_meta(run / "meta.json"))
    text = (base / "REPORT.md").read_text()
    for m in a.metrics:
        if m.name == "wall time":
            continue
        assert re.search(rf"\| {re.escape(m.name)} \| {re.escape(m.value_text())} \|", text), m.name
    # a 0.3 s run fails the 10 s criterion: the verdict says so, in the section and in the summary table
    assert a.verdict == "not reproduced"
    assert "**Verdict: not reproduced** (" in text and "| [tiny](#tiny) | Figs. 6-7 | not reproduced |" in text
    held = sum(bool(m.passed) for m in a.claims)
    assert f"({held} / {len(a.claims)} claims hold; sanity checks " in text
    assert "Sanity checks of the simulation" in text
    assert "No stored reference yet (`repro regress tiny --update` makes one)" in text


def test_cli_reproduce_all_reuses_the_cache(project):
    base, kw, _, _ = project
    args = ["reproduce-all", "--configs", str(base / "configs"), "--runs", str(base / "runs"), "--figures",
            str(base / "figures"), "--report", str(base / "REPORT.md"), "--set", SHORT[0]]
    res = CliRunner().invoke(app, args)
    assert res.exit_code == 0, res.output
    assert "tiny: reusing" in res.output and "wrote" in res.output


def test_report_never_simulates_and_reports_a_missing_run(tmp_path):
    (tmp_path / "configs").mkdir()
    (tmp_path / "configs" / "squat.yaml").write_text(SQUAT.read_text())
    s = reproduce_all(tmp_path / "configs", tmp_path / "runs", tmp_path / "figures", tmp_path / "REPORT.md",
                      run=False, log=lambda m: None)
    assert not s.ok and not (tmp_path / "runs" / "squat").exists()
    assert "No trace" in (tmp_path / "REPORT.md").read_text()


def test_a_bad_config_is_bad_input(tmp_path):
    (tmp_path / "configs").mkdir()
    (tmp_path / "configs" / "bad.yaml").write_text(SQUAT.read_text().replace("kp_z: 5000.0", "kp_z: -50"))
    res = CliRunner().invoke(app, ["reproduce-all", "--configs", str(tmp_path / "configs"), "--runs", str(tmp_path / "runs")])
    assert res.exit_code == 2 and "controller.com.kp_z" in res.output


def test_a_study_figure_is_drawn_again_only_for_other_numbers_or_an_edited_file(tmp_path):
    """``repro.rendered.cached_figure`` (the report's study figures): the same inputs draw once; other inputs, or the
    file edited by hand, draw again; the key is kept in the figure's folder."""
    from repro.rendered import RENDERED_FILE, cached_figure

    drawn: list[Path] = []

    def draw(out: Path) -> Path:
        drawn.append(out)
        out.write_bytes(f"figure {len(drawn)}".encode())
        return out

    out = tmp_path / "study.png"
    assert cached_figure(out, {"rate": [0.5, 1.0]}, draw) == out and len(drawn) == 1
    cached_figure(out, {"rate": [0.5, 1.0]}, draw)
    assert len(drawn) == 1 and out.read_bytes() == b"figure 1"
    cached_figure(out, {"rate": [0.5, 0.9]}, draw)
    assert len(drawn) == 2
    out.write_bytes(b"edited")
    cached_figure(out, {"rate": [0.5, 0.9]}, draw)
    assert len(drawn) == 3 and out.read_bytes() == b"figure 3"
    assert "study.png" in json.loads((tmp_path / RENDERED_FILE).read_text())
