"""The scenario registry (repro.scenarios, dm_control-suite style) and the package's import graph.

Each registered scenario is checked without a test of its own; a new scenario is one module plus
one config (shown by adding one to a copy of the package and running it through the CLI); and no
module imports, at any depth or inside a function, a module that imports it back.
"""
from __future__ import annotations

import ast
import os
import shutil
import subprocess
import sys
import textwrap
import typing
from pathlib import Path

import pytest
import yaml

from repro.assess import is_paper_figure
from repro.config import SCENARIOS as SCHEMAS, load_config
from repro.metrics import ScenarioMetrics
from repro.scenarios import REGISTRY, SCENARIOS, figures
from repro.scenarios.base import Scenario

ROOT = Path(__file__).resolve().parent.parent
CONFIGS = sorted((ROOT / "configs").glob("*.yaml"))


@pytest.mark.parametrize("kind", sorted(REGISTRY))
def test_each_entry_names_its_own_type_class_and_claims(kind):
    e = REGISTRY[kind]
    assert typing.get_args(e.schema.model_fields["type"].annotation) == (kind,), "the schema's Literal type is the key"
    assert issubclass(e.cls, Scenario) and SCENARIOS[kind] is e.cls and SCHEMAS[kind] is e.schema
    assert e.metrics is None or isinstance(e.metrics, ScenarioMetrics)
    for name, fig in e.figures.items():  # a figure belongs to a shipped config of this very type
        path = ROOT / "configs" / f"{name}.yaml"
        assert path.is_file(), f"{kind}: figure for {name}, which has no config"
        assert load_config(path).scenario.type == kind, f"{name}.yaml is not of scenario type {kind}"
        assert callable(fig)


@pytest.mark.parametrize("path", CONFIGS, ids=[p.stem for p in CONFIGS])
def test_every_shipped_config_is_registered_and_a_paper_figure_has_its_figure(path):
    cfg = load_config(path)
    assert cfg.scenario.type in REGISTRY
    if is_paper_figure(cfg.model_dump(mode="json")):
        assert path.stem in figures(), f"{path.stem}: a paper figure without a figure in its registry entry"


NEW_SCENARIO = '''
"""A test scenario: stand still on both feet, the CoM held where it starts."""
from typing import Literal

import numpy as np

from repro.control.controller import References
from repro.measure import Metric
from repro.metrics import claims, run_metrics
from repro.scenarios.base import Scenario, ScenarioEntry
from repro.schema import F, Section


class StandStillScenario(Section):
    type: Literal["stand_still"] = "stand_still"
    drop: float = F(0.0, "m, the CoM reference below its start", ge=0)


class StandStill(Scenario):
    figure = "none"

    def references(self, t, sensed=None, last=None):
        return References(com=self.com0 - np.array([0.0, 0.0, self.params.drop]))


@claims(claim="stands")
def stand_still_metrics(trace, meta):
    return run_metrics(trace, meta, meta["config"]["duration"]) + [
        Metric("lowest CoM height", float(trace["com_z"].min()), "m", "> 0.5 m", bool(trace["com_z"].min() > 0.5))]


def figure(run_dir, out_dir):
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "stand_still.txt").write_text("drawn")
    return [out_dir / "stand_still.txt"]


ENTRY = ScenarioEntry(StandStillScenario, StandStill, stand_still_metrics.scenario_metrics, {"stand_still": figure})
'''


def test_a_new_scenario_is_one_module_plus_one_config(tmp_path):
    pkg = tmp_path / "pkg"
    shutil.copytree(ROOT / "repro", pkg / "repro", ignore=shutil.ignore_patterns("__pycache__"))
    (pkg / "repro" / "scenarios" / "stand_still.py").write_text(textwrap.dedent(NEW_SCENARIO))
    cfg = tmp_path / "stand_still.yaml"
    cfg.write_text(yaml.safe_dump({"name": "stand_still", "duration": 0.05, "scenario": {"type": "stand_still", "drop": 0.01}}))
    env = {**os.environ, "PYTHONPATH": str(pkg), "MPLBACKEND": "Agg"}
    run = lambda *a: subprocess.run([sys.executable, "-m", "repro", *a], env=env, cwd=tmp_path, capture_output=True,
                                    text=True, timeout=300)
    r = run("run", str(cfg), "--out", str(tmp_path / "out"))
    assert r.returncode == 0, r.stderr
    r = run("check", str(tmp_path / "out"))
    # its claim and its own number come from its entry (exit 1 only says not every claim held over 0.05 s)
    assert r.returncode in (0, 1) and "paper's claim: stands" in r.stdout and "lowest CoM height" in r.stdout, r.stderr
    r = run("plot", "stand_still", "--run", str(tmp_path / "out"))
    assert r.returncode == 0 and (tmp_path / "out" / "figures" / "stand_still.txt").is_file(), r.stderr
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({"name": "bad", "duration": 0.05, "scenario": {"type": "stand_still", "drop": -1}}))
    r = run("run", str(bad), "--out", str(tmp_path / "bad"))
    assert r.returncode == 2 and "scenario.drop" in r.stderr, r.stderr  # its schema validates like every other


def _imports(path: Path, modules: set[str]) -> set[str]:
    """The repro modules ``path`` imports anywhere in it (top level or inside functions)."""
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        names = []
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("repro") and node.level == 0:
            names = [f"{node.module}.{a.name}" if f"{node.module}.{a.name}" in modules else node.module for a in node.names]
        elif isinstance(node, ast.Import):
            names = [a.name for a in node.names if a.name.startswith("repro")]
        for n in names:
            while n not in modules and "." in n:  # a name from a module: the module
                n = n.rsplit(".", 1)[0]
            if n in modules:
                out.add(n)
    return out


def test_the_import_graph_has_no_cycle():
    files = {}
    for p in (ROOT / "repro").rglob("*.py"):
        parts = p.relative_to(ROOT).with_suffix("").parts
        files[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = p
    graph = {m: _imports(p, set(files)) - {m} for m, p in files.items()}
    state, cycles = {}, []

    def visit(m, stack):
        state[m] = 1
        for d in sorted(graph[m]):
            if state.get(d) == 1:
                cycles.append(stack[stack.index(d):] + [d])
            elif d not in state:
                visit(d, stack + [d])
        state[m] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m, [m])
    assert not cycles, "import cycles: " + "; ".join(" -> ".join(c) for c in cycles[:5])
