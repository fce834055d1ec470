"""numba's cache folder is keyed on every kernel source of the package (repro/fast/__init__.py).

numba keys a cached function on its own file only; a loop function that inlines a kernel of another
file (repro/sim/contact.py, repro/sim/energy.py, repro/fast/controller.py) would keep the old kernel
after an edit of that file alone. The folder's key must change with any file that defines kernels.
"""
import re
import shutil
from pathlib import Path

import repro.fast as fast

PACKAGE = Path(fast.__file__).resolve().parent.parent
KERNEL = re.compile(r"@numba\.(njit|jit|vectorize|guvectorize)|\bnjit\(")


def _kernel_files(package: Path) -> set[str]:
    return {f.relative_to(package).as_posix() for f in package.rglob("*.py") if KERNEL.search(f.read_text())}


def test_every_file_with_kernels_is_in_the_cache_key():
    keyed = {f.relative_to(PACKAGE).as_posix() for f in fast._numba_sources(PACKAGE)}
    kernels = _kernel_files(PACKAGE)
    assert {"fast/loop.py", "sim/contact.py", "sim/energy.py"} <= kernels
    assert kernels <= keyed, sorted(kernels - keyed)


def test_the_key_changes_with_a_kernel_file_and_not_with_another(tmp_path):
    copy = tmp_path / "repro"
    shutil.copytree(PACKAGE, copy, ignore=lambda d, names: [n for n in names if n == "__pycache__"
                                                            or ((Path(d) / n).is_file() and not n.endswith(".py"))])
    key = fast._source_key(copy)
    assert key == fast._source_key(PACKAGE)
    (copy / "cli.py").write_text((copy / "cli.py").read_text() + "\n# no kernel here\n")
    assert fast._source_key(copy) == key
    for name in ("sim/contact.py", "sim/energy.py", "fast/kinematics.py"):
        f = copy / name
        text = f.read_text()
        f.write_text(text + "\n# edited\n")
        assert fast._source_key(copy) != key, name
        f.write_text(text)
    assert fast._source_key(copy) == key
