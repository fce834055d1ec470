import os

os.environ.setdefault("MPLBACKEND", "Agg")
import repro  # noqa: E402,F401  before any test module imports numpy: its kernels (repro/__init__.py)
