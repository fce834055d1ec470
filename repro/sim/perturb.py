"""Robustness perturbations (issue 24, config section ``perturb:``, top-level ``seed``): each off at its default.

One function per perturbation; the loops call three hooks and nothing else:

- ``Perturbation.view`` — the robot model the controller reads, or None (then the controller reads
  the simulated robot, as without perturbations). It is a second copy of the URDF whose masses are
  the controller's estimate (``scale_masses``: ``mass_scale`` and ``link_mass_std``), whose CoM is
  offset (``ModelView.com``: ``com_offset``), which does not carry the ``payload`` and whose state is
  the simulated one read through the sensors (``sense``: ``noise_*``).
- ``Perturbation.sense()`` — on a control tick, before the controller: copies the simulated state
  into the view, with sensor noise.
- ``Perturbation.torques(tau)`` — on a control tick, after the controller: the torque the joints
  get (``delay``: the one computed ``delay / control_period`` ticks earlier; ``torque_noise``: plus
  Gaussian actuator noise; ``torque_limit_scale``: clamped to that x the URDF effort; ``sim.torque_limits``: clamped to
  the URDF effort itself), and the per-joint peak of what was applied (``peak``).

``add_payload`` changes the simulated robot only (before the initial pose is set). Every random
draw comes from ``numpy.random.Generator``s seeded by ``cfg.seed`` (``SeedSequence(seed).spawn``):
one for the link masses, one for the sensor noise, one for the actuator noise, so the same seed gives the same trace.
The compiled loop runs ``delay``, ``torque_noise`` and ``torque_limit_scale`` (``repro.fast.loop.shaped_torques``); the
perturbations that need the view are refused there (``compiled_unsupported``).
Departure: none of this is in the paper (whose model, sensing and actuation are perfect).
"""
from __future__ import annotations

from collections import deque
import numpy as np

from repro.jit import njit
from repro.schema import delay_ticks
from repro.model.robot import N_BASE, Robot, load_robot

VIEW_FIELDS = ("mass_scale", "com_offset", "link_mass_std", "payload", "noise_q", "noise_dq", "noise_orientation",
               "noise_angular_velocity")  # perturbations that give the controller its own model of the robot


def needs_view(p) -> bool:
    """True when a ``perturb`` section changes what the controller knows or reads (model error, payload, noise)."""
    return (p.mass_scale != 1.0 or any(p.com_offset) or p.link_mass_std > 0 or p.payload > 0 or p.noise_q > 0
            or p.noise_dq > 0 or p.noise_orientation > 0 or p.noise_angular_velocity > 0)


def compiled_unsupported(cfg) -> str | None:
    """The first perturbation ``sim.loop: compiled`` does not run, as 'field = value (why)', or None."""
    p = cfg.perturb
    for name in VIEW_FIELDS:
        value, default = getattr(p, name), type(p).model_fields[name].default
        if value != default:
            return f"perturb.{name} = {value} (the compiled controller reads the simulated model itself)"
    return None


def add_payload(robot: Robot, payload: float) -> None:
    """Add ``payload`` kg to the simulated HAT at its CoM (no inertia added: a point mass there); updates robot.mass."""
    if payload > 0:
        hat = robot.skel.getBodyNode("hat")
        hat.setMass(hat.getMass() + payload)
        robot.mass = float(robot.skel.getMass())


def scale_masses(robot: Robot, mass_scale: float, link_mass_std: float, rng: np.random.Generator) -> np.ndarray:
    """Scale every link mass m_i of ``robot`` by mass_scale (1 + link_mass_std z_i), z_i ~ N(0, 1) clipped to +-3.

    The factors are redrawn on every call, one per body node in skeleton order (``rng``); returns them.
    Inertias are scaled with the masses (the same density error). Updates robot.mass.
    """
    n = robot.skel.getNumBodyNodes()
    z = np.clip(rng.standard_normal(n), -3.0, 3.0) if link_mass_std > 0 else np.zeros(n)
    factors = mass_scale * (1.0 + link_mass_std * z)
    for i, f in enumerate(factors):
        b = robot.skel.getBodyNode(i)
        inertia = b.getInertia()
        b.setMass(b.getMass() * f)
        b.setMomentOfInertia(*(f * np.array([inertia.getMoment()[0, 0], inertia.getMoment()[1, 1],
                                             inertia.getMoment()[2, 2], inertia.getMoment()[0, 1],
                                             inertia.getMoment()[0, 2], inertia.getMoment()[1, 2]])))
    robot.mass = float(robot.skel.getMass())
    return factors


