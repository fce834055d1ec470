"""What every simulation loop shares: the fall and divergence checks, the stop on a signal, the result.

Both loops (``repro.run.python_loop`` and ``repro.fast.loop.compiled_loop``) import these from here,
so neither imports the other's module at run time (``repro.run`` starts the compiled loop, one way).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from repro.interrupt import STOP

FALL_BODIES = ("pelvis", "hat", "left_thigh", "right_thigh", "left_shank", "right_shank")
FALL_CLEARANCE = 0.02  # m: a body origin (hip, knee, pelvis, HAT) this close to the ground has fallen
FALL_HEIGHT_RATIO = 0.6  # CONTRACT.md: CoM below 60 % of its initial height


def fall_reason(com, com0_z: float, heights, velocities) -> str | None:
    """Why a run has fallen or diverged (CONTRACT.md), or None.

    ``com`` (m) the CoM now, ``com0_z`` its initial height; ``heights`` (name, m) pairs of the
    FALL_BODIES' origin heights, read lazily; ``velocities`` the generalized velocities.
    """
    if not np.all(np.isfinite(com)):
        return "diverged: non-finite state"
    if com[2] < FALL_HEIGHT_RATIO * com0_z:
        return f"CoM height {com[2]:.3f} m below {FALL_HEIGHT_RATIO:.0%} of its initial {com0_z:.3f} m"
    for name, z in heights:
        if z < FALL_CLEARANCE:
            return f"{name} touched the ground"
    if np.abs(velocities).max() > 1e3:
        return "diverged: velocity above 1e3"
    return None


def non_finite(t: float, **arrays) -> str | None:
    """``diverged: ...`` naming the first of ``arrays`` (joint torques, contact forces, state) with a NaN or inf, or None."""
    for what, a in arrays.items():
        if not np.all(np.isfinite(a)):
            return f"diverged: non-finite {what.replace('_', ' ')} at t = {t:.4f} s"
    return None


def stopped(t: float) -> tuple[str, str] | None:
    """(status, reason) when a signal asked the run to stop (``repro.interrupt``), else None: read once per control tick."""
    if STOP.requested:
        return "interrupted", f"interrupted by {STOP.name()} at t = {t:.4f} s"
    return None


def controller_failed(t: float, exc: BaseException) -> tuple[str, str, str]:
    """(status, reason, error) of a controller that raised: ``error`` is the exception as one line."""
    error = f"{type(exc).__name__}: {exc}".splitlines()[0] if str(exc) else type(exc).__name__
    return "error", f"error: the controller raised {error} at t = {t:.4f} s", error


@dataclass
class LoopResult:
    """What a simulation loop hands back to ``run_config``."""

    status: str
    reason: str | None
    t: float
    columns: list[str]
    rows: list[np.ndarray]
    timing: dict  # s: controller, contact, physics
    error: str | None = None  # status error: the controller's exception, one line


def step_counts(cfg: Config) -> tuple[int, int, int, int]:
    """(physics steps, steps per control tick, steps per log row, steps per progress call) of a run."""
    dt = cfg.sim.physics_step
    n_steps = int(round(cfg.duration / dt))
    return (n_steps, max(1, int(round(cfg.sim.control_period / dt))), max(1, int(round(cfg.sim.log_period / dt))),
            max(1, n_steps // 100))
