"""The scenario registry, in the style of dm_control's suite: one entry per scenario, in its own module.

Every module of this package except ``base`` that defines ``ENTRY`` (a ``ScenarioEntry``: the config
section, the ``Scenario`` class, its claims and its figures) is a scenario; ``REGISTRY`` maps
``scenario.type`` to it. A new scenario is one module here plus one config: nothing else lists them.
"""
from __future__ import annotations

import importlib
import pkgutil

from repro.scenarios.base import ScenarioEntry


def _collect() -> dict[str, ScenarioEntry]:
    out: dict[str, ScenarioEntry] = {}
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda i: i.name):
        if info.name == "base":
            continue
        entry = getattr(importlib.import_module(f"{__name__}.{info.name}"), "ENTRY", None)
        if entry is None:
            continue
        if not isinstance(entry, ScenarioEntry):
            raise TypeError(f"repro/scenarios/{info.name}.py: ENTRY is a {type(entry).__name__}, not a ScenarioEntry")
        if entry.type in out:
            raise ValueError(f"repro/scenarios/{info.name}.py: scenario type {entry.type!r} is registered twice")
        out[entry.type] = entry
    return out


REGISTRY: dict[str, ScenarioEntry] = _collect()
SCENARIOS = {t: e.cls for t, e in REGISTRY.items()}  # scenario.type -> its Scenario class


def figures() -> dict:
    """{config name: ``fig(run_dir, out_dir) -> list[Path]``} over every scenario's entry."""
    return {name: fn for e in REGISTRY.values() for name, fn in e.figures.items()}