class ModelView(Robot):
    """The controller's robot: its own skeleton (masses as estimated) and a constant world-frame CoM offset (m)."""

    com_offset: np.ndarray = np.zeros(3)

    def com(self) -> np.ndarray:
        return np.asarray(self.skel.getCOM()) + self.com_offset


def rotation_vector_noise(r: np.ndarray, std: float, rng: np.random.Generator) -> np.ndarray:
    """The rotation vector of R(r) exp([n]), n ~ N(0, std^2 I) rad: the base orientation seen through a noisy IMU (body frame)."""
    R = _exp(r) @ _exp(rng.normal(0.0, std, 3))
    return _log(R)


def _exp(w: np.ndarray) -> np.ndarray:
    """Rodrigues: the rotation matrix of rotation vector w (rad)."""
    th = float(np.linalg.norm(w))
    K = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
    if th < 1e-12:
        return np.eye(3) + K
    return np.eye(3) + np.sin(th) / th * K + (1 - np.cos(th)) / th ** 2 * K @ K


def _log(R: np.ndarray) -> np.ndarray:
    """The rotation vector (rad) of a rotation matrix whose angle is below pi."""
    c = min(max((np.trace(R) - 1.0) / 2.0, -1.0), 1.0)
    th = float(np.arccos(c))
    v = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / 2.0
    return v if th < 1e-9 else v * th / np.sin(th)


