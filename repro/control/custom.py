"""Running another controller in the same scenarios, contact and traces (a comparison hook, not the paper).

A controller is any object with ``compute(refs: References) -> Command``, made by a factory
``factory(robot, cfg)`` that gets the loaded ``Robot`` and the whole run ``Config``. The runner
calls ``compute`` once per control period with the scenario's references (CoM, torso attitude,
support feet, floating-point targets) and applies ``Command.tau`` (N m per actuated joint, in
``robot.joint_names`` order) until the next tick. Everything else (model, contact, pushes, fall
checks, trace columns, energy bookkeeping, the report's metrics) is the same as for the paper's
controller, so a trace of another controller can be read and compared with the same tools.
``Command.from_torques(tau)`` fills the paper-specific diagnostics (desired GAF and ZMP, contact
forces) with NaN or empty arrays; their trace columns are then NaN.

``repro run CONFIG --out DIR --controller MODULE:NAME`` imports ``NAME`` from ``MODULE`` (a
class or a function taking ``(robot, cfg)``); ``meta.json`` records it under ``controller``.

``JointPD`` is a baseline of this kind: a stiff joint-space PD that holds the posture of the
first tick and ignores the references, i.e. what a position-controlled robot does when pushed.
"""
from __future__ import annotations

import importlib

import numpy as np

from repro.control.controller import Command, Controller, References
from repro.errors import ConfigError

PAPER = "repro.control.controller:Controller"


def load_factory(spec: str):
    """The controller factory named by ``MODULE:NAME``; a ConfigError (one line) when it cannot be had."""
    module_name, sep, name = spec.partition(":")
    if not sep or not module_name or not name:
        raise ConfigError(f"--controller {spec!r}: expected MODULE:NAME, e.g. repro.control.custom:JointPD")
    try:
        module = importlib.import_module(module_name)
    except Exception as exc:  # any import failure of user code is bad input
        raise ConfigError(f"--controller {spec!r}: cannot import {module_name} ({type(exc).__name__}: {exc})") from None
    factory = getattr(module, name, None)
    if factory is None or not callable(factory):
        raise ConfigError(f"--controller {spec!r}: {module_name} has no callable {name}")
    return factory


def make_controller(robot, cfg, spec: str | None):
    """The controller of a run: the paper's (``spec`` None) or the one ``spec`` names."""
    if spec is None or spec == PAPER:
        return Controller(robot, cfg.controller)
    factory = load_factory(spec)
    try:
        controller = factory(robot, cfg)
    except Exception as exc:  # the user's constructor failed: bad input, said in one line
        raise ConfigError(f"--controller {spec!r}: making it failed ({type(exc).__name__}: {exc})") from None
    if not callable(getattr(controller, "compute", None)):
        raise ConfigError(f"--controller {spec!r}: the object it made has no compute(refs) method")
    return controller


class JointPD:
    """Baseline: tau = -K_P (q - q_0) - K_D q', q_0 the joint angles at the first tick (no model, no references).

    Gains in N m/rad and N m s/rad: ``kp``, ``kd`` for the hip, knee and torso joints,
    ``kp_ankle``, ``kd_ankle`` for the three ankle joints of each leg. The damping has to be
    small, at the ankles most (measured on stand_push, 1 ms control period): with K_D = 5-50 at
    every joint, or 50 at the hips and knees whatever the ankles have, the light soles chatter
    and the ankles run into DART's 30 rad/s velocity limit; with the defaults (and with 20 / 1)
    no joint exceeds 0.7 rad/s there. It does not track the squat's or the reach's references;
    it is what a stiff position-controlled robot does when pushed.
    """

    def __init__(self, robot, cfg, kp: float = 2000.0, kd: float = 20.0, kp_ankle: float = 500.0, kd_ankle: float = 0.5):
        self.robot = robot
        self.kp = np.full(robot.n_joints, kp)
        self.kd = np.full(robot.n_joints, kd)
        self.kp[robot.groups["ankles"]] = kp_ankle
        self.kd[robot.groups["ankles"]] = kd_ankle
        self.q0: np.ndarray | None = None

    def compute(self, refs: References) -> Command:
        q, dq = self.robot.positions()[6:], self.robot.velocities()[6:]
        if self.q0 is None:
            self.q0 = q.copy()
        return Command.from_torques(-self.kp * (q - self.q0) - self.kd * dq)
