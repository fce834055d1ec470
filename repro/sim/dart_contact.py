"""DART's own contact: collision detection and constraint-based contact with Coulomb friction.

The analogue of the simulator of model II in the paper (Sec. V-A: "the ground contact is modeled
in an advanced way [23]", exact Coulomb friction with constraints): a welded ground box whose top
face is z = ``ground_z``, the robot's box collision shapes (the soles; model II's hands too),
DART's own collision detector (``DARTCollisionDetector``: FCL, DART's default, let the sole
forces chatter, docs/model_ii.md) and its constraint solver (an LCP with a friction pyramid) resolving non-penetration and Coulomb
friction |f_t| <= mu f_n at every contact, mu = ``sim.contact.friction`` on both shapes.

The runner reads contacts per sole corner (``ContactState``, as ``CornerSprings`` gives them), so
each foot's DART contacts are aggregated onto its 4 sole corners:

  F = sum_i f_i (the foot's total force of the ground on the robot, N, world frame),
  p = sum_i f_z,i p_i / sum_i f_z,i (its centre of pressure, m),

and corner k gets f_k = w_k F with the bilinear weights of p in the sole rectangle (foot frame,
u from heel to toe, v from right to left): w = ((1-u)(1-v), (1-u)v, uv, u(1-v)) for heel-right,
heel-left, toe-left, toe-right. Then sum_k f_k = F and the centre of pressure of the corner
forces is p (bilinear interpolation reproduces affine functions), w_k >= 0 for p on the sole.
Lost: the foot's friction moment about the vertical (the corner forces are parallel to F).

Timing: DART computes the contact forces inside ``world.step()``, for that step. The state that
``evaluate()`` returns before a step is completed in place by ``after_step()`` (called by
``Simulation.step_dynamics``) with the forces DART applied during that step, so the runner's
per-step force sum (the trace's grf_*, Newton's law) and its contact flags refer to the step
just taken, as they do for the corner springs (whose forces are known before the step).

Contacts of any other robot body with the ground are recorded in ``foreign_contacts`` (body
names) and reported as a fall (shared/CONTRACT.md: "any body other than the soles touches the
ground"). The robot's self-collision stays off (DART's default).

Differs from the paper: the paper's model II simulator [23] (SD/FAST with a contact model of
its own) is not available; DART's LCP contact is its stand-in.
"""
from __future__ import annotations

import math

import dartpy as dart
import numpy as np

from repro.control.rotations import body_points_into
from repro.jit import njit, py_max, py_min
from repro.schema import ContactCfg
from repro.model.robot import SIDES, Robot
from repro.sim.contact import ContactState
from repro.sim.ground import GROUND_Z

GROUND_SIZE = (20.0, 20.0, 0.1)  # m, the ground box (x, y, thickness); its top face is the ground
REST_PENETRATION = 1e-5  # m, the soles' depth in the ground at rest under DART's contact (measured, 1 ms step)
# s: a foot that loses all its DART contacts for less than this keeps its contact flags. Rigid
# contact rocks a loaded sole at the micrometre level; when it comes level exactly at the ground
# surface the detector, which needs overlap, finds nothing for a step and the foot is unloaded
# for that step (measured: 20 of the 20000 foot-steps of the 10 s squat_full_body at 1 ms, 33 of
# 40000 in model I's squat at 0.5 ms). A force sensor would not see it; the step's force (zero)
# is kept as DART gives it.
CONTACT_HOLD = 0.002
FORCE_EPS = 1e-9  # N: a foot touching with less vertical force carries none (its CoP is undefined)


def ground_skeleton(friction: float, ground_z: float = GROUND_Z):
    """A welded skeleton with one box shape whose top face is z = ground_z (m), friction mu."""
    ground = dart.dynamics.Skeleton("ground")
    _, body = ground.createWeldJointAndBodyNodePair(None)
    body.setName("ground")
    node = body.createShapeNode(dart.dynamics.BoxShape(np.array(GROUND_SIZE)))
    node.createVisualAspect()
    node.createCollisionAspect()
    node.createDynamicsAspect().setFrictionCoeff(friction)
    T = dart.math.Isometry3()
    T.set_translation(np.array([0.0, 0.0, ground_z - GROUND_SIZE[2] / 2]))
    node.setRelativeTransform(T)
    return ground