def sensed_state(q: np.ndarray, dq: np.ndarray, p, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """(q, dq) as the controller reads them: Gaussian noise of the stated std on the joint angles (rad), joint
    velocities (rad/s), the base orientation (rad, a body-frame rotation) and the base angular velocity (rad/s,
    body frame, DART's FreeJoint velocity); the base position and linear velocity are read exactly.
    Draws in a fixed order (orientation, angular velocity, joint angles, joint velocities), each only when on."""
    q, dq = q.copy(), dq.copy()
    if p.noise_orientation > 0:
        q[:3] = rotation_vector_noise(q[:3], p.noise_orientation, rng)
    if p.noise_angular_velocity > 0:
        dq[:3] += rng.normal(0.0, p.noise_angular_velocity, 3)
    if p.noise_q > 0:
        q[N_BASE:] += rng.normal(0.0, p.noise_q, len(q) - N_BASE)
    if p.noise_dq > 0:
        dq[N_BASE:] += rng.normal(0.0, p.noise_dq, len(dq) - N_BASE)
    return q, dq


def torque_limits(robot: Robot, scale: float | None, enforce: bool = False) -> np.ndarray | None:
    """scale x the URDF effort of each actuated joint (N m, DART's force upper limit), or None (no clamp).

    ``enforce`` (``sim.torque_limits``): clamp to the effort itself when no ``scale`` is given (scale 1).
    """
    if scale is None and not enforce:
        return None
    return (1.0 if scale is None else scale) * np.array([robot.skel.getDof(N_BASE + i).getForceUpperLimit() for i in range(robot.n_joints)])


class TorqueDelay:
    """tau applied at tick k = tau computed at tick k - ticks (the first computed one before that)."""

    def __init__(self, ticks: int):
        self.buffer: deque = deque(maxlen=ticks + 1)

    def __call__(self, tau: np.ndarray) -> np.ndarray:
        if not self.buffer:
            self.buffer.extend([tau.copy()] * self.buffer.maxlen)
        self.buffer.append(tau.copy())
        return self.buffer[0]


class Perturbation:
    """The perturbations of one run (``cfg.perturb``, ``cfg.seed``) on the simulated ``robot``."""

    def __init__(self, cfg, robot: Robot):
        self.cfg, self.p, self.robot = cfg, cfg.perturb, robot
        mass_rng, self.noise_rng, self.torque_rng = (np.random.default_rng(s) for s in np.random.SeedSequence(cfg.seed).spawn(3))
        self.ticks = delay_ticks(self.p.delay, cfg.sim.control_period)  # whole ticks (load_config checks)
        self.delay = TorqueDelay(self.ticks) if self.ticks else None
        self.limit = torque_limits(robot, self.p.torque_limit_scale, cfg.sim.torque_limits)
        self.peak = np.zeros(robot.n_joints)
        self.view: ModelView | None = None
        self.mass_factors = None
        if needs_view(self.p):
            base = load_robot(cfg.model)  # before the payload: the controller does not know it
            self.view = ModelView(**{f: getattr(base, f) for f in Robot.__dataclass_fields__})
            self.mass_factors = scale_masses(self.view, self.p.mass_scale, self.p.link_mass_std, mass_rng)
            self.view.com_offset = np.asarray(self.p.com_offset, dtype=float)
        add_payload(robot, self.p.payload)

    @property
    def shapes_torques(self) -> bool:
        """True when the applied torque differs from the computed one (delay or clamp)."""
        return self.delay is not None or self.limit is not None or self.p.torque_noise > 0

    @property
    def clamps_only(self) -> bool:
        """True when the clamp is the only torque shaping (no delay, no noise): the compiled step applies it."""
        return self.limit is not None and self.delay is None and not self.p.torque_noise > 0

    def sense(self) -> None:
        """Copy the simulated state into the controller's view, through the sensors (a no-op without a view)."""
        if self.view is not None:
            q, dq = sensed_state(self.robot.positions(), self.robot.velocities(), self.p, self.noise_rng)
            self.view.skel.setPositions(q)
            self.view.skel.setVelocities(dq)

    def torques(self, tau: np.ndarray) -> np.ndarray:
        """The torque applied for a computed ``tau`` (N m): delayed, then clamped; the peaks updated. Identity when off."""
        if self.delay is not None:
            tau = self.delay(tau)
        if self.p.torque_noise > 0:
            tau = tau + self.torque_rng.normal(0.0, self.p.torque_noise, len(tau))
        if self.limit is not None:
            tau = np.array(tau, dtype=float)  # a copy: the caller's computed torque stays as computed
            clamp_torques(tau, self.limit)
        self.record(tau)
        return tau

    def record(self, tau: np.ndarray) -> None:
        np.maximum(self.peak, np.abs(tau), out=self.peak)

    def meta(self) -> dict:
        """What meta.json records: the peak applied torque and the URDF effort per joint (N m), the clamp when one is
        on (``torque_limit``, N m), and the drawn link-mass factors."""
        effort = torque_limits(self.robot, 1.0)
        out = {"peak_torque": {n: round(float(v), 6) for n, v in zip(self.robot.joint_names, self.peak)},
               "torque_effort": {n: float(v) for n, v in zip(self.robot.joint_names, effort)}}
        if self.mass_factors is not None:
            out["controller_mass"] = round(float(self.view.mass), 6)
            out["link_mass_factors"] = [round(float(f), 6) for f in self.mass_factors]
        if self.limit is not None:
            out["torque_limit"] = {n: float(v) for n, v in zip(self.robot.joint_names, self.limit)}
        return out


@njit
def clamp_torques(tau, limit):
    """tau clamped in place to [-limit, limit] entrywise (N m), NaN kept: ``np.clip``'s values. The one clamp of the
    applied torques: ``Perturbation.torques`` calls it, and the compiled step (``repro.fast.loop._clamp``) when the
    clamp is the only torque shaping; inf limits leave tau as it is."""
    for i in range(tau.shape[0]):
        if tau[i] < -limit[i]:
            tau[i] = -limit[i]
        elif tau[i] > limit[i]:
            tau[i] = limit[i]
