"""repro: Hyon & Cheng (2006) on DART.

numpy's AVX-512 kernels (its dispatch targets X86_V4, AVX512_ICL, AVX512_SPR) compute arccos, arcsin,
arctan2, exp, log and powers to other last bits than its AVX2 kernels (X86_V3): on 200,000 random
arguments 7-9 % of arccos, arcsin and arctan2 results differ by one ulp. The initial poses
(``repro.model.pose``) and the references take such functions, and the closed loop amplifies one ulp,
so 8 of the 19 shipped traces came out different on an AVX-512 machine, outside the stored
references' tolerances where DART's contact or a fall amplifies it (docs/reproduction.md,
"Across machines"). They are switched off here, before numpy is imported, so that every x86-64
machine with AVX2 computes the same traces; the environment variable is numpy's own
(``NPY_DISABLE_CPU_FEATURES``), and a value already set is kept.
"""
import os
import sys

__version__ = "0.1.0"

NUMPY_DISABLED_FEATURES = "X86_V4 AVX512_ICL AVX512_SPR"

if "numpy" not in sys.modules:
    os.environ.setdefault("NPY_DISABLE_CPU_FEATURES", NUMPY_DISABLED_FEATURES)
else:
    from numpy._core._multiarray_umath import __cpu_features__

    if __cpu_features__.get("X86_V4"):
        import warnings

        warnings.warn("numpy was imported before repro with its AVX-512 kernels on: this process's traces may differ "
                      "in their last bits from those of other machines (import repro first, or set "
                      f"NPY_DISABLE_CPU_FEATURES='{NUMPY_DISABLED_FEATURES}')", stacklevel=2)
