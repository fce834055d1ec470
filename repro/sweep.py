"""Running a grid of cells in parallel with Dask, resumably, into one results table.

``run_sweep`` is the library function behind ``repro sweep``. Layout of the output folder::

    DIR/sweep.json              what was swept (base config, grid, fixed overrides, seeds)
    DIR/results.csv, .parquet   one row per cell, sorted by the parameters
    DIR/cells/<cell id>/        trace.csv and meta.json of that cell (repro.run.run_config)

Cells run on a Dask ``LocalCluster`` (processes, one thread each) unless a scheduler address
is given, in which case the same tasks go to that cluster (its workers must have repro
installed and see DIR at the same path). A cell whose ``meta.json`` carries the same
``config_sha256``, written by the same repro sources (``source_sha256``: every ``repro/**/*.py``), is reused
without running (a cell run by other sources is run again); every cell writes its files atomically, so an
interrupted sweep loses only the cells that were running. A cell that raises is recorded with
``status = error`` and its message, and the others go on.
"""
from __future__ import annotations

import json
import logging
import os
import re
import signal
import threading
import time
import traceback
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np
import pandas as pd

from repro.assess import assess
from repro.control.custom import PAPER
from repro.config import Config
from repro.rendered import sources_digest
from repro.studies import Cell
from repro.traces import FLOAT_FORMAT, atomic_write, read_meta, read_trace

RUN_COLUMNS = ["cell_id", "status", "t_end", "fall_reason", "error"]
STATUSES = ("ok", "fell", "diverged", "error", "pending")
FINISHED = ("ok", "fell", "diverged")  # a run that produced its trace: reused on a rerun

# Generic metrics computed from any trace (units in the name's description).
GENERIC_METRICS = {
    "max_com_err_x": "m, max |com_x - com_x_des| where the reference is set",
    "max_com_err_y": "m, max |com_y - com_y_des|",
    "max_com_err_z": "m, max |com_z - com_z_des|",
    "rms_com_err_x": "m, RMS of com_x - com_x_des",
    "rms_com_err_y": "m, RMS of com_y - com_y_des",
    "rms_com_err_z": "m, RMS of com_z - com_z_des",
    "max_torso_pitch_err": "rad, max |torso_pitch - torso_pitch_des|",
    "zmp_nan_fraction": "1, fraction of rows without a measured ZMP (flight)",
    "mean_speed_x": "m/s, CoM x displacement over the run divided by its duration",
    "max_push": "N, largest |push| applied by the scenario",
    "survived": "1 when the run finished without a fall, else 0",
}


# --- metrics -----------------------------------------------------------------------------------
def generic_metrics(trace: pd.DataFrame, meta: dict) -> dict[str, float]:
    """Scenario-independent metrics of one trace (GENERIC_METRICS lists them with units)."""
    out: dict[str, float] = {}
    for axis in "xyz":
        err = (trace[f"com_{axis}"] - trace[f"com_{axis}_des"]).to_numpy(dtype=float)
        err = err[np.isfinite(err)]
        out[f"max_com_err_{axis}"] = float(np.abs(err).max()) if err.size else float("nan")
        out[f"rms_com_err_{axis}"] = float(np.sqrt(np.mean(err ** 2))) if err.size else float("nan")
    pitch = (trace["torso_pitch"] - trace["torso_pitch_des"]).to_numpy(dtype=float)
    pitch = pitch[np.isfinite(pitch)]
    out["max_torso_pitch_err"] = float(np.abs(pitch).max()) if pitch.size else float("nan")
    out["zmp_nan_fraction"] = float(trace["zmp_x"].isna().mean()) if len(trace) else float("nan")
    t = trace["t"].to_numpy(dtype=float)
    x = trace["com_x"].to_numpy(dtype=float)
    out["mean_speed_x"] = float((x[-1] - x[0]) / (t[-1] - t[0])) if len(t) > 1 and t[-1] > t[0] else float("nan")
    push = trace[["push_x", "push_y", "push_z"]].to_numpy(dtype=float)
    out["max_push"] = float(np.linalg.norm(push, axis=1).max()) if len(push) else 0.0
    out["survived"] = 1.0 if meta.get("status") == "ok" else 0.0
    return out


