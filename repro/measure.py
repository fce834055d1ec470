"""What every measurement of a trace shares: gravity, the ``Metric`` record, the soles' corners.

``repro.metrics`` (the claims and checks of each scenario) and ``repro.passivity`` (the energy
certificate) both build on it; neither imports the other's module for these.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import pandas as pd

from repro.control.rotations import matrix_from_rpy

G = 9.81  # m/s^2, the simulator's gravity (repro/sim/world.py)


@dataclass(frozen=True)
class Metric:
    """One measured number and, when it is an acceptance criterion, whether it is met."""

    name: str  # what is measured, e.g. "ZMP inside the support polygon"
    value: float
    unit: str  # "%", "m", "s", "1", ...
    criterion: str = ""  # e.g. ">= 99 %"; empty for an informational number
    passed: bool | None = None  # None: informational
    note: str = ""  # e.g. when it happened
    essential: bool = False  # failing it alone makes the verdict "not reproduced" (the run completed)
    volatile: bool = False  # differs between runs of the same trace (wall time): kept out of REPORT.md
    sanity: bool = False  # a check of the simulation, not a claim of the paper: not counted in the verdict

    def value_text(self) -> str:
        if isinstance(self.value, (int, np.integer)):
            return f"{int(self.value)}"
        v = float(self.value)
        if not np.isfinite(v):
            return "nan"
        if self.unit in ("", "1"):  # correlations and ratios
            return f"{v:.4f}"
        return f"{v:.4g} {self.unit}"



@lru_cache(maxsize=None)
def _sole_offsets(model: str) -> np.ndarray:
    """Sole corners relative to the sole centre, in the foot frame (4 x 3, m), read from the model."""
    from repro.model.robot import load_robot

    foot = load_robot(model).feet["left"]
    return foot.corners_local - foot.centre_local


def sole_corners(trace: pd.DataFrame, side: str, model: str = "model_i") -> np.ndarray:
    """World corners (n x 4 x 3, m) of one sole from its logged centre and roll-pitch-yaw."""
    p = f"{side[0]}foot_"
    offsets = _sole_offsets(model)
    centre = trace[[p + "x", p + "y", p + "z"]].to_numpy()
    rpy = trace[[p + "roll", p + "pitch", p + "yaw"]].to_numpy()
    R = np.array([matrix_from_rpy(a) for a in rpy])  # n x 3 x 3
    return centre[:, None, :] + np.einsum("nij,kj->nki", R, offsets)
