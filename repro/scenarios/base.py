"""What a scenario is: references for the controller over time, and external pushes."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from repro.control.controller import References
from repro.metrics import ScenarioMetrics
from repro.model.robot import Robot


def smoothstep(t: float, T: float) -> tuple[float, float]:
    """s(t) rising from 0 to 1 over [0, T] with zero slope at both ends, and ds/dt."""
    if T <= 0 or t >= T:
        return 1.0, 0.0
    if t <= 0:
        return 0.0, 0.0
    u = t / T
    return 3 * u * u - 2 * u ** 3, (6 * u - 6 * u * u) / T


def smoothstep_accel(t: float, T: float) -> float:
    """d2s/dt2 of ``smoothstep`` (1/s^2); 0 outside (0, T)."""
    if T <= 0 or t >= T or t <= 0:
        return 0.0
    return (6 - 12 * t / T) / (T * T)


class Scenario:
    """Base class: one per paper figure, named by its module's ``ENTRY`` (``repro.scenarios.REGISTRY``)."""

    figure = ""
    extra_columns: tuple[str, ...] = ()  # scenario-specific trace columns (CONTRACT: extras welcome)
    reads_last_command = False  # whether ``references`` reads the last tick's Command (both loops then pass it)

    def __init__(self, cfg, robot: Robot):
        self.cfg, self.robot = cfg, robot
        self.params = cfg.scenario

    def start(self) -> None:
        """Called once after the initial pose is set; record what the references start from."""
        self.com0 = self.robot.com()

    def references(self, t: float, sensed: dict | None = None, last=None) -> References:
        raise NotImplementedError

    def push(self, t: float) -> np.ndarray:
        """External force on the base link (world frame, N) at time t."""
        return np.zeros(3)

    def swing_target(self):
        """Current swing-foot target (world, m; three floats, an array or a tuple, as ``trace_row.assemble`` takes
        either), NaN when there is none."""
        return np.full(3, np.nan)

    def extra_values(self) -> list[float]:
        """Values of ``extra_columns`` now."""
        return []


@dataclass(frozen=True)
class ScenarioEntry:
    """A scenario's one registry entry (``ENTRY`` in its module; ``repro.scenarios`` collects them).

    ``schema``: its config section, whose ``type`` field (a Literal) is the ``scenario.type`` that
    names it; ``cls``: the ``Scenario``; ``metrics``: the paper's claims and their numbers
    (``repro.metrics.claims``), or None; ``figures``: {config name: ``fig(run_dir, out_dir) -> list[Path]``},
    the figures of the configs of this type that reproduce a paper figure; ``check``: ``check(cfg)``, what
    the scenario needs of the other sections, as 'field = value: why' or None (``load_config`` raises it as
    a ConfigError naming the file), or None.
    """

    schema: type
    cls: type[Scenario]
    metrics: ScenarioMetrics | None = None
    figures: dict[str, Callable] = field(default_factory=dict)
    check: Callable | None = None

    @property
    def type(self) -> str:
        return self.schema.model_fields["type"].default
