"""The DART world: gravity, the robot, the contact model, external pushes and stepping."""
from __future__ import annotations

import dartpy as dart
import numpy as np

from repro.schema import SimCfg
from repro.errors import ConfigError
from repro.model.robot import N_BASE, Robot
from repro.sim.contact import CornerSprings
from repro.sim.dart_contact import DartContact


class Simulation:
    """One robot on flat ground (``repro.sim.ground.GROUND_Z``); joint torques are held between control ticks."""

    def __init__(self, robot: Robot, cfg: SimCfg):
        self.robot, self.cfg = robot, cfg
        self.world = dart.simulation.World()
        self.world.setGravity(np.array([0.0, 0.0, -9.81]))
        self.world.setTimeStep(cfg.physics_step)
        self.world.addSkeleton(robot.skel)
        if cfg.contact.model == "corner_springs":
            self.contact = CornerSprings(robot, cfg.contact)
        elif cfg.contact.model == "dart":
            self.contact = DartContact(robot, cfg.contact, self.world)
        else:
            raise ConfigError(f"sim.contact.model = {cfg.contact.model!r}: not implemented (known: corner_springs, dart)")
        self._after_step = getattr(self.contact, "after_step", None)
        # a model departure (docs/walking.md): passive damping in the ankle joints, which DART
        # integrates implicitly (stable on the light soles where an explicit term would not be)
        for i in robot.groups["ankles"]:
            robot.skel.getDof(N_BASE + int(i)).setDampingCoefficient(cfg.ankle_damping)
        self.tau = np.zeros(robot.n_joints)
        self.push = np.zeros(3)  # N, world-frame force on the pelvis
        self.pelvis = robot.skel.getBodyNode(0)
        self._forces = np.zeros(robot.skel.getNumDofs())

    @property
    def time(self) -> float:
        return float(self.world.getTime())

    def step_dynamics(self) -> None:
        """Apply the push and the held joint torques, then one ``world.step()``.

        The contact forces must have been applied for this step (``contact.apply``): DART clears
        external and joint forces at every step.
        """
        if self.push.any():
            self.pelvis.addExtForce(self.push, np.zeros(3), False, True)
        self._forces[N_BASE:] = self.tau
        self.robot.skel.setForces(self._forces)
        self.world.step()
        if self._after_step is not None:
            self._after_step()  # DART's contact: read the forces of the step just taken

    def fall_reason(self) -> str | None:
        """A fall seen by the contact model (a body other than the soles on the ground), or None."""
        check = getattr(self.contact, "fall_reason", None)
        return check() if check is not None else None

    def step(self):
        """Contact, push, torques and one physics step; returns the contact state used."""
        state = self.contact.evaluate()
        self.contact.apply(state)
        self.step_dynamics()
        return state