@njit
def bilinear_weights(u: float, v: float) -> tuple[float, float, float, float]:
    """Weights of the corners heel-right, heel-left, toe-left, toe-right at (u, v) in [0, 1]^2."""
    return (1 - u) * (1 - v), (1 - u) * v, u * v, u * (1 - v)


@njit
def corner_view(raw, T, corners_local, sizes, points, forces, active) -> None:
    """The per-corner view of one step's DART contacts (module docstring), into ``points``, ``forces``, ``active``
    ((n_feet 4) x 3, and one flag per corner).

    ``raw`` one row per contact on a sole, in DART's order: the foot index, the sign of DART's force on the robot
    (-1 when the ground is object 1), the force (N) and the point (m); ``T`` the feet's transforms (n_feet x 4 x 4),
    ``corners_local`` their sole corners (n_feet x 4 x 3, m), ``sizes`` their soles' length and width (m).

    The bits of the numpy form this replaced: F and sum f_z p summed contact by contact in DART's order; the
    corners as numpy's ``corners_local @ T[:, :3, :3].transpose(0, 2, 1) + T[:, None, :3, 3]`` (OpenBLAS's dgemm:
    ``body_points_into``); the centre of pressure in the foot frame as numpy's ``T[k, :3, :3].T @ d``, whose sums
    run left to right (dgemv; measured equal on 20,000 random transforms, tests/test_dart_contact.py); u and v as
    Python's min(max(x, 0), 1); a touching foot without load flags the corner nearest each contact point (the
    first of equal distances, np.argmin's)."""
    nf, nr = T.shape[0], raw.shape[0]
    F, Fp, touched = np.zeros((nf, 3)), np.zeros((nf, 2)), np.zeros(nf, dtype=np.int64)
    for i in range(nr):
        k = int(raw[i, 0])
        s = raw[i, 1]
        fx, fy, fz = s * raw[i, 2], s * raw[i, 3], s * raw[i, 4]
        F[k, 0], F[k, 1], F[k, 2] = F[k, 0] + fx, F[k, 1] + fy, F[k, 2] + fz
        Fp[k, 0], Fp[k, 1] = Fp[k, 0] + fz * raw[i, 5], Fp[k, 1] + fz * raw[i, 6]
        touched[k] += 1
    for k in range(nf):
        body_points_into(T[k], corners_local[k], 4, points[4 * k:4 * k + 4])
        for j in range(4):
            forces[4 * k + j, 0] = forces[4 * k + j, 1] = forces[4 * k + j, 2] = 0.0
            active[4 * k + j] = False
        if touched[k] == 0:
            continue
        if F[k, 2] > FORCE_EPS:
            d0, d1, d2 = Fp[k, 0] / F[k, 2] - T[k, 0, 3], Fp[k, 1] / F[k, 2] - T[k, 1, 3], 0.0 - T[k, 2, 3]
            local0 = (T[k, 0, 0] * d0 + T[k, 1, 0] * d1) + T[k, 2, 0] * d2
            local1 = (T[k, 0, 1] * d0 + T[k, 1, 1] * d1) + T[k, 2, 1] * d2
            u = py_min(py_max((local0 - corners_local[k, 0, 0]) / sizes[k, 0], 0.0), 1.0)
            v = py_min(py_max((local1 - corners_local[k, 0, 1]) / sizes[k, 1], 0.0), 1.0)
            w = bilinear_weights(u, v)
            for j in range(4):
                forces[4 * k + j, 0], forces[4 * k + j, 1], forces[4 * k + j, 2] = w[j] * F[k, 0], w[j] * F[k, 1], w[j] * F[k, 2]
                active[4 * k + j] = w[j] > 0.0
        else:  # touching without load: the corners nearest the contact points, no force
            for i in range(nr):
                if int(raw[i, 0]) != k:
                    continue
                best, nearest = np.inf, 0
                for j in range(4):
                    dx, dy, dz = points[4 * k + j, 0] - raw[i, 5], points[4 * k + j, 1] - raw[i, 6], points[4 * k + j, 2] - raw[i, 7]
                    dist = math.sqrt((dx * dx + dy * dy) + dz * dz)
                    if dist < best:
                        best, nearest = dist, j
                active[4 * k + nearest] = True


