"""Stored reference traces and the regression check against them (`repro regress`).

A reference is ``data/reference/<config name>.csv.gz``: the config's full run, decimated to
``REFERENCE_PERIOD`` (100 Hz), with ``<config name>.json`` beside it saying how it was made. It
is written only by ``update_reference`` (``repro regress NAME --update``), atomically, and
deterministically (same trace, same bytes). ``regress`` reruns the config and compares it with
the reference column by column, each column with the tolerance ``data/reference/tolerances.yaml``
states and explains; a mismatch raises ``TraceMismatch`` whose message lists readable lines
(what, actual, expected, tolerance, when), worst first.
"""
from __future__ import annotations

import fnmatch
import gzip
import io
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from repro.config import yaml_load
from repro.errors import ConfigError, ReproError, TraceMismatch
from repro.traces import FLOAT_FORMAT, atomic_write, read_meta, read_trace

REPO_ROOT = Path(__file__).resolve().parent.parent
REFERENCE_DIR = REPO_ROOT / "data" / "reference"
CONFIG_DIR = REPO_ROOT / "configs"
REFERENCE_PERIOD = 0.01  # s: references keep one row per 10 ms (100 Hz)
TIME_DECIMALS = 6  # rows are matched on t rounded to 1 us
MAX_LINES = 10  # mismatching columns listed in a message
# roll-pitch-yaw angles (rad, each in (-pi, pi]): +pi and -pi are one orientation, so their deviation is taken
# modulo 2 pi (a sole's yaw of 3.1415 against -3.1415 is 0.0002 rad apart, not 6.28); joint angles q_* are not
# wrapped (their limits keep them inside (-pi, pi), and a joint that turned a whole revolution has moved)
ANGLE_COLUMNS = ("torso_roll", "torso_pitch", "torso_yaw", "torso_*_des", "base_yaw", "?foot_roll", "?foot_pitch",
                 "?foot_yaw")


class ReferenceMissing(ReproError):
    """No stored reference for a config (exit code 2): make one with ``repro regress NAME --update``."""


# --- tolerances ------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Tolerance:
    pattern: str  # fnmatch pattern of column names
    tolerance: float  # max |actual - expected|, in ``unit``
    unit: str
    reason: str


def load_tolerances(path: Path | None = None) -> list[Tolerance]:
    """The ordered tolerance table of ``tolerances.yaml`` (first matching pattern wins)."""
    path = Path(path) if path is not None else REFERENCE_DIR / "tolerances.yaml"
    if not path.is_file():
        raise ConfigError(f"{path}: tolerance file not found")
    raw = yaml_load(path.read_text())
    if not isinstance(raw, dict) or not isinstance(raw.get("columns"), list):
        raise ConfigError(f"{path}: expected a mapping with a list 'columns'")
    out = []
    for i, e in enumerate(raw["columns"]):
        keys = ("pattern", "tolerance", "unit", "reason")
        if not isinstance(e, dict) or any(k not in e for k in keys):
            raise ConfigError(f"{path}: columns[{i}]: needs {', '.join(keys)}")
        tol = e["tolerance"]
        if not isinstance(tol, (int, float)) or not tol >= 0:
            raise ConfigError(f"{path}: columns[{i}] ({e['pattern']}): tolerance = {tol!r}: must be a number >= 0")
        if not str(e["reason"]).strip():
            raise ConfigError(f"{path}: columns[{i}] ({e['pattern']}): reason is empty")
        out.append(Tolerance(str(e["pattern"]), float(tol), str(e["unit"]), str(e["reason"])))
    return out


def tolerance_for(column: str, tolerances: list[Tolerance]) -> Tolerance:
    for t in tolerances:
        if fnmatch.fnmatchcase(column, t.pattern):
            return t
    raise ConfigError(f"tolerances.yaml: no pattern matches column {column!r}; add one with its reason")


# --- references ------------------------------------------------------------------------------------
def reference_path(name: str, reference_dir: Path | None = None) -> Path:
    return Path(reference_dir or REFERENCE_DIR) / f"{name}.csv.gz"


def decimate(trace: pd.DataFrame, period: float = REFERENCE_PERIOD) -> pd.DataFrame:
    """The rows whose time is a multiple of ``period`` (s), to within 1 us."""
    k = trace.t / period
    keep = (k - k.round()).abs() * period < 10 ** -TIME_DECIMALS
    return trace[keep].reset_index(drop=True)


