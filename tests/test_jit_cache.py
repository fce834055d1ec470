"""numba's cache folder is keyed on every source file with compiled code (``repro.jit``).

A compiled function inlines the kernels it calls, and numba keys its cache entry on its own file
only; so the folder must change when any file holding a kernel changes (the controller's in
repro/control, the loop's in repro/fast, the contact and energy book in repro/sim, the trace row),
or a caller of an edited kernel would be served its old copy, and must not change with other files.
"""
import re
import shutil
from pathlib import Path

import repro.jit as jit

KERNEL = re.compile(r"@numba\.(njit|jit|vectorize|guvectorize)|@njit\b|\bnjit\(")


def _copy(tmp_path: Path) -> Path:
    copy = tmp_path / "repro"
    shutil.copytree(jit.PACKAGE, copy, ignore=lambda d, names: [n for n in names if n == "__pycache__"
                                                                or ((Path(d) / n).is_file() and not n.endswith(".py"))])
    return copy


def test_every_file_with_kernels_keys_the_cache():
    kernels = {f for f in jit.PACKAGE.rglob("*.py") if "__pycache__" not in f.parts and KERNEL.search(f.read_text())}
    names = {f.relative_to(jit.PACKAGE).as_posix() for f in kernels}
    assert {"control/gaf.py", "control/controller.py", "fast/loop.py", "sim/contact.py", "sim/energy.py",
            "trace_row.py"} <= names
    assert kernels <= set(jit.source_files()), sorted(names - {f.relative_to(jit.PACKAGE).as_posix()
                                                               for f in jit.source_files()})


def test_the_key_changes_with_a_kernel_file_and_not_with_another(tmp_path):
    copy = _copy(tmp_path)
    key = jit.source_key(copy)
    assert key == jit.source_key(jit.PACKAGE)
    (copy / "cli.py").write_text((copy / "cli.py").read_text() + "\n# no kernel here\n")
    assert jit.source_key(copy) == key
    gaf = copy / "control" / "gaf.py"  # a kernel other modules' functions inline: eq. 23's sign negated
    text = gaf.read_text()
    assert text.count("f_u[a] = -kp[a] * e -") == 1
    gaf.write_text(text.replace("f_u[a] = -kp[a] * e -", "f_u[a] = kp[a] * e -"))
    assert jit.source_key(copy) != key
    gaf.write_text(text)
    for name in ("sim/contact.py", "sim/energy.py", "fast/kinematics.py", "trace_row.py"):
        f = copy / name
        text = f.read_text()
        f.write_text(text + "\n# edited\n")
        assert jit.source_key(copy) != key, name
        f.write_text(text)
    assert jit.source_key(copy) == key


def test_a_kernel_called_with_constants_compiles_once():
    """numba types a constant argument as its literal value; ``repro.jit.njit`` types calls from compiled code on
    the plain type, so a kernel called with the constants 3, 5 and 0 (a module-level int, literals) compiles one
    specialization, not three, and returns what each call asks."""
    import numpy as np

    from repro.jit import njit

    offset = 3

    @njit(cache=False)
    def view(a, i, n):
        return a[i:i + n]

    @njit(cache=False)
    def caller(a):
        return view(a, offset, 2).sum() + 10.0 * view(a, 5, 1).sum() + 100.0 * view(a, 0, 2).sum()

    x = np.arange(10.0)
    assert caller(x) == (3.0 + 4.0) + 10.0 * 5.0 + 100.0 * (0.0 + 1.0)
    assert len(view.signatures) == 1, view.signatures


PROBE = '''
from repro.jit import njit


@njit
def probe(x):
    return 2.0 * x + 1.0


if __name__ == "__main__":
    import sys
    assert probe(1.5) == 4.0
    print(sum(probe.stats.cache_hits.values()), sum(probe.stats.cache_misses.values()))
'''


def test_another_checkout_of_the_same_sources_loads_the_compiled_code(tmp_path):
    """Two copies of the package at different paths share the user cache folder of their (equal) sources: the
    second loads the kernel the first compiled (a cache hit, no miss); a copy with an edited kernel file does not."""
    import os
    import subprocess
    import sys

    def copy_at(name: str) -> Path:
        root = tmp_path / name
        _copy(root)
        (root / "repro" / "_probe.py").write_text(PROBE)
        return root

    env = dict(os.environ, XDG_CACHE_HOME=str(tmp_path / "cache"))
    env.pop("NUMBA_CACHE_DIR", None)
    env.pop("REPRO_NUMBA_CACHE_KEYED", None)

    def run(root: Path) -> tuple[int, int]:
        out = subprocess.run([sys.executable, "-m", "repro._probe"], cwd=root, env=dict(env, PYTHONPATH=str(root)),
                             capture_output=True, text=True, check=True).stdout.split()
        return int(out[0]), int(out[1])

    assert run(copy_at("a")) == (0, 1)  # compiled, stored
    assert run(copy_at("b")) == (1, 0)  # loaded: another path, the same sources
    c = copy_at("c")
    (c / "repro" / "_probe.py").write_text(PROBE.replace("2.0 * x + 1.0", "2.0 * x + 1.0 + 0.0 * x"))
    assert run(c) == (0, 1)  # another kernel source: another folder, compiled afresh
    assert len(list((tmp_path / "cache" / "repro" / "numba").glob("numba-*"))) == 2


def test_prune_keeps_the_most_recent_folders_and_any_written_within_a_day(tmp_path):
    import os
    import time

    for i in range(5):
        d = tmp_path / f"numba-{i}"
        d.mkdir()
        os.utime(d, (time.time() - 3 * 86400 + i, time.time() - 3 * 86400 + i))
    (tmp_path / "numba-new").mkdir()
    (tmp_path / "other").mkdir()  # not a cache folder: left alone
    removed = jit.prune(str(tmp_path), keep=2)
    assert sorted(Path(p).name for p in removed) == ["numba-0", "numba-1", "numba-2", "numba-3"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["numba-4", "numba-new", "other"]
    assert jit.prune(str(tmp_path), keep=0) == [str(tmp_path / "numba-4")]  # the day-old one goes, the new one stays
