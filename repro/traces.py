"""``trace.csv`` and ``meta.json``: writing (atomically, deterministically) and reading.

The columns, units and meanings are those of shared/CONTRACT.md. Writing goes to a temporary
file in the same folder and is renamed into place, so an interrupted run never leaves a
half-written file where a good one was.
"""
from __future__ import annotations

import gzip
import io
import json
import os
import tempfile
import zlib
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from repro.errors import ConfigError, ReproError

FLOAT_FORMAT = "%.10g"

BASE_COLUMNS = (
    ["t", "com_x", "com_y", "com_z", "com_vx", "com_vy", "com_vz",
     "com_x_des", "com_y_des", "com_z_des", "com_vx_des",
     "grf_x", "grf_y", "grf_z", "zmp_x", "zmp_y", "zmp_x_des", "zmp_y_des",
     "torso_roll", "torso_pitch", "torso_yaw", "torso_roll_des", "torso_pitch_des", "torso_yaw_des",
     "base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy", "base_qz", "base_yaw"]
    + [f"{s}foot_{k}" for s in "lr" for k in ("x", "y", "z", "roll", "pitch", "yaw", "contact")]
    + ["swing_x_des", "swing_y_des", "swing_z_des", "push_x", "push_y", "push_z"]
)

UNITS = {
    "t": "s", "com": "m", "com_v": "m/s", "grf": "N (mean over the log period ending at t)",
    "push": "N (mean over the log period ending at t)", "zmp": "m", "torso": "rad", "base": "m / quaternion",
    "q_": "rad", "dq_": "rad/s", "tau_": "N m (commanded)",
}


def trace_columns(joint_names: list[str], extra: list[str] | None = None) -> list[str]:
    """The full column list of a trace for a robot with these actuated joints."""
    cols = list(BASE_COLUMNS)
    for prefix in ("q_", "dq_", "tau_"):
        cols += [prefix + n for n in joint_names]
    return cols + list(extra or [])


def atomic_write(path: Path, write: Callable[[str], None]) -> None:
    """Write ``path`` whole or not at all: ``write(tmp)`` fills a temporary file in the same folder,
    which then gets an ordinary file's permissions (0666 less the umask; mkstemp makes it private)
    and replaces ``path``. An interrupted write leaves ``path`` as it was and no temporary file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    try:
        write(tmp)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def atomic_write_all(items: list[tuple[Path, Callable[[str], None]]]) -> None:
    """``atomic_write`` for files that belong together (a run's trace and meta): every temporary file
    is written first, and only then are they renamed into place, so an earlier run's files are
    replaced only when all the new ones are complete. A failure leaves the old files and no temporary one."""
    temps: list[tuple[str, Path]] = []
    try:
        umask = os.umask(0)
        os.umask(umask)
        for path, write in items:
            path = Path(path)
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
            os.close(fd)
            temps.append((tmp, path))
            write(tmp)
            os.chmod(tmp, 0o666 & ~umask)
        for tmp, path in temps:
            os.replace(tmp, path)
    except BaseException:
        for tmp, _ in temps:
            if os.path.exists(tmp):
                os.unlink(tmp)
        raise


RUN_FILES = ("trace.csv", "meta.json")


def check_out_dir(out: str | Path, force: bool = False, run_files: tuple[str, ...] = RUN_FILES) -> Path:
    """The ``--out`` folder, checked before a run: not empty, not a file, makeable and writable, and not
    holding an earlier run's ``run_files`` unless ``force``. Raises ConfigError (exit 2), writes nothing."""
    text = str(out)
    if not text.strip():
        raise ConfigError("--out '': the output folder is empty; name a folder for the run's files")
    path = Path(text)
    if path.exists() and not path.is_dir():
        raise ConfigError(f"--out {path}: is a file, not a folder")
    probe = path
    while not probe.exists() and probe != probe.parent:
        probe = probe.parent
    if not probe.is_dir():
        raise ConfigError(f"--out {path}: cannot make a folder there: {probe} is a file")
    try:  # os.access says yes to root everywhere: try a file there (removed at once)
        with tempfile.TemporaryFile(dir=probe):
            pass
    except OSError as exc:
        raise ConfigError(f"--out {path}: cannot write in {probe}: {exc.strerror or exc}") from None
    earlier = [f for f in run_files if (path / f).exists()]
    if earlier and not force:
        raise ConfigError(f"--out {path}: holds an earlier run ({', '.join(earlier)}); give --force to replace it, "
                          "or another folder")
    return path


def csv_text(columns: list[str], rows: np.ndarray) -> str:
    """The CSV that pandas' ``to_csv(index=False, float_format=FLOAT_FORMAT)`` writes, 4 x faster.

    Every value through ``FLOAT_FORMAT``, NaN as an empty field, '\\n' line ends; column names
    needing quotes (a comma or a quote in them) go through pandas. tests/test_traces.py checks the
    bytes against pandas.
    """
    rows = np.asarray(rows, dtype=float).reshape(-1, len(columns))
    if any("," in c or '"' in c for c in columns):
        return pd.DataFrame(rows, columns=columns).to_csv(index=False, float_format=FLOAT_FORMAT)
    fmt = ",".join([FLOAT_FORMAT] * len(columns))
    return "\n".join([",".join(columns)] + [(fmt % tuple(r)).replace("nan", "") for r in rows.tolist()]) + "\n"


def write_trace(path: Path, columns: list[str], rows: np.ndarray) -> None:
    """Write rows (n x len(columns)) as CSV, floats with 10 significant digits (deterministic)."""
    text = csv_text(columns, rows)
    atomic_write(path, lambda tmp: Path(tmp).write_text(text))


def meta_text(meta: dict) -> str:
    return json.dumps(meta, indent=2, sort_keys=True, default=_json_default) + "\n"


def write_meta(path: Path, meta: dict) -> None:
    text = meta_text(meta)
    atomic_write(path, lambda tmp: Path(tmp).write_text(text))


def write_run(out: Path, columns: list[str], rows: np.ndarray, meta: dict) -> None:
    """``out/trace.csv`` and ``out/meta.json`` together (``atomic_write_all``): both new, or both as they were."""
    trace, meta_json = csv_text(columns, rows), meta_text(meta)
    atomic_write_all([(Path(out) / "trace.csv", lambda tmp: Path(tmp).write_text(trace)),
                      (Path(out) / "meta.json", lambda tmp: Path(tmp).write_text(meta_json))])


def _json_default(o):
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, Path):
        return str(o)
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")


