"""The one decorator of repro's compiled kernels, and numba's on-disk cache keyed on their sources.

``njit`` is ``numba.njit(cache=True, error_model="numpy")``: division by zero gives inf or NaN as
numpy's does. The kernels live in their layers' modules (repro/control/*.py) and the compiled loop's
in repro/fast/*.py; a compiled function inlines the kernels it calls, but numba keys a function's
cache entry only on its own file, so a caller would keep an old copy of a kernel edited in another
file. The cache therefore lives in a folder named after the SHA-256 of every source file that holds
compiled code (``source_files``: every ``repro/**/*.py`` that imports numba or this module, i.e. the
controller's kernels in repro/control, the compiled loop's in repro/fast, the contact law and the
energy book in repro/sim, the trace row): any edit of one compiles all afresh. ``NUMBA_CACHE_DIR``, when set,
holds those folders; ``REPRO_NUMBA_CACHE_KEYED=0`` (``repro.mutations``, which drops the stale
entries itself) uses it unkeyed. This module must be imported before any kernel is defined (every
module with kernels imports ``njit`` from here), since numba reads the folder when it decorates.
"""
from __future__ import annotations

import hashlib
import os
import re
from pathlib import Path

import numba
from numba.core import types
from numba.core.registry import CPUDispatcher

PACKAGE = Path(__file__).resolve().parent
_COMPILED = re.compile(rb"^\s*(import|from)\s+(numba|repro\.jit)\b", re.MULTILINE)  # a file that may hold kernels


def source_files(package: Path | None = None) -> list[Path]:
    """The files whose sources key the cache (those importing numba or ``repro.jit``, this one included), sorted."""
    package = PACKAGE if package is None else package
    return sorted(f for f in package.rglob("*.py") if "__pycache__" not in f.parts and _COMPILED.search(f.read_bytes()))


def source_key(package: Path | None = None) -> str:
    """SHA-256 (hex, 16 digits) of the paths and bytes of ``source_files(package)``."""
    package = PACKAGE if package is None else package
    digest = hashlib.sha256()
    for f in source_files(package):
        digest.update(f.relative_to(package).as_posix().encode() + b"\0" + f.read_bytes())
    return digest.hexdigest()[:16]


def cache_dir() -> str:
    """The cache folder of this source tree (see the module docstring)."""
    base = os.environ.get("NUMBA_CACHE_DIR") or str(PACKAGE / "fast" / "__pycache__")
    if os.environ.get("REPRO_NUMBA_CACHE_KEYED", "1") == "0":
        return base
    return os.path.join(base, f"numba-{source_key()}")


numba.config.CACHE_DIR = cache_dir()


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