def read_reference(name: str, reference_dir: Path | None = None) -> pd.DataFrame:
    path = reference_path(name, reference_dir)
    if not path.is_file():
        raise ReferenceMissing(f"{path}: no reference trace for {name!r}; make one deliberately with "
                               f"`repro regress {name} --update`")
    return read_trace(path)  # strict: an unreadable, corrupt, cut or column-less reference is BadTrace (exit 2)


def reference_info(name: str, reference_dir: Path | None = None) -> dict:
    """How a reference was made (its ``.json`` beside it), or {} when there is none."""
    p = reference_path(name, reference_dir).with_suffix("").with_suffix(".json")
    return read_meta(p) if p.is_file() else {}


def _write_reference(name: str, trace: pd.DataFrame, meta: dict, reference_dir: Path | None) -> Path:
    """Write the decimated trace and its provenance; only ``update_reference`` calls this."""
    path = reference_path(name, reference_dir)
    ref = decimate(trace)
    buf = io.StringIO()
    ref.to_csv(buf, index=False, float_format=FLOAT_FORMAT, lineterminator="\n")
    atomic_write(path, lambda tmp: Path(tmp).write_bytes(gzip.compress(buf.getvalue().encode(), compresslevel=9, mtime=0)))
    info = {
        "made_by": f"repro regress {name} --update",
        "period_s": REFERENCE_PERIOD, "rows": len(ref),
        **{k: meta.get(k) for k in ("status", "t_end", "fall_reason", "config", "config_sha256", "model", "git_commit", "versions")},
    }
    atomic_write(path.with_suffix("").with_suffix(".json"), lambda tmp: Path(tmp).write_text(json.dumps(info, indent=2, sort_keys=True) + "\n"))
    return path


# --- comparison ------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Deviation:
    """The largest |actual - expected| of one column over the compared rows."""

    column: str
    actual: float
    expected: float
    deviation: float
    t: float
    tolerance: Tolerance

    @property
    def ratio(self) -> float:
        if self.deviation == 0:
            return 0.0
        return self.deviation / self.tolerance.tolerance if self.tolerance.tolerance > 0 else float("inf")

    @property
    def ok(self) -> bool:
        return self.deviation <= self.tolerance.tolerance

    def line(self) -> str:
        u = self.tolerance.unit
        u = "" if u == "1" else f" {u}"
        rel = ">" if not self.ok else "<="
        return (f"{self.column}: actual {self.actual:.6g}{u}, expected {self.expected:.6g}{u} at t = {self.t:.3f} s: "
                f"|diff| {self.deviation:.3g}{u} {rel} tolerance {self.tolerance.tolerance:g}{u} ({self.tolerance.reason})")


@dataclass
class Comparison:
    name: str
    reference: str  # where the reference came from (for messages)
    t_from: float
    t_to: float
    deviations: list[Deviation] = field(default_factory=list)  # worst (largest ratio) first
    problems: list[str] = field(default_factory=list)  # structural mismatches (missing rows/columns)
    notes: list[str] = field(default_factory=list)  # informational

    @property
    def failures(self) -> list[Deviation]:
        return [d for d in self.deviations if not d.ok]

    @property
    def ok(self) -> bool:
        return not self.problems and not self.failures

    @property
    def worst(self) -> Deviation | None:
        return self.deviations[0] if self.deviations else None

    def lines(self) -> list[str]:
        span = f"t = {self.t_from:g}-{self.t_to:g} s"
        n = len(self.deviations)
        out = []
        if self.ok:
            out.append(f"{self.name}: all {n} columns within tolerance of {self.reference} over {span}")
            if self.worst is not None and self.worst.deviation == 0:
                out[-1] += " (identical)"
            elif self.worst is not None:
                out.append(f"  closest to its tolerance: {self.worst.line()}")
        else:
            out.append(f"{self.name}: differs from {self.reference} over {span}: "
                       f"{len(self.failures)} of {n} columns outside tolerance" + (f", {len(self.problems)} structural" if self.problems else ""))
            out += [f"  {p}" for p in self.problems]
            out += [f"  {d.line()}" for d in self.failures[:MAX_LINES]]
            if len(self.failures) > MAX_LINES:
                out.append(f"  ... and {len(self.failures) - MAX_LINES} more columns")
        out += [f"  note: {m}" for m in self.notes]
        return out