@njit
def hold_flags(active, t, last_touch, last_mask, hold) -> int:
    """CONTACT_HOLD on one step's flags (one per corner, 4 per foot), in place: a foot with contacts records the time
    and its flags; a foot without any, less than ``hold`` s (+ 1e-12) after its last, takes its last flags. Returns
    the number of feet whose flags were kept so."""
    held = 0
    for k in range(last_touch.shape[0]):
        any_ = False
        for j in range(4):
            any_ = any_ or active[4 * k + j]
        if any_:
            last_touch[k] = t
            for j in range(4):
                last_mask[k, j] = active[4 * k + j]
        elif t - last_touch[k] <= hold + 1e-12:
            for j in range(4):
                active[4 * k + j] = last_mask[k, j]
            held += 1
    return held


class DartContact:
    """DART's constraint contact for one robot; ``evaluate`` gives the per-corner view of it."""

    def __init__(self, robot: Robot, cfg: ContactCfg, world, ground_z: float = GROUND_Z):
        self.robot, self.cfg, self.world, self.ground_z = robot, cfg, world, ground_z
        self.ground = ground_skeleton(cfg.friction, ground_z)
        world.addSkeleton(self.ground)
        world.getConstraintSolver().setCollisionDetector(dart.collision.DARTCollisionDetector())
        robot.skel.setSelfCollisionCheck(False)
        for i in range(robot.skel.getNumBodyNodes()):
            for node in robot.skel.getBodyNode(i).getShapeNodes():
                if node.hasCollisionAspect():
                    aspect = node.getDynamicsAspect() if node.hasDynamicsAspect() else node.createDynamicsAspect()
                    aspect.setFrictionCoeff(cfg.friction)
                    aspect.setRestitutionCoeff(0.0)
        self.feet = [robot.feet[s] for s in SIDES]
        self._foot_index = {f.body.getName(): k for k, f in enumerate(self.feet)}
        self._corners_local = np.array([f.corners_local for f in self.feet])  # n_feet x 4 x 3, m
        self._sizes = np.array([(f.length, f.width) for f in self.feet])  # n_feet x 2: sole length, width, m
        self.foreign_contacts: list[str] = []  # robot bodies other than the soles that touched the ground
        self.n_contacts = 0  # DART contacts in the last step
        self._state: ContactState | None = None
        self._last_touch = np.full(len(self.feet), -np.inf)  # s, time of each foot's last DART contact
        self._last_mask = np.zeros((len(self.feet), 4), dtype=bool)  # its corner flags then
        self.held_steps = 0  # foot-steps whose flags CONTACT_HOLD kept (a count for docs/model_ii.md)
        self._latest: ContactState | None = None  # None until the first step
        self._owners = self._shape_owners()

    def _detect(self):
        """The contacts of the current configuration without stepping (forces zero)."""
        solver = self.world.getConstraintSolver()
        result = dart.collision.CollisionResult()
        solver.getCollisionGroup().collide(solver.getCollisionOption(), result)
        return result

    def _shape_owners(self) -> dict:
        """id of each collision shape node -> (foot index or None, body name, whether it is the ground's).

        The nodes are kept (``self._shape_nodes``), so dartpy hands back the same Python objects for them from a
        contact's ``getShapeFrame()``: 0.25 us a call, where a new wrapper and its ``getName()`` cost 13 us
        (measured), about 16 times per step."""
        owners, self._shape_nodes = {}, []
        for skel in (self.robot.skel, self.ground):
            for i in range(skel.getNumBodyNodes()):
                body = skel.getBodyNode(i)
                for node in body.getShapeNodes():
                    if node.hasCollisionAspect():
                        self._shape_nodes.append(node)
                        owners[id(node)] = (self._foot_index.get(body.getName()), body.getName(), skel is self.ground)
        return owners

    def _owner(self, frame) -> tuple:
        """(foot index or None, body name, ground's) of a contact's shape frame; by name for a wrapper not seen before."""
        hit = self._owners.get(id(frame))
        if hit is None:
            name = frame.getName()
            hit = next(self._owners[id(n)] for n in self._shape_nodes if n.getName() == name)
        return hit

    def _from_collisions(self, result) -> ContactState:
        """Per-corner state from a collision result (module docstring); records foreign contacts.

        Python reads each contact (its sole, the side DART's force acts on, the force and the point: dartpy hands
        over one object per contact), ``corner_view`` does the rest."""
        owner = self._owner
        contacts = result.getContacts()
        raw = []  # per sole contact: foot index, sign of DART's force on the robot, force (N), point (m)
        for c in contacts:
            # DART's contact force acts on object 1; the robot's side gets it or its reaction
            k, name, ground = owner(c.collisionObject1.getShapeFrame())
            sign = 1.0
            if ground:
                k, name, ground = owner(c.collisionObject2.getShapeFrame())
                sign = -1.0
            if k is None:
                if not ground and name not in self.foreign_contacts:  # a robot body other than a sole
                    self.foreign_contacts.append(name)
                continue
            raw.append((k, sign, *c.force.tolist(), *c.point.tolist()))
        self.n_contacts = len(contacts)
        T = np.array([f.body.getTransform().matrix() for f in self.feet])  # n_feet x 4 x 4
        n_feet = len(self.feet)
        points, forces = np.empty((n_feet * 4, 3)), np.empty((n_feet * 4, 3))
        active = np.empty(n_feet * 4, dtype=np.bool_)
        corner_view(np.array(raw, dtype=np.float64).reshape(-1, 8), T, self._corners_local, self._sizes, points,
                    forces, active)
        return ContactState(points, forces, active)

    def detect(self) -> ContactState:
        """The contacts of the current configuration (before a step: which soles touch, no forces), not completed by
        ``after_step`` (the compiled loop's first state; it copies ``latest`` after each step itself)."""
        return self._from_collisions(self._detect())

    def evaluate(self) -> ContactState:
        """The contacts of the last step (before the first step: which soles touch, no forces).

        The returned state is completed in place by ``after_step`` with the next step's contacts.
        """
        s = self._latest if self._latest is not None else self.detect()
        self._state = ContactState(s.points.copy(), s.forces.copy(), s.active.copy())
        return self._state

    def apply(self, state: ContactState) -> None:
        """Nothing to do: DART's constraint solver applies the contact forces inside the step."""

    def after_step(self) -> None:
        """Read the step's contacts; overwrite the state ``evaluate`` returned before it.

        A foot that had contacts less than CONTACT_HOLD ago keeps its corners' contact flags
        (with the step's forces, zero for it): see CONTACT_HOLD.
        """
        latest = self._from_collisions(self.world.getLastCollisionResult())
        self.held_steps += hold_flags(latest.active, float(self.world.getTime()), self._last_touch, self._last_mask,
                                      CONTACT_HOLD)
        self._latest = latest
        if self._state is not None:
            self._state.points[:] = self._latest.points
            self._state.forces[:] = self._latest.forces
            self._state.active[:] = self._latest.active

    @property
    def latest(self) -> ContactState | None:
        """The contacts of the last step (``after_step``'s reading; None before the first step)."""
        return self._latest

    def fall_reason(self) -> str | None:
        """Why the run has fallen by its contacts (a body other than the soles on the ground), or None."""
        if self.foreign_contacts:
            return f"{', '.join(self.foreign_contacts)} touched the ground (DART contact)"
        return None
