"""`repro check RUN`: the paper figure's claims table, the sanity checks and the verdict for any run.

The same ``repro.metrics.assess`` that writes REPORT.md, on a run folder of the user's: a config
of a paper figure with any overrides (``repro run configs/squat.yaml --out DIR --set ...``). A
claim that needs other runs of the same config (Fig. 12 asks the same gait for other speeds,
``repro.metrics.variant_runs``) reads them from the folders ``RUN+NAME`` beside the run, the
names ``repro reproduce-all`` gives them; one that is missing fails its claim, and the command
says how to make it.

``passed`` is True when every claim holds (for a project experiment, every criterion that is not
a sanity check), so a parameter study can ask "does Fig. 7 still reproduce with this gain?"
from the exit code.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

from repro.errors import ConfigError
from repro.assess import assess, variant_runs
from repro.metrics import Assessment, Metric
from repro.traces import read_meta, read_trace


@dataclass
class CheckResult:
    run: Path
    assessment: Assessment
    missing: dict[str, list[str]]  # variant runs not found: name -> their --set overrides
    meta: dict | None = None

    @property
    def claims(self) -> list[Metric]:
        """The criteria that are not sanity checks (a project experiment's too, though they make no paper verdict)."""
        return self.assessment.claims

    @property
    def passed(self) -> bool:
        return bool(self.claims) and all(m.passed for m in self.claims)


def check_run(run_dir: Path) -> CheckResult:
    """Assess the run in ``run_dir`` (trace.csv, meta.json) with its variant runs ``run_dir+NAME`` if present.

    Raises ConfigError (bad input) when the folder holds no readable run.
    """
    run_dir = Path(run_dir)
    for f in ("trace.csv", "meta.json"):
        if not (run_dir / f).is_file():
            raise ConfigError(f"{run_dir / f}: not found (make a run with `repro run CONFIG --out {run_dir}`)")
    meta = read_meta(run_dir / "meta.json")
    if not isinstance(meta.get("config"), dict) or "scenario" not in meta["config"]:
        raise ConfigError(f"{run_dir / 'meta.json'}: no resolved config in it: not a meta.json of repro run")
    trace = read_trace(run_dir / "trace.csv")
    variants, missing = {}, {}
    for name, overrides in variant_runs(meta["config"]).items():
        other = run_dir.parent / f"{run_dir.name}+{name}"
        if (other / "trace.csv").is_file() and (other / "meta.json").is_file():
            variants[name] = (read_trace(other / "trace.csv"), read_meta(other / "meta.json"))
        else:
            missing[name] = overrides
    return CheckResult(run_dir, assess(trace, meta, variants), missing, meta)


def _table(title: str, metrics: list[Metric]) -> list[str]:
    rows = [(m.name, m.value_text(), m.criterion, {True: "yes", False: "NO", None: ""}[m.passed], m.note) for m in metrics]
    if not rows:
        return []
    head = (title, "value", "criterion", "met", "note")
    width = [max(len(r[i]) for r in rows + [head]) for i in range(4)]
    fmt = "  ".join(f"{{:{w}}}" for w in width) + "  {}"
    return [fmt.format(*head).rstrip(), *(fmt.format(*r).rstrip() for r in rows), ""]


def render(res: CheckResult, config_hint: str = "CONFIG") -> str:
    """The claims table, the sanity checks apart, the other numbers, and the verdict line (plain text)."""
    a, meta = res.assessment, res.meta or {}
    name = (meta.get("config") or {}).get("name", a.scenario)
    lines = [f"{res.run}: a run of {name} (scenario {a.scenario}), status {meta.get('status')} at t = {meta.get('t_end'):g} s"
             + (f" ({meta['fall_reason']})" if meta.get("fall_reason") else ""), ""]
    if a.claim:
        lines += [("paper's claim: " if a.paper_figure else "what is measured: ") + a.claim, ""]
    lines += _table("claim" if a.paper_figure else "measured", res.claims)
    lines += _table("sanity check (not counted)", a.sanity_checks)
    lines += _table("other numbers", [m for m in a.metrics if m.passed is None and not m.volatile])
    for name, overrides in res.missing.items():
        lines.append(f"missing: the claim run {res.run.name}+{name}; make it with `repro run {config_hint} "
                     f"--out {res.run}+{name} " + " ".join(f"--set {o}" for o in overrides) + "` (and your other --set)")
    held = sum(bool(m.passed) for m in res.claims)
    if a.paper_figure:
        lines.append(f"verdict: {a.verdict} ({held} of {len(res.claims)} claims hold)")
    else:
        lines.append(f"no paper verdict (a project experiment): {held} of {len(res.claims)} criteria hold")
    return "\n".join(lines)


def as_json(res: CheckResult) -> dict:
    def rows(ms):
        return [{"name": m.name, "value": float(m.value) if math.isfinite(float(m.value)) else None, "unit": m.unit,
                 "criterion": m.criterion, "met": m.passed, "note": m.note} for m in ms]

    a = res.assessment
    return {"run": str(res.run), "scenario": a.scenario, "paper_figure": a.paper_figure, "claim": a.claim,
            "verdict": a.verdict, "passed": res.passed, "claims": rows(res.claims), "sanity_checks": rows(a.sanity_checks),
            "other": rows([m for m in a.metrics if m.passed is None and not m.volatile]),
            "missing_runs": {k: v for k, v in res.missing.items()}}


def write_json(res: CheckResult, path: Path) -> None:
    from repro.traces import atomic_write

    text = json.dumps(as_json(res), indent=2, sort_keys=True, allow_nan=False) + "\n"
    atomic_write(Path(path), lambda tmp: Path(tmp).write_text(text))
