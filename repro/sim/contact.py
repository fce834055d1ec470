"""The paper's ground contact: unilateral spring-dampers at the four corners of each sole.

Sec. V-A: "the ground contact is modeled as unilateral virtual springs and dampers attached to
each corner of the sole". The contact law and the per-foot wrench are numba kernels, one of each,
called by both loops: the Python loop (``repro.run.python_loop``, through ``CornerSprings``) and
the compiled loop (``repro.fast.loop``).

Per corner i of a sole, world frame (x forward, y left, z up, ground at z = g = ``GROUND_Z``):

- corner position and velocity: p_i = R c_i + o and v_i = v_o + w x (p_i - o), with c_i the
  corner in the foot's frame (m), (R, o) the foot's pose and [w; v_o] its spatial velocity
  (rad/s, m/s; v_o the velocity of the foot's origin o), both from DART in the Python loop.
- normal force (``corner_forces``): a unilateral spring-damper on the penetration d = g - p_z (m),

      f_n = max(0, k d - c v_z)  for d > 0,  0 otherwise (N),

  k = ``sim.contact.stiffness`` (N/m), c = ``sim.contact.damping`` (N s/m): the ground pushes,
  never pulls. Standing still, the weight spreads over the 8 corners and each sinks by the rest
  penetration d_0 = m g_0 / (8 k) (``rest_penetration``: 0.92 mm for model I's 75 kg at
  k = 1e5 N/m), where every run starts.
- tangential force, Coulomb slip (``corner_forces``): a spring-damper to an anchor a_i (m, x-y),
  set where the corner touched down,

      f_t = -k_t (p_xy - a_i) - c_t v_xy  (N),

  k_t, c_t = ``sim.contact.tangential_stiffness`` / ``tangential_damping``, limited by Coulomb
  friction |f_t| <= mu f_n (mu = ``sim.contact.friction``): beyond the limit f_t is scaled to
  mu f_n (its direction kept) and the anchor slides to a_i = p_xy + f_t / k_t, so that the spring
  alone sits at the limit (the paper's "slip" of the supporting foot). A corner off the ground
  forgets its anchor (NaN).
- per-foot wrench (``foot_wrenches``): F = sum_i f_i and M = sum_i (p_i - o) x f_i about the
  foot's origin o (N, N m). The Python loop applies it with ``addExtForce`` / ``addExtTorque``;
  the compiled loop adds J^T [M; F] to the generalized forces (``generalized_forces``, J the
  foot's world Jacobian at o): the same forces, DART maps an external force through the same
  Jacobian (tests/test_contact.py holds one step of each to 1e-12).

The corners' positions and velocities come from each loop's own kinematics: ``CornerSprings``
computes them in numpy from one DART transform and spatial velocity per foot (the operations of
``repro.model.robot``'s point kinematics, which the Python controller senses with), the compiled
loop with ``corners`` on ``repro.fast.kinematics``; both are held to DART's point kinematics to
1e-12 (tests/test_contact.py). Not ``corners`` in the Python loop too, because numpy's products
go to OpenBLAS, which fuses multiply-adds: the two differ in the last bit on 74 % of random
states, and the falling runs amplify that into another fall (stand_push from 2.05 s, push_walking
from 8.2 s, out of their regression tolerances; docs/performance.md). ``corner_forces`` and
``foot_wrenches`` do the element-wise operations of the numpy implementation they replaced, in its
order, so the Python loop's contact forces are bit for bit what they were (its traces of every
shipped config byte-identical).
"""
from __future__ import annotations

from dataclasses import dataclass


import dartpy as dart
from repro.jit import njit
import numpy as np

from repro.schema import ContactCfg
from repro.model.robot import SIDES, cross_rows
from repro.sim.ground import GROUND_Z

_WORLD = dart.dynamics.Frame.World()
G = 9.81  # m/s^2, gravity's magnitude (repro.sim.world's)
GROUND, K, C, K_T, C_T, MU = range(6)  # the entries of ``contact_params``


def contact_params(cfg: ContactCfg, ground_z: float = GROUND_Z) -> np.ndarray:
    """The kernels' parameters (g m, k N/m, c N s/m, k_t N/m, c_t N s/m, mu), in the GROUND ... MU order."""
    return np.array([ground_z, cfg.stiffness, cfg.damping, cfg.tangential_stiffness, cfg.tangential_damping,
                     cfg.friction], dtype=float)


def rest_penetration(mass: float, cfg: ContactCfg, n_corners: int = 8) -> float:
    """d_0 = m g_0 / (n k) (m): the depth at which the n corners' springs carry the weight m g_0 at rest."""
    return mass * G / (n_corners * cfg.stiffness)


