"""A run's verdict: its scenario's claims (``repro.metrics``) looked up in the registry (``repro.scenarios``).

``assess(trace, meta)`` gives an ``Assessment``: the claim, the measured numbers and the verdict;
``variant_runs`` names the extra runs a config's claims need, ``is_paper_figure`` whether it gets
a paper verdict. A scenario without metrics gets only whether the run completed its duration.
"""
from __future__ import annotations

import pandas as pd

from repro.metrics import Assessment, ScenarioMetrics, run_metrics
from repro.scenarios import REGISTRY


def scenario_metrics(kind: str) -> ScenarioMetrics | None:
    """The ``ScenarioMetrics`` of ``scenario.type`` ``kind``, or None (unknown type, or no metrics)."""
    entry = REGISTRY.get(kind)
    return entry.metrics if entry is not None else None


def variant_runs(cfg: dict) -> dict[str, list[str]]:
    """The extra runs (name suffix: --set overrides) that the claims of config ``cfg`` (resolved, as in meta) need."""
    sm = scenario_metrics(cfg["scenario"]["type"])
    return sm.variants(cfg) if sm is not None and sm.variants is not None else {}


def is_paper_figure(cfg: dict) -> bool:
    """Whether config ``cfg`` (resolved) reproduces a paper figure and gets a paper verdict."""
    sm = scenario_metrics(cfg["scenario"]["type"])
    return sm is not None and sm.paper_figure


def assess(trace: pd.DataFrame, meta: dict, variants: dict | None = None) -> Assessment:
    """The paper's claim, the measured numbers and the verdict for one run.

    ``variants``: ``{name: (trace, meta)}`` of the runs ``variant_runs`` names, for the claims that need them.
    """
    kind = meta["config"]["scenario"]["type"]
    sm = scenario_metrics(kind)
    if sm is None:  # only whether the run completed its own duration
        return Assessment(kind, "", run_metrics(trace, meta, meta["config"]["duration"]))
    claim = sm.claim(meta) if callable(sm.claim) else sm.claim
    metrics = sm.compute(trace, meta, variants=variants) if sm.variants is not None else sm.compute(trace, meta)
    return Assessment(kind, claim, metrics, sm.paper_figure)
