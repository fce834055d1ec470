"""numba's cache folder is keyed on every source file with compiled code (``repro.jit``).

A compiled function inlines the kernels it calls, and numba keys its cache entry on its own file
only; so the folder must change when any file holding a kernel changes, or a caller of an edited
kernel would be served its old copy.
"""
import shutil

import repro.jit as jit


def test_every_file_with_compiled_code_keys_the_cache():
    with_njit = {f for f in jit.PACKAGE.rglob("*.py") if "njit" in f.read_text() and "__pycache__" not in f.parts}
    assert with_njit and with_njit <= set(jit.source_files())


def test_an_edit_of_a_kernel_module_moves_the_cache(tmp_path, monkeypatch):
    """A changed repro/control/gaf.py (a kernel other modules' functions inline) gives another folder."""
    copy = tmp_path / "repro"
    shutil.copytree(jit.PACKAGE, copy, ignore=shutil.ignore_patterns("__pycache__"))
    monkeypatch.setattr(jit, "PACKAGE", copy)
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv("REPRO_NUMBA_CACHE_KEYED", raising=False)
    before = jit.cache_dir()
    gaf = copy / "control" / "gaf.py"
    gaf.write_text(gaf.read_text().replace("f_u[a] = -kp[a] * e -", "f_u[a] = kp[a] * e -"))
    after = jit.cache_dir()
    assert before != after and before.startswith(str(tmp_path / "cache"))