def _key(t: pd.Series) -> pd.Series:
    return t.round(TIME_DECIMALS)


def compare(actual: pd.DataFrame, reference: pd.DataFrame, tolerances: list[Tolerance], name: str = "trace",
            reference_name: str = "the reference", until: float | None = None) -> Comparison:
    """Compare ``actual`` with ``reference`` on the reference's rows with t <= ``until`` (s; all when None).

    Rows are matched on t (to 1 us). Per column, the deviation is max |actual - expected| (for the
    roll-pitch-yaw columns of ``ANGLE_COLUMNS`` taken modulo 2 pi); NaN matches NaN only. Structural problems: reference rows missing from ``actual`` (e.g. a run
    that fell earlier), a reference that ends before the compared span (``actual``'s rows up to
    ``until``), and columns in one of them only.
    """
    ref = reference if until is None else reference[reference.t <= until + 10 ** -TIME_DECIMALS]
    cmp = Comparison(name, reference_name, float(ref.t.iloc[0]) if len(ref) else 0.0, float(ref.t.iloc[-1]) if len(ref) else 0.0)
    if not len(ref):
        cmp.problems.append("the reference has no rows in the compared span")
        return cmp
    act = actual.set_index(_key(actual.t).to_numpy())
    act = act[~act.index.duplicated()]
    keys = _key(ref.t)
    present = keys.isin(act.index)
    if not present.all():
        first = float(ref.t[~present].iloc[0])
        cmp.problems.append(f"t: actual trace has no row at t = {first:.3f} s (it ends at {float(actual.t.iloc[-1]):.3f} s); "
                            f"the reference goes on to {cmp.t_to:.3f} s")
    span_end = float(actual.t.iloc[-1]) if until is None or not len(actual) else min(until, float(actual.t.iloc[-1]))
    ref_end = float(reference.t.iloc[-1])
    if span_end > ref_end + REFERENCE_PERIOD + 10 ** -TIME_DECIMALS:  # a reference cut short is no evidence
        cmp.problems.append(f"t: the reference ends at t = {ref_end:.3f} s, before the compared span "
                            f"(to {span_end:.3f} s)")
    ref = ref[present.to_numpy()]
    act = act.loc[_key(ref.t).to_numpy()]
    missing = [c for c in ref.columns if c not in act.columns]
    if missing:
        cmp.problems.append(f"columns missing from the actual trace: {', '.join(missing[:8])}" + (" ..." if len(missing) > 8 else ""))
    extra = [c for c in actual.columns if c not in ref.columns]
    if extra:
        cmp.problems.append(f"columns not in the reference: {', '.join(extra[:8])}" + (" ..." if len(extra) > 8 else ""))
    t = ref.t.to_numpy()
    for col in ref.columns:
        if col in missing:
            continue
        tol = tolerance_for(col, tolerances)
        e = ref[col].to_numpy(dtype=float)
        a = act[col].to_numpy(dtype=float)
        nan_e, nan_a = np.isnan(e), np.isnan(a)
        diff = a - e
        if any(fnmatch.fnmatchcase(col, pat) for pat in ANGLE_COLUMNS):
            diff = np.remainder(diff + np.pi, 2 * np.pi) - np.pi
        d = np.where(nan_e & nan_a, 0.0, np.abs(diff))
        d[nan_e != nan_a] = np.inf
        if not len(d):
            continue
        i = int(np.argmax(d))
        cmp.deviations.append(Deviation(col, float(a[i]), float(e[i]), float(d[i]), float(t[i]), tol))
    cmp.deviations.sort(key=lambda x: (-x.ratio, x.column))
    return cmp


def check(cmp: Comparison) -> Comparison:
    """Raise TraceMismatch (its message: the comparison's lines) unless the comparison passed."""
    if not cmp.ok:
        raise TraceMismatch("\n".join(cmp.lines()))
    return cmp


# --- the two commands ------------------------------------------------------------------------------
def _rerun(name: str, config_dir: Path, runs_dir: Path, duration: float | None, progress=None):
    from repro.config import load_config
    from repro.run import run_config

    path = Path(config_dir) / f"{name}.yaml"
    cfg = load_config(path, [f"duration={duration}"] if duration is not None else [])
    out = Path(runs_dir) / name
    res = run_config(cfg, out, progress=progress)
    return out, res


