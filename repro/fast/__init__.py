"""The compiled loop (``sim.loop: compiled``, issue 9): kinematics, contact and the paper's controller in numba.

The Python modules of ``repro.control``, ``repro.model`` and ``repro.sim`` are the reference;
this package computes the same quantities, compiled, for the configs it supports, and the tests
hold it to them (tests/test_compiled_*.py). Every scenario and both distributions run (the QP in
Python between the tick's two compiled parts); floating points on two bodies or on another body
than a foot stop the run with a ConfigError when a scenario asks for them.

numba's on-disk cache (``cache=True``) is keyed on each function's own source file, so a function of
``loop.py`` that inlined a kernel of ``controller.py`` (or of ``repro/sim/contact.py``) would keep the old
kernel after an edit of that file alone. The cache therefore lives in a folder named after the SHA-256 of
every source file of the package that imports numba (``repro/**/*.py``: this package's, and the kernels of
``repro.sim.contact`` and ``repro.sim.energy``, which import this package first so that their entries land
there too): any edit of one compiles afresh (``NUMBA_CACHE_DIR``, when set, holds those folders).
"""
import hashlib as _hashlib
import os as _os
import re as _re
from pathlib import Path as _Path


_IMPORTS_NUMBA = _re.compile(rb"^\s*(import|from)\s+numba\b", _re.MULTILINE)


def _numba_sources(package: _Path) -> list[_Path]:
    """Every ``*.py`` under ``package`` that imports numba (a line ``import numba...`` or ``from numba...``), by path."""
    return sorted(f for f in package.rglob("*.py") if _IMPORTS_NUMBA.search(f.read_bytes()))


def _source_key(package: _Path) -> str:
    """SHA-256 (hex, 16 digits) of the names and bytes of ``_numba_sources(package)``."""
    digest = _hashlib.sha256()
    for f in _numba_sources(package):
        digest.update(f.relative_to(package).as_posix().encode() + b"\0" + f.read_bytes())
    return digest.hexdigest()[:16]


def _cache_dir() -> str:
    here = _Path(__file__).resolve().parent
    base = _os.environ.get("NUMBA_CACHE_DIR") or str(here / "__pycache__")
    if _os.environ.get("REPRO_NUMBA_CACHE_KEYED", "1") == "0":  # repro.mutations: it drops the stale entries itself
        return base
    return _os.path.join(base, f"numba-{_source_key(here.parent)}")


def _use_source_keyed_cache() -> None:
    import numba

    numba.config.CACHE_DIR = _cache_dir()


_use_source_keyed_cache()


def unsupported_reason(cfg) -> str | None:
    """The first field of ``cfg`` that ``sim.loop: compiled`` does not run, as 'field = value (why)', or None."""
    if cfg.sim.contact.model != "corner_springs":
        return f"sim.contact.model = {cfg.sim.contact.model} (the compiled loop has the corner springs only)"
    from repro.sim.perturb import compiled_unsupported
    return compiled_unsupported(cfg)
