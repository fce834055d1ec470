"""The one decorator of repro's compiled kernels, and numba's on-disk cache keyed on their sources.

``njit`` is ``numba.njit(cache=True, error_model="numpy")``: division by zero gives inf or NaN as
numpy's does. The kernels live in their layers' modules (repro/control/*.py) and the compiled loop's
in repro/fast/*.py; a compiled function inlines the kernels it calls, but numba keys a function's
cache entry only on its own file, so a caller would keep an old copy of a kernel edited in another
file. The cache therefore lives in a folder named after the SHA-256 of every source file that holds
compiled code (``source_files``: every ``repro/**/*.py`` that imports numba or this module, i.e. the
controller's kernels in repro/control, the compiled loop's in repro/fast, the contact law and the
energy book in repro/sim, the trace row) and of the versions of Python, numba, llvmlite and numpy:
any edit of one compiles all afresh.

The folders sit in the user's cache, ``~/.cache/repro/numba`` (``$XDG_CACHE_HOME/repro/numba``;
``NUMBA_CACHE_DIR``, when set, instead), and inside a folder each file's entries sit under its path in
the package (``_PackageLocator``; numba's own locator names them after the absolute path): so every
checkout of the same sources on this machine, a fresh clone or a worktree, loads the code one of them
compiled (numba also checks each file's SHA-256 on load). The 20 most recently written folders are
kept (``prune``). ``REPRO_NUMBA_CACHE_KEYED=0`` (``repro.mutations``, which drops the stale entries
itself) uses ``NUMBA_CACHE_DIR`` unkeyed, with numba's own locator. This module must be imported
before any kernel is defined (every module with kernels imports ``njit`` from here), since numba reads
the folder when it decorates.
"""
from __future__ import annotations

import hashlib
import os
import re
import shutil
import sys
import time
from pathlib import Path

import llvmlite
import numba
import numpy as np
from numba.core import caching
from numba.core import types
from numba.core.registry import CPUDispatcher
from numba.extending import intrinsic

PACKAGE = Path(__file__).resolve().parent
_COMPILED = re.compile(rb"^\s*(import|from)\s+(numba|repro\.jit)\b", re.MULTILINE)  # a file that may hold kernels


def source_files(package: Path | None = None) -> list[Path]:
    """The files whose sources key the cache (those importing numba or ``repro.jit``, this one included), sorted."""
    package = PACKAGE if package is None else package
    return sorted(f for f in package.rglob("*.py") if "__pycache__" not in f.parts and _COMPILED.search(f.read_bytes()))


KEEP = 20  # cache folders (source versions) kept by ``prune``


def source_key(package: Path | None = None) -> str:
    """SHA-256 (hex, 16 digits) of the paths and bytes of ``source_files(package)`` and of the compiler's versions."""
    package = PACKAGE if package is None else package
    digest = hashlib.sha256(f"{sys.version_info[:3]} numba {numba.__version__} llvmlite {llvmlite.__version__} "
                            f"numpy {np.__version__}\0".encode())
    for f in source_files(package):
        digest.update(f.relative_to(package).as_posix().encode() + b"\0" + f.read_bytes())
    return digest.hexdigest()[:16]


def keyed() -> bool:
    return os.environ.get("REPRO_NUMBA_CACHE_KEYED", "1") != "0"