@njit(error_model="python")
def corners(T, V, feet, corners_local, P, Vc):
    """World positions P and velocities Vc ((n_feet*4) x 3, m and m/s) of the sole corners, into P and Vc.

    p = R c + o, v = v_o + w x (p - o), with T (nb x 4 x 4) and V (nb x 6, [w; v_o], world frame)
    of a set of bodies, ``feet`` the soles' indices in them and ``corners_local`` (n_feet x 4 x 3, m)
    the corners in each foot's frame.
    """
    for k in range(feet.shape[0]):
        b = feet[k]
        for i in range(corners_local.shape[1]):
            r = k * corners_local.shape[1] + i
            c = corners_local[k, i]
            for a in range(3):
                P[r, a] = T[b, a, 0] * c[0] + T[b, a, 1] * c[1] + T[b, a, 2] * c[2] + T[b, a, 3]
            dx, dy, dz = P[r, 0] - T[b, 0, 3], P[r, 1] - T[b, 1, 3], P[r, 2] - T[b, 2, 3]
            w = V[b]
            Vc[r, 0] = w[3] + (w[1] * dz - w[2] * dy)
            Vc[r, 1] = w[4] + (w[2] * dx - w[0] * dz)
            Vc[r, 2] = w[5] + (w[0] * dy - w[1] * dx)


@njit(error_model="python")
def corner_forces(P, Vc, params, anchor, F, active):
    """Forces of the ground on the robot at each corner (N, world), into F; ``active`` the touching corners.

    The normal spring-damper and the Coulomb slip of the module docstring, for corner positions P
    and velocities Vc ((n_feet*4) x 3, m and m/s). ``params`` = ``contact_params`` (g, k, c, k_t,
    c_t, mu); ``anchor`` ((n_feet*4) x 2, m) holds the tangential rest points, NaN in the air, and
    is updated: set at touchdown, slid on slip, NaN at lift-off.
    """
    ground, k, c, kt, ct, mu = params[GROUND], params[K], params[C], params[K_T], params[C_T], params[MU]
    for r in range(P.shape[0]):
        if not P[r, 2] < ground:
            active[r] = False
            anchor[r, 0] = np.nan
            anchor[r, 1] = np.nan
            F[r, 0] = F[r, 1] = F[r, 2] = 0.0
            continue
        active[r] = True
        if np.isnan(anchor[r, 0]):
            anchor[r, 0] = P[r, 0]
            anchor[r, 1] = P[r, 1]
        fx = -kt * (P[r, 0] - anchor[r, 0]) - ct * Vc[r, 0]
        fy = -kt * (P[r, 1] - anchor[r, 1]) - ct * Vc[r, 1]
        fn = max(-k * (P[r, 2] - ground) - c * Vc[r, 2], 0.0)  # k d - c v_z, never pulling
        norm = np.sqrt(fx * fx + fy * fy)
        limit = mu * fn
        if norm > limit:  # slip: the spring held at the friction limit, the anchor slides
            s = limit / norm
            fx *= s
            fy *= s
            anchor[r, 0] = P[r, 0] + fx / kt
            anchor[r, 1] = P[r, 1] + fy / kt
        F[r, 0], F[r, 1], F[r, 2] = fx, fy, fn


@njit(error_model="python")
def foot_wrenches(T, feet, n_corners, P, F, W):
    """Each foot's wrench W[k] = [M_k; F_k] (N m, N; world frame) about its origin o_k, into W (n_feet x 6).

    F_k = sum_i f_i over the foot's corners, M_k = sum_i (p_i - o_k) x f_i, o_k = T[feet[k], :3, 3]
    (T as in ``corners``); P, F the corners' positions (m) and forces (N), n_corners per foot.
    """
    for k in range(feet.shape[0]):
        b = feet[k]
        for a in range(6):
            W[k, a] = 0.0
        for i in range(n_corners):
            r = k * n_corners + i
            dx, dy, dz = P[r, 0] - T[b, 0, 3], P[r, 1] - T[b, 1, 3], P[r, 2] - T[b, 2, 3]
            fx, fy, fz = F[r, 0], F[r, 1], F[r, 2]
            W[k, 0] += dy * fz - dz * fy
            W[k, 1] += dz * fx - dx * fz
            W[k, 2] += dx * fy - dy * fx
            W[k, 3] += fx
            W[k, 4] += fy
            W[k, 5] += fz


