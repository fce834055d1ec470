"""repro: Hyon & Cheng (2006) on DART.

The same config gives the same trace, byte for byte, on every x86-64 machine with AVX2 and FMA, because
two of numpy's CPU-dependent kernel choices are fixed here, before numpy is imported (a value already
set in the environment is kept; docs/reproduction.md, "Across machines"):

- numpy's AVX-512 kernels (its dispatch targets X86_V4, AVX512_ICL, AVX512_SPR) round arccos, arcsin,
  arctan2, exp and powers differently from its AVX2 kernels (X86_V3), by one ulp in 5-9 % of random
  arguments. The initial poses and the references call them and the closed loop amplifies one ulp:
  8 of the 19 shipped traces differed on an AVX-512 machine. ``NPY_DISABLE_CPU_FEATURES`` switches
  them off.
- OpenBLAS picks its kernels by CPU: Haswell on AVX2 machines, AMD's included; SkylakeX on Intel's
  AVX-512 ones, whose dot products and vector-matrix products round differently (a third of random
  3-vector dot products). The walking references multiply small matrices through it: push_walking's
  trace changed with the SkylakeX kernels. ``OPENBLAS_CORETYPE=Haswell`` where the CPU has AVX2 and FMA.
"""
import os
import sys

__version__ = "0.1.0"

NUMPY_DISABLED_FEATURES = "X86_V4 AVX512_ICL AVX512_SPR"

OPENBLAS_CORE = "Haswell"


def cpu_flags() -> set[str]:
    """The CPU's feature flags as Linux lists them (/proc/cpuinfo); empty elsewhere."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("flags"):
                    return set(line.split(":", 1)[1].split())
    except OSError:
        pass
    return set()


def kernels() -> dict:
    """Which CPU-dependent kernels this process runs: numpy's enabled dispatch targets, OpenBLAS's core type
    (``auto``: OpenBLAS's own pick), and the CPU (``repro bench`` reports it beside its timings)."""
    from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__

    model = ""
    try:
        with open("/proc/cpuinfo") as f:
            model = next((line.split(":", 1)[1].strip() for line in f if line.startswith("model name")), "")
    except OSError:
        pass
    flags = cpu_flags()
    return {"numpy_dispatch": [d for d in __cpu_dispatch__ if __cpu_features__.get(d)],
            "openblas_core": os.environ.get("OPENBLAS_CORETYPE", "auto"), "cpu": model,
            "avx2_fma": {"avx2", "fma"} <= flags, "avx512f": "avx512f" in flags}


if "numpy" not in sys.modules:
    os.environ.setdefault("NPY_DISABLE_CPU_FEATURES", NUMPY_DISABLED_FEATURES)
    if {"avx2", "fma"} <= cpu_flags():  # OpenBLAS's Haswell kernels need both
        os.environ.setdefault("OPENBLAS_CORETYPE", OPENBLAS_CORE)
else:
    from numpy._core._multiarray_umath import __cpu_features__

    if __cpu_features__.get("X86_V4"):
        import warnings

        warnings.warn("numpy was imported before repro with its AVX-512 kernels on: this process's traces may differ "
                      "in their last bits from those of other machines (import repro first, or set "
                      f"NPY_DISABLE_CPU_FEATURES='{NUMPY_DISABLED_FEATURES}' and OPENBLAS_CORETYPE={OPENBLAS_CORE})",
                      stacklevel=2)
