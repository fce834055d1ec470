"""Energy bookkeeping: the robot's mechanical energy against the work done on it.

Over every physics step the change of E = T + m g z_C (kinetic energy plus gravity's potential
energy, J) must equal the work of the non-conservative forces acting on the robot: the joint
torques, the contact forces and the push,

    E(t) - E(0) = W_joints + W_contact + W_push,

each work summed step by step as force . (v_before + v_after) / 2 . dt with the force held over the
step (the joint torques at the joint rates, each corner force at its corner's velocity, the push
at the pelvis origin, where it is applied). What the book does not see is the work of DART's own
constraints (joint position and velocity limits, and its contact solver under
``sim.contact.model: dart``, whose contact work is then NaN) and the integration error, so the
residual E(t) - E(0) - W measures exactly those. The integrator's share is known in free fall:
DART's semi-implicit Euler step raises the kinetic energy by m g dt (v_n + v_n+1) / 2 but lowers
the potential energy by m g dt v_n+1, so E drifts by -m g^2 dt^2 / 2 per step (-1.8 J per second
of free fall for 75 kg at 0.5 ms; tests/test_energy.py). Measured: 0.23 J at most over the 10 s
corner-spring squat (0.03 % of its 743 J energy flow) and 0.07-0.09 % in the walking configs up
to their first fall; without ``sim.ankle_damping`` the walking ankles ran into DART's 30 rad/s
velocity limit, which took out 766 J unbooked (docs/walking.md).
"""
from __future__ import annotations

import numpy as np

from repro.model.robot import Robot

G = 9.81  # m/s^2
COLUMNS = ["energy_change", "work_joints", "work_contact", "work_push", "work_flow"]
"""Trace columns (J, since t = 0): E(t) - E(0); the works of the joint torques (with the joints'
passive damping, ``sim.ankle_damping``, at DART's implicit force -c dq_after), of the contact
forces and of the push on the robot; and the energy flow, the sum over steps of |joint power| +
|contact power| + |push power| times dt, the scale the residual is measured against."""


class EnergyBook:
    """Running energy balance of one run; ``step`` before each physics step, ``values`` at a log row.

    Hot path (once per physics step, about 5 us): one joint-rate read from DART and four dot
    products. The arrays given to ``step`` are kept, not copied: the runner replaces, never
    mutates, its torque, push and contact arrays.
    """

    def __init__(self, robot: Robot, dt: float, contact_model):
        self.robot, self.dt = robot, dt
        self.pelvis = robot.skel.getBodyNode(0)
        # corner springs: forces and corner velocities known; DART's contact: its work is not booked
        self.corner_velocities = getattr(contact_model, "corner_velocities", None)
        self.e0 = self.energy()
        self.work = [0.0, 0.0, 0.0, 0.0]  # J: joints, contact, push, flow
        skel = robot.skel
        c = np.array([skel.getDof(i).getDampingCoefficient() for i in range(6, skel.getNumDofs())])
        self.damping = c if c.any() else None  # N m s/rad per joint: DART's passive joint damping
        # the step taken last, waiting for the velocities after it: (tau, tau . dq_before,
        # corner forces or None, forces . v_before, push or None, push . v_pelvis_before,
        # dq_before when joints are damped)
        self._pending = None

    def energy(self) -> float:
        """E = T + m g z_C (J)."""
        return float(self.robot.skel.computeKineticEnergy()) + self.robot.mass * G * float(self.robot.com()[2])

    def _pelvis_velocity(self) -> np.ndarray:
        return np.asarray(self.pelvis.getLinearVelocity(), dtype=float)

    def _settle(self, corner_velocities) -> np.ndarray:
        """Add the work of the pending step with the current velocities; returns the joint rates."""
        dq = self.robot.velocities()[6:]
        p = self._pending
        if p is not None:
            tau, p_j, forces, p_c, push, p_p, dq0 = p
            h = 0.5 * self.dt
            w_j = h * (p_j + float(tau @ dq))
            if dq0 is not None:  # DART's damping force is implicit: -c dq_after, at the mean rate
                w_j -= h * float((self.damping * dq) @ (dq0 + dq))
            w_c = h * (p_c + float(np.vdot(forces, corner_velocities))) if forces is not None else np.nan
            w_p = h * (p_p + float(push @ self._pelvis_velocity())) if push is not None else 0.0
            w = self.work
            w[0] += w_j
            w[1] += w_c
            w[2] += w_p
            w[3] += abs(w_j) + abs(w_c) + abs(w_p)
            self._pending = None
        return dq

    def step(self, contact, tau: np.ndarray, push: np.ndarray) -> None:
        """Before a physics step with these contact state, joint torques (N m) and push (N)."""
        seen = contact.velocities is not None
        dq = self._settle(contact.velocities if seen else None)
        forces = contact.forces if seen else None
        pushed = any(push.tolist())
        self._pending = (tau, float(tau @ dq), forces, float(np.vdot(forces, contact.velocities)) if seen else 0.0,
                         push if pushed else None, float(push @ self._pelvis_velocity()) if pushed else 0.0,
                         dq if self.damping is not None else None)

    def values(self) -> list[float]:
        """The COLUMNS at the current state (the step just taken settled first)."""
        if self._pending is not None:
            v = self.corner_velocities() if self._pending[2] is not None else None
            self._settle(v)
        return [self.energy() - self.e0, *self.work]