UNIT_SUFFIX = {"%": "pct", "": "", "1": ""}
VOLATILE_COLUMNS = ("wall_time_s",)  # differs between identical runs: kept in meta.json, not in results


def metric_column(name: str, unit: str) -> str:
    """A results column for one of repro.metrics' Metrics: its name in snake case, then its unit.

    ``("com_z RMS error / reference amplitude", "%")`` -> ``com_z_rms_error_reference_amplitude_pct``.
    """
    name = re.sub(r"\(.*?\)", "", name)  # "(status fell)": per-run detail, not part of the name
    words = re.sub(r"[^0-9a-zA-Z]+", "_", name).strip("_").lower()
    suffix = UNIT_SUFFIX.get(unit, re.sub(r"[^0-9a-zA-Z]+", "_", unit).strip("_").lower())
    return f"{words}_{suffix}" if suffix else words


def scenario_metrics(trace: pd.DataFrame, meta: dict) -> dict[str, Any]:
    """The scenario's own numbers from ``repro.assess.assess``, and its verdict."""
    assessment = assess(trace, meta)
    out: dict[str, Any] = {metric_column(m.name, m.unit): float(m.value) for m in assessment.metrics}
    for c in VOLATILE_COLUMNS:
        out.pop(c, None)
    out["verdict"] = assessment.verdict
    return out


# --- one cell ------------------------------------------------------------------------------------
def finished_meta(cell_dir: Path, sha256: str, controller: str | None = None,
                  sources: str | None = None) -> dict | None:
    """The cell's meta.json when it holds a finished run of this exact config and controller by these repro sources
    (``source_sha256``; a run that does not record them is run again), else None.

    ``controller``: the ``MODULE:NAME`` the run must have used (None: the paper's); runs written
    before meta.json recorded the controller count as the paper's. ``sources``: ``sources_digest()``, when the caller
    has it (a sweep reads the sources once for all its cells).
    """
    meta_path, trace_path = Path(cell_dir) / "meta.json", Path(cell_dir) / "trace.csv"
    if not (meta_path.is_file() and trace_path.is_file()):
        return None
    try:
        meta = read_meta(meta_path)
    except (OSError, ValueError):
        return None
    if meta.get("config_sha256") != sha256 or meta.get("status") not in FINISHED:
        return None
    if meta.get("controller", PAPER) != (controller or PAPER):
        return None
    if meta.get("source_sha256") != (sources or sources_digest()):  # a code change since: its results may differ
        return None
    return meta


def _row_from_files(cell_dir: Path, meta: dict) -> dict[str, Any]:
    """A finished cell's row: run status, generic metrics, then the scenario's (a failure there is noted)."""
    row = {"status": meta["status"], "t_end": meta["t_end"], "fall_reason": meta.get("fall_reason"), "error": None}
    trace = read_trace(cell_dir / "trace.csv")
    row.update(generic_metrics(trace, meta))
    try:
        row.update(scenario_metrics(trace, meta))
    except Exception as exc:  # a metrics bug must not lose the run: say so in the row
        row["error"] = f"repro.metrics failed: {type(exc).__name__}: {exc}"
    return row


def _error_row(message: str) -> dict[str, Any]:
    return {"status": "error", "t_end": float("nan"), "fall_reason": None, "error": message.splitlines()[0][:500]}