def compare_run(name: str, run_dir: Path, reference_dir: Path | None = None, until: float | None = None,
                tolerances: list[Tolerance] | None = None) -> Comparison:
    """Compare an existing run folder with the stored reference of ``name`` (no simulation)."""
    reference = read_reference(name, reference_dir)
    tols = tolerances if tolerances is not None else load_tolerances(Path(reference_dir or REFERENCE_DIR) / "tolerances.yaml")
    trace, meta = read_trace(Path(run_dir) / "trace.csv"), read_meta(Path(run_dir) / "meta.json")
    path = reference_path(name, reference_dir)
    shown = path.relative_to(REPO_ROOT) if path.is_relative_to(REPO_ROOT) else path
    cmp = compare(trace, reference, tols, name, str(shown), until)
    info = reference_info(name, reference_dir)
    if info.get("config_sha256") and info["config_sha256"] != meta.get("config_sha256") and until is None:
        changed = config_changes(info.get("config"), meta.get("config"))
        if changed is None:
            cmp.notes.append("the resolved config differs from the one the reference was made with")
        elif changed:
            cmp.notes.append("the config differs from the one the reference was made with: " + "; ".join(changed[:6])
                             + (" ..." if len(changed) > 6 else ""))
    if info.get("git_commit") and not cmp.ok:
        cmp.notes.append(f"reference made at commit {info['git_commit'][:10]} with `{info.get('made_by', '?')}`")
    return cmp


def config_changes(reference: dict | None, actual: dict | None, where: str = "") -> list[str] | None:
    """The keys whose values differ between the reference's resolved config and the run's ("key: old -> new").

    A key the reference's config does not have is a field added to the schema since, at its default: not
    a change. None when the reference does not record its config (made before it did).
    """
    if reference is None or actual is None:
        return None
    out = []
    for key, old in reference.items():
        path = f"{where}{key}"
        new = actual.get(key, "(removed)") if isinstance(actual, dict) else "(removed)"
        if isinstance(old, dict) and isinstance(new, dict):
            out += config_changes(old, new, path + ".")
        elif old != new and key != "name":
            out.append(f"{path}: {old!r} -> {new!r}")
    return out


def _runs_folder(runs_dir: Path | None):
    """``runs_dir``, or a temporary folder removed afterwards: a rerun never writes into the repository by default."""
    import contextlib
    import tempfile

    if runs_dir is not None:
        return contextlib.nullcontext(Path(runs_dir))
    return tempfile.TemporaryDirectory(prefix="repro-regress-")


def regress(name: str, reference_dir: Path | None = None, config_dir: Path | None = None, runs_dir: Path | None = None,
            duration: float | None = None, progress=None) -> Comparison:
    """Rerun ``configs/NAME.yaml`` (for ``duration`` s, default its own) and check it against its reference.

    Raises ReferenceMissing before simulating when there is no reference, TraceMismatch on a
    mismatch; returns the passing Comparison otherwise.
    """
    read_reference(name, reference_dir)  # fail fast, before a long run
    load_tolerances(Path(reference_dir or REFERENCE_DIR) / "tolerances.yaml")
    with _runs_folder(runs_dir) as runs:
        out, _ = _rerun(name, Path(config_dir or CONFIG_DIR), Path(runs), duration, progress)
        return check(compare_run(name, out, reference_dir, until=duration))


def update_reference(name: str, reference_dir: Path | None = None, config_dir: Path | None = None,
                     runs_dir: Path | None = None, progress=None) -> tuple[Path, Comparison | None, dict]:
    """Rerun ``configs/NAME.yaml`` for its full duration and store it as the new reference.

    The deliberate act behind ``repro regress NAME --update``, the only writer of references.
    Returns the path written, the comparison of the new run with the reference it replaced (None
    when there was none) and the run's meta.
    """
    tols = load_tolerances(Path(reference_dir or REFERENCE_DIR) / "tolerances.yaml")
    with _runs_folder(runs_dir) as runs:
        out, _ = _rerun(name, Path(config_dir or CONFIG_DIR), Path(runs), None, progress)
        trace, meta = read_trace(out / "trace.csv"), read_meta(out / "meta.json")
        for col in trace.columns:
            tolerance_for(col, tols)  # every stored column must have a stated tolerance
        old = None
        if reference_path(name, reference_dir).is_file():
            old = compare_run(name, out, reference_dir, tolerances=tols)
    return _write_reference(name, trace, meta, reference_dir), old, meta