@njit(error_model="python")
def generalized_forces(T, J, feet, n_corners, P, F, push, pelvis, tau, out):
    """out = [0; tau] + sum over feet J_k^T [M_k; F_k] + J_pelvis^T [0; push] (N, N m), the compiled loop's forces.

    The foot wrenches of ``foot_wrenches`` mapped through each foot's world Jacobian at its
    origin (J, nb x 6 x ndofs, [angular; linear] rows), the push (N, world) through the pelvis
    origin's, and the joint torques tau (N m) on the joint coordinates.
    """
    n = out.shape[0]
    n_base = n - tau.shape[0]
    for j in range(n_base):
        out[j] = 0.0
    for j in range(tau.shape[0]):
        out[n_base + j] = tau[j]
    W = np.empty((feet.shape[0], 6))
    foot_wrenches(T, feet, n_corners, P, F, W)
    for k in range(feet.shape[0]):
        b = feet[k]
        for j in range(n):
            s = 0.0
            for a in range(6):
                s += J[b, a, j] * W[k, a]
            out[j] += s
    if push[0] != 0.0 or push[1] != 0.0 or push[2] != 0.0:
        for j in range(n):
            out[j] += J[pelvis, 3, j] * push[0] + J[pelvis, 4, j] * push[1] + J[pelvis, 5, j] * push[2]


@dataclass
class ContactState:
    """Per-corner result of one evaluation, world frame (both backends: this module's and repro.sim.dart_contact's)."""

    points: np.ndarray  # (n_feet*4) x 3 corner positions, m
    forces: np.ndarray  # (n_feet*4) x 3 forces of the ground on the robot, N
    active: np.ndarray  # bool per corner
    transforms: np.ndarray | None = None  # n_feet x 4 x 4 foot poses at evaluation (None: not known)
    velocities: np.ndarray | None = None  # (n_feet*4) x 3 corner velocities at evaluation, m/s (None: not known)


class CornerSprings:
    """The corner springs in the Python loop: DART's foot poses and velocities in, the kernels, DART's external forces out.

    Per physics step (``evaluate``, then ``apply``): one transform and one spatial velocity per foot
    from DART, the corners' positions and velocities from them in numpy, one call of
    ``corner_forces``, one of ``foot_wrenches``, and one ``addExtForce`` plus one ``addExtTorque``
    per touching foot. Each evaluation returns fresh arrays (the energy book keeps them).
    """

    def __init__(self, robot, cfg: ContactCfg, ground_z: float = GROUND_Z):
        self.robot, self.cfg, self.ground_z = robot, cfg, ground_z
        self.feet = [robot.feet[s] for s in SIDES]
        self._bodies = [f.body for f in self.feet]
        self._index = np.arange(len(self.feet), dtype=np.int64)  # the feet in the per-foot transforms
        self._corners_local = np.array([f.corners_local for f in self.feet])  # n_feet x 4 x 3, m
        self.n_corners = self._corners_local.shape[1]
        self.params = contact_params(cfg, ground_z)
        self.anchor = np.full((len(self.feet) * self.n_corners, 2), np.nan)  # m, x-y; NaN in the air
        self._wrench = np.zeros((len(self.feet), 6))
        self._zero3 = np.zeros(3)  # offset of the applied force: the body origin

    def _corners(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """World positions and velocities of all corners ((n_feet*4) x 3, m and m/s) and the feet's transforms.

        p = R c + o and v = v_o + w x (p - o) (``corners``' formulas) on one world transform and one
        spatial velocity ([w; v_o]) per foot from DART, in numpy: the Python loop's kinematics, the
        operations of ``Robot.points_world`` and ``Robot.points_velocity`` (module docstring: why not ``corners``).
        """
        T = np.array([b.getTransform().matrix() for b in self._bodies])  # n_feet x 4 x 4
        o = T[:, None, :3, 3]
        P = self._corners_local @ T[:, :3, :3].transpose(0, 2, 1) + o
        V6 = np.array([b.getSpatialVelocity(_WORLD, _WORLD) for b in self._bodies])[:, None]
        V = V6[..., 3:] + cross_rows(V6[..., :3], P - o)
        return P.reshape(-1, 3), V.reshape(-1, 3), T

    def corner_velocities(self) -> np.ndarray:
        """Velocities of all corners now ((n_feet*4) x 3, m/s, world), as ``evaluate`` records them."""
        return self._corners()[1]

    def evaluate(self) -> ContactState:
        """Corner forces of the ground on the robot for the current state (``corner_forces``)."""
        P, Vc, T = self._corners()
        F = np.empty_like(P)
        active = np.empty(len(P), dtype=np.bool_)
        corner_forces(P, Vc, self.params, self.anchor, F, active)
        return ContactState(P, F, active, T, Vc)

    def apply(self, state: ContactState) -> None:
        """Add the corner forces to the feet as one force and one moment per touching foot (``foot_wrenches``).

        The moment is about each foot's origin when the state was evaluated (now, if the state does not record it).
        """
        act = state.active.tolist()
        nc = self.n_corners
        touching = [k for k in range(len(self.feet)) if any(act[nc * k:nc * k + nc])]
        if not touching:
            return
        T = state.transforms if state.transforms is not None else self._corners()[2]
        W = self._wrench
        foot_wrenches(T, self._index, nc, state.points, state.forces, W)
        for k in touching:
            body = self._bodies[k]
            body.addExtForce(W[k, 3:], self._zero3, False, True)
            body.addExtTorque(W[k, :3], False)