def run_cell(config: dict, cell_dir: str, sha256: str, force: bool = False, controller: str | None = None) -> dict[str, Any]:
    """Dask task: run one cell into ``cell_dir`` (or reuse it) and return its results row.

    ``controller``: ``MODULE:NAME`` of another controller (``repro.control.custom``), None the paper's.

    Never raises: an exception becomes ``status = error`` with its message, and the traceback
    is kept in ``cell_dir/error.txt``.
    """
    from repro.run import config_hash, run_config

    out = Path(cell_dir)
    try:
        cfg = Config.model_validate(config)
        if config_hash(cfg) != sha256:
            raise RuntimeError("config hash changed on the worker (different repro version?)")
        meta = None if force else finished_meta(out, sha256, controller)
        if meta is None:
            meta = run_config(cfg, out, controller=controller).meta
        (out / "error.txt").unlink(missing_ok=True)
        return _row_from_files(out, meta)
    except Exception as exc:
        message = f"{type(exc).__name__}: {exc}"
        try:
            out.mkdir(parents=True, exist_ok=True)
            (out / "error.txt").write_text(traceback.format_exc())
        except OSError:
            pass
        return _error_row(message)


# --- the results table -------------------------------------------------------------------------
def _param_value(v: Any) -> Any:
    return json.dumps(v) if isinstance(v, (list, dict)) else v


def results_table(cells: list[Cell], rows: dict[str, dict]) -> pd.DataFrame:
    """One row per cell (``pending`` where no result yet), sorted by the parameter columns."""
    records = []
    for cell in cells:
        row = rows.get(cell.id) or {"status": "pending", "t_end": float("nan"), "fall_reason": None, "error": None}
        rec = {k: _param_value(v) for k, v in cell.params.items()}
        rec["cell_id"] = cell.id
        rec.update(row)
        records.append(rec)
    params = list(cells[0].params) if cells else []
    df = pd.DataFrame.from_records(records)
    metric_cols = [c for c in GENERIC_METRICS if c in df.columns]
    metric_cols += sorted(c for c in df.columns if c not in params + RUN_COLUMNS + metric_cols)
    for c in metric_cols:  # numbers stay numbers (a NaN row must not turn a column into text)
        num = pd.to_numeric(df[c], errors="coerce")
        if num.notna().sum() == df[c].notna().sum():
            df[c] = num
    df = df.reindex(columns=params + RUN_COLUMNS + metric_cols)
    try:
        df = df.sort_values(params + ["cell_id"], kind="stable")
    except TypeError:  # mixed types in a parameter column: sort by its text
        df = df.sort_values(params + ["cell_id"], key=lambda s: s.astype(str), kind="stable")
    return df.reset_index(drop=True)


def write_results(out: Path, table: pd.DataFrame) -> list[Path]:
    """Write DIR/results.csv and DIR/results.parquet atomically."""
    csv, parquet = Path(out) / "results.csv", Path(out) / "results.parquet"
    atomic_write(csv, lambda tmp: table.to_csv(tmp, index=False, float_format=FLOAT_FORMAT))
    atomic_write(parquet, lambda tmp: table.to_parquet(tmp, index=False))
    return [csv, parquet]


def read_results(out: Path) -> pd.DataFrame:
    """Read DIR/results.csv and check it is a sweep's table."""
    path = Path(out) / "results.csv"
    if not path.is_file():
        raise FileNotFoundError(f"{path}: sweep results not found")
    df = pd.read_csv(path)
    missing = [c for c in RUN_COLUMNS if c not in df.columns]
    if missing:
        raise ValueError(f"{path}: not a sweep results table, missing columns {missing}")
    return df


def read_spec(out: Path) -> dict:
    """DIR/sweep.json (what was swept), or {} when absent."""
    path = Path(out) / "sweep.json"
    return json.loads(path.read_text()) if path.is_file() else {}


# --- the sweep -----------------------------------------------------------------------------------
@dataclass
class SweepResult:
    table: pd.DataFrame
    written: list[Path]
    n_reused: int
    n_run: int
    wall_time_s: float

    def counts(self) -> dict[str, int]:
        return {s: int((self.table["status"] == s).sum()) for s in STATUSES if (self.table["status"] == s).any()}


