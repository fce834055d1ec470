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