class BadTrace(ReproError, ValueError):
    """A trace, reference or meta file that cannot be read whole: unreadable, corrupt, cut short or
    malformed (bad input, exit code 2). The message names the file and its first bad line."""


def _text(path: Path) -> str:
    """The file's text (gunzipped for ``.gz``); BadTrace when it cannot be read or decoded."""
    try:
        data = path.read_bytes()
        if path.suffix == ".gz":
            data = gzip.decompress(data)
        return data.decode("utf-8")
    except (OSError, EOFError, zlib.error, UnicodeDecodeError) as exc:
        what = "cut short" if isinstance(exc, EOFError) else (getattr(exc, "strerror", None) or str(exc) or type(exc).__name__)
        raise BadTrace(f"{path}: cannot be read ({what})") from None


def read_trace(path: Path) -> pd.DataFrame:
    """Read a trace.csv (or .csv.gz) strictly: the contract's base columns, every row whole and numeric.

    A file that does not end in a line end was cut mid-row; a row with another number of fields
    than the header, or a field that is not a number (empty is NaN), is malformed. Each raises
    BadTrace naming the file and the first bad line (line 1 is the header).
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: trace not found")
    text = _text(path)
    if not text.strip():
        raise BadTrace(f"{path}: empty, not a repro trace (no header)")
    lines = text.split("\n")
    header = lines[0].split(",")
    missing = [c for c in BASE_COLUMNS if c not in header]
    if missing:
        raise BadTrace(f"{path}: not a repro trace, missing columns {missing[:5]}")
    if not text.endswith("\n"):
        raise BadTrace(f"{path}: line {len(lines)}: cut short (the file ends mid-row, without a line end)")
    n = len(header) - 1
    for i, line in enumerate(lines[1:-1], start=2):
        if line.count(",") != n:
            raise BadTrace(f"{path}: line {i}: {line.count(',') + 1} fields, the header has {n + 1}")
    try:
        df = pd.read_csv(io.StringIO(text), dtype=float)
    except ValueError:  # a field that is not a number: find the first
        df = pd.read_csv(io.StringIO(text), dtype=str, keep_default_na=False)
        for col in df.columns:
            num = pd.to_numeric(df[col].str.strip().replace("", "nan"), errors="coerce")
            bad = num.isna() & ~df[col].str.strip().str.lower().isin(("", "nan"))
            if bad.any():
                i = int(np.flatnonzero(bad.to_numpy())[0])
                raise BadTrace(f"{path}: line {i + 2}: {col} = {df[col].iloc[i]!r}: not a number") from None
        raise BadTrace(f"{path}: not a numeric table") from None
    return df


def read_meta(path: Path) -> dict:
    """A run's meta.json; BadTrace naming the file when it is unreadable or not a JSON object."""
    path = Path(path)
    try:
        meta = json.loads(_text(path))
    except json.JSONDecodeError as exc:
        raise BadTrace(f"{path}: line {exc.lineno}: not valid JSON ({exc.msg})") from None
    if not isinstance(meta, dict):
        raise BadTrace(f"{path}: not a JSON object")
    return meta
