"""The one decorator of repro's compiled kernels, and numba's on-disk cache keyed on their sources.

``njit`` is ``numba.njit(cache=True, error_model="numpy")``: division by zero gives inf or NaN as
numpy's does. The kernels live in their layers' modules (repro/control/*.py) and the compiled loop's
in repro/fast/*.py; a compiled function inlines the kernels it calls, but numba keys a function's
cache entry only on its own file, so a caller would keep an old copy of a kernel edited in another
file. The cache therefore lives in a folder named after the SHA-256 of every source file that holds
compiled code (``SOURCES``): any edit of one compiles all afresh. ``NUMBA_CACHE_DIR``, when set,
holds those folders; ``REPRO_NUMBA_CACHE_KEYED=0`` (``repro.mutations``, which drops the stale
entries itself) uses it unkeyed. This module must be imported before any kernel is defined (every
module with kernels imports ``njit`` from here), since numba reads the folder when it decorates.
"""
from __future__ import annotations

import hashlib
import os
from functools import partial
from pathlib import Path

import numba

PACKAGE = Path(__file__).resolve().parent
SOURCES = ("control/*.py", "fast/*.py", "jit.py")  # every file with compiled code (tests/test_jit_cache.py)


def source_files() -> list[Path]:
    """The files whose sources key the cache, sorted."""
    return sorted({f for pattern in SOURCES for f in PACKAGE.glob(pattern)})


def cache_dir() -> str:
    """The cache folder of this source tree (see the module docstring)."""
    digest = hashlib.sha256()
    for f in source_files():
        digest.update(str(f.relative_to(PACKAGE)).encode() + b"\0" + f.read_bytes())
    base = os.environ.get("NUMBA_CACHE_DIR") or str(PACKAGE / "fast" / "__pycache__")
    if os.environ.get("REPRO_NUMBA_CACHE_KEYED", "1") == "0":
        return base
    return os.path.join(base, f"numba-{digest.hexdigest()[:16]}")


numba.config.CACHE_DIR = cache_dir()
njit = partial(numba.njit, cache=True, error_model="numpy")
