"""The same config gives the same trace on every x86-64 machine with AVX2 and FMA (repro/__init__.py).

numpy 2.4's AVX-512 kernels round arccos, arcsin, arctan2 and exp differently from its AVX2 kernels in
the last bit, and the closed loop amplifies a bit: on an AVX-512 machine 8 of the 19 shipped traces
differed from the committed ones, squat_full_body by 3.8 N m in a hip torque within 0.55 s. OpenBLAS's
SkylakeX kernels (Intel's AVX-512 CPUs) round dot products differently from its Haswell kernels, and
push_walking's trace changed with them. Importing repro fixes both before numpy loads. The arguments
below are ones where the kernel sets disagree (found among random arguments on an AMD EPYC with
AVX-512, OpenBLAS's SkylakeX kernels forced by OPENBLAS_CORETYPE); the values are the AVX2 and Haswell
kernels' results. On a machine without AVX-512 those kernels run anyway, and the test checks only
that the values are those.
"""
import os
import subprocess
import sys

import pytest
from numpy._core._multiarray_umath import __cpu_features__

from repro import NUMPY_DISABLED_FEATURES, cpu_flags

AVX2_RESULTS = [  # (function, arguments, the AVX2 kernel's result; the AVX-512 kernel's differs by one ulp)
    ("arccos", (0.8255111545554434,), 0.5996890429617258),
    ("arccos", (0.34124882938726064,), 1.2225511690634094),
    ("arcsin", (0.6265404784005448,), 0.6771064873460467),
    ("arctan2", (-0.9180529521276106, 0.49928593941351607), -1.0726846748266496),
    ("exp", (-0.4604265724722594,), 0.6310144147088713),
]

HASWELL_DOT = ([-0.34053656700181567, 0.5768574068568086, -0.39361034141671003],
               [-0.09300422103869699, -0.7319166055056705, -0.19377402710574154], -0.3142687159714612)  # SkylakeX: ...117

needs_avx2 = pytest.mark.skipif(not __cpu_features__.get("X86_V3"), reason="numpy's AVX2 kernels need an AVX2 machine")
needs_fma = pytest.mark.skipif(not {"avx2", "fma"} <= cpu_flags(), reason="OpenBLAS's Haswell kernels need AVX2 and FMA")


def _python(code: str, env: dict | None = None) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k not in ("NPY_DISABLE_CPU_FEATURES", "OPENBLAS_CORETYPE")} if env is None else env
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=120)


@needs_avx2
def test_numpy_rounds_as_its_avx2_kernels_once_repro_is_imported():
    calls = "; ".join(f"print(repr(float(np.{f}(*{args!r}))))" for f, args, _ in AVX2_RESULTS)
    out = _python(f"import repro, numpy as np; {calls}")
    assert out.returncode == 0, out.stderr
    assert [float(v) for v in out.stdout.split()] == [v for _, _, v in AVX2_RESULTS]


@needs_fma
def test_openblas_rounds_as_its_haswell_kernels_once_repro_is_imported():
    a, b, expected = HASWELL_DOT
    out = _python(f"import repro, numpy as np; print(repr(float(np.array({a!r}) @ np.array({b!r}))))")
    assert out.returncode == 0, out.stderr
    assert float(out.stdout) == expected


def test_a_numpy_imported_first_with_avx512_on_is_reported():
    out = _python("import numpy, repro")
    assert out.returncode == 0, out.stderr
    if __cpu_features__.get("AVX512F"):
        assert "AVX-512" in out.stderr and NUMPY_DISABLED_FEATURES in out.stderr
    else:
        assert "AVX-512" not in out.stderr


def test_the_users_own_numpy_setting_is_kept():
    env = dict(os.environ, NPY_DISABLE_CPU_FEATURES="")
    out = _python("import repro, os; print(repr(os.environ['NPY_DISABLE_CPU_FEATURES']))", env)
    assert out.stdout.strip() == "''"