def cache_base() -> str:
    """Where the cache folders go: ``NUMBA_CACHE_DIR``, else the user's cache (see the module docstring), else (not
    writable) the package's own ``fast/__pycache__``."""
    if os.environ.get("NUMBA_CACHE_DIR"):
        return os.environ["NUMBA_CACHE_DIR"]
    user = os.path.join(os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache"), "repro", "numba")
    try:
        os.makedirs(user, exist_ok=True)
        if os.access(user, os.W_OK):
            return user
    except OSError:
        pass
    return str(PACKAGE / "fast" / "__pycache__")


def cache_dir() -> str:
    """The cache folder of this source tree (see the module docstring)."""
    return os.path.join(cache_base(), f"numba-{source_key()}") if keyed() else cache_base()


def prune(base: str, keep: int = KEEP, min_age_s: float = 86400.0) -> list[str]:
    """Remove the ``numba-*`` folders in ``base`` beyond the ``keep`` most recently written, if older than a day
    (a folder in use by a running process is younger); returns the removed paths."""
    try:
        folders = sorted((e for e in os.scandir(base) if e.is_dir() and e.name.startswith("numba-")),
                         key=lambda e: e.stat().st_mtime, reverse=True)
    except OSError:
        return []
    removed = []
    for e in folders[keep:]:
        if time.time() - e.stat().st_mtime > min_age_s:
            shutil.rmtree(e.path, ignore_errors=True)
            removed.append(e.path)
    return removed


class _PackageLocator(caching.UserProvidedCacheLocator):
    """numba's locator for repro's files: a file's entries under its path in the package, not its absolute path.

    The folder is keyed on the sources (``cache_dir``), so the same relative path means the same file in every
    checkout; numba's own locator (``UserProvidedCacheLocator``) names the entries after the absolute path, so a
    fresh clone would compile everything again.
    """

    def __init__(self, py_func, py_file):
        super().__init__(py_func, py_file)
        self._cache_path = os.path.join(numba.config.CACHE_DIR, "repro",
                                        *Path(py_file).resolve().parent.relative_to(PACKAGE).parts)

    @classmethod
    def from_function(cls, py_func, py_file):
        if not keyed() or not Path(py_file).resolve().is_relative_to(PACKAGE):
            return None
        return super().from_function(py_func, py_file)


numba.config.CACHE_DIR = cache_dir()
if keyed():
    if _PackageLocator not in caching.CacheImpl._locator_classes:
        caching.CacheImpl._locator_classes = [_PackageLocator, *caching.CacheImpl._locator_classes]
    prune(cache_base())


class _Dispatcher(CPUDispatcher):
    """numba's CPU dispatcher, typing a call from compiled code on its arguments' plain types.

    numba types a constant argument (a module-level int such as ``F_T``, a literal ``0`` or ``True``) as its
    literal value, and a call from compiled code with a new literal compiles a new specialization: the compiled
    loop's block views were compiled 64 times over, ``kinematics`` and ``_sense`` twice, for a third of the cold
    compile (docs/performance.md, "Compile time"). Each kernel here has one specialization per argument type;
    none reads a literal's value.
    """

    def get_call_template(self, args, kws):
        return super().get_call_template(tuple(types.unliteral(a) for a in args),
                                         {k: types.unliteral(v) for k, v in kws.items()})


def njit(fn=None, **options):
    """``numba.njit(cache=True, error_model="numpy", **options)`` with ``_Dispatcher``'s typing of calls."""
    options = {"cache": True, "error_model": "numpy", **options}

    def wrap(f):
        dispatcher = numba.njit(**options)(f)
        dispatcher.__class__ = _Dispatcher
        return dispatcher

    return wrap if fn is None else wrap(fn)


@njit
def py_max(a, b):
    """Python's max(a, b) of two floats in compiled code: b only when b > a (a NaN a is kept, a NaN b is not taken);
    numba's max differs on NaNs and signed zeros."""
    return b if b > a else a


@njit
def py_min(a, b):
    """Python's min(a, b) of two floats in compiled code: b only when b < a."""
    return b if b < a else a


@intrinsic
def fma(typingctx, a, b, c):
    """a b + c with one rounding (LLVM's ``llvm.fma.f64``: the CPU's fused multiply-add, or libm's exact one),
    for compiled code that must give the bits of a BLAS kernel that sums its products so
    (``repro.control.rotations.body_points_into``)."""
    from llvmlite import ir

    sig = types.float64(types.float64, types.float64, types.float64)

    def codegen(context, builder, signature, args):
        d = ir.DoubleType()
        fn = builder.module.declare_intrinsic("llvm.fma", [d], ir.FunctionType(d, [d, d, d]))
        return builder.call(fn, [context.cast(builder, v, t, types.float64) for v, t in zip(args, signature.args)])

    return sig, codegen