def open_client(scheduler: str | None, workers: int | None, n_tasks: int):
    """A Dask client: on ``scheduler`` when given, else on a new LocalCluster of processes.

    Returns (client, cluster) where cluster is None when the client joined an existing one.
    The LocalCluster has ``workers`` processes (default: the number of cores, at most
    ``n_tasks``), one thread each: the simulations are single-threaded Python.
    """
    from distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler), None
    n = max(1, min(workers or os.cpu_count() or 1, n_tasks))
    with _workers_ignore_sigint():
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0",
                               silence_logs=logging.CRITICAL)  # a cell's failure is its row's error; an interrupted
        # sweep's closing workers would log tracebacks at ERROR
    return Client(cluster), cluster


@contextmanager
def _workers_ignore_sigint():
    """Worker processes started within the block ignore SIGINT (they inherit it): a Ctrl-C on the
    process group then reaches only the sweep, which cancels the cells and says so in one line,
    instead of every worker printing its traceback."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


def run_sweep(cells: list[Cell], out: Path, spec: dict | None = None, *, workers: int | None = None,
              scheduler: str | None = None, client=None, force: bool = False,
              on_cell: Callable[[Cell, dict, bool], None] | None = None, controller: str | None = None) -> SweepResult:
    """Run every cell (reusing finished ones) and write DIR/results.csv and .parquet.

    ``client``: an open distributed.Client to use (else one is made from ``scheduler`` /
    ``workers`` by ``open_client`` and closed at the end). ``on_cell(cell, row, reused)`` is
    called once per cell as its result arrives. ``force`` reruns finished cells too. The table
    is written even when the sweep is interrupted (unfinished cells are ``pending``).
    ``controller``: ``MODULE:NAME`` run in every cell instead of the paper's controller; a
    finished cell of another controller is run again, not reused.
    """
    wall0 = time.perf_counter()
    out = Path(out).resolve()
    rows: dict[str, dict] = {}
    todo: list[Cell] = []
    sources = sources_digest()
    for cell in cells:
        cell_dir = out / "cells" / cell.id
        meta = None if force else finished_meta(cell_dir, cell.sha256, controller, sources)
        if meta is None:
            todo.append(cell)
            continue
        rows[cell.id] = _row_from_files(cell_dir, meta)
        if on_cell is not None:
            on_cell(cell, rows[cell.id], True)
    own_client = cluster = None
    if todo and client is None:  # before writing anything: an unreachable scheduler leaves DIR as it was
        own_client, cluster = open_client(scheduler, workers, len(todo))
        client = own_client
    (out / "cells").mkdir(parents=True, exist_ok=True)
    if spec is not None:
        atomic_write(out / "sweep.json", lambda tmp: Path(tmp).write_text(json.dumps(spec, indent=2, sort_keys=True) + "\n"))
    futures: dict = {}
    try:
        if todo:
            from distributed import as_completed

            for cell in todo:
                fut = client.submit(run_cell, cell.config.model_dump(mode="json"), str(out / "cells" / cell.id),
                                    cell.sha256, force, controller, key=f"cell-{cell.id}-{time.time_ns()}", pure=False)
                futures[fut] = cell
            for fut in as_completed(futures):
                cell = futures[fut]
                try:
                    row = fut.result()
                except Exception as exc:  # the worker died (KilledWorker) or the task could not run
                    row = _error_row(f"{type(exc).__name__}: {exc}")
                rows[cell.id] = row
                if on_cell is not None:
                    on_cell(cell, row, False)
    finally:
        pending = [f for f in futures if not f.done()]
        if pending:
            client.cancel(pending)
        if own_client is not None:
            own_client.close()
        if cluster is not None:
            cluster.close()
        table = results_table(cells, rows)
        written = write_results(out, table)
    return SweepResult(table, written, len(cells) - len(todo), len(todo), time.perf_counter() - wall0)
