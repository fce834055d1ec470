"""Do flat-footed steps of model I exist, steady and after a push? Trajectory optimisation (CasADi, IPOPT; issue 20).

``repro.feasibility.core`` asks what a swing costs a flat stance sole when the rest of the body moves in one of two fixed
ways. This module searches over the motions instead. One step of a steady gait is a trajectory of model I's sagittal
coordinates z = (pelvis x, z and pitch; hip, knee and ankle pitch of both legs; the HAT's pitch) on N knots over the
step time T, with

- the stance (right) sole flat and fixed, its centre at the origin; the pelvis upright (``pelvis_pitch``: or within
  a band), as the paper's controllers hold it;
- the swing (left) sole flat, leaving the old foothold -L at knot 0 and landing at +L at the step's end, at least
  ``CLEARANCE`` sin^2(pi t / T) above the ground in between (so D = 2 L, the speed L / T), at most ``TOUCH_SPEED``
  over the first and the last interval (it leaves and lands at rest: no impact at the exchange);
- the steady gait's periodicity: the next step is this one with the legs exchanged and moved by L
  (knot N + j = swap(knot j) + L), which also gives every difference at the ends;
- the dynamics: Lagrange's equations on the knots (kinetic energy of every body's mass and pitch inertia, gravity;
  the momenta dT/dz' at the half knots, their rates at the knots), Q = S^T tau + J^T W, with W = (F_x, F_z, M_y)
  the ground's wrench on the stance sole centre, found from the pelvis's three rows; the centre of pressure is
  p_x = -M_y / F_z;
- the ground: MIN_NORMAL M g <= F_z <= ``MAX_NORMAL`` M g, |F_x| <= mu F_z;
- the URDF's joint limits.

``solve_push_recovery`` strings several such steps together after a push (no anticipation, free footholds, a
steady last step); ``steps_table`` and ``recovery_table`` are the cases REPORT.md shows.

Two objectives: ``objective="cop"`` minimises the largest |p_x| (joint torques free); ``"torque"`` minimises the
largest |tau_j| / effort_j with |p_x| <= 0.075 m (the whole 0.15 m sole). A value <= 0.075 m, or <= 1, means that
such a step exists within the model: IPOPT found one. A local optimum above it means that IPOPT, from its start (the
pelvis on its line, the swing on a quintic), found none: evidence, not a proof. Left out: double support, a rolling
or tilting sole, the lateral plane (the support's roll moment), and the controller: this is the motion, not how to
get it. ``tests/test_feasibility.py`` checks the dynamics against DART's inverse dynamics.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from repro.feasibility.core import ANKLE_HEIGHT, G, SOLE_AHEAD, SOLE_HALF, leg_ik
from repro.model.build_urdf import HIP_Y
from repro.symbolic.kinematics import SymbolicKinematics
from repro.symbolic.urdf import parse_urdf

JOINTS = ("left_hip_pitch", "left_knee_pitch", "left_ankle_pitch", "right_hip_pitch", "right_knee_pitch",
          "right_ankle_pitch", "torso_pitch")
NZ = 3 + len(JOINTS)  # pelvis x, z, pitch, then JOINTS
SWAP = (0, 1, 2, 6, 7, 8, 3, 4, 5, 9)  # z with the legs exchanged
CLEARANCE = 0.02  # m, the least swing-sole height at mid-step (times sin^2(pi t / T))
TOUCH_SPEED = 0.1  # m/s, the swing sole's largest speed over the step's first and last intervals
MIN_NORMAL, MAX_NORMAL = 0.05, 3.0  # the ground's normal force between these many weights (no impulsive exchange)
KNOTS = 40
MIN_COM_FRACTION = 0.9  # of the steady gait's mean CoM height: the recovery's CoM stays above it (a walk, not a crouch)


def _pitch(R):
    """The pitch angle of a rotation about y (every joint here turns about y)."""
    return ca.atan2(R[0, 2], R[0, 0])


def _rot_y(a):
    c, s = ca.cos(a), ca.sin(a)
    return ca.vertcat(ca.horzcat(c, 0, s), ca.horzcat(0, 1, 0), ca.horzcat(-s, 0, c))


class PlanarModel:
    """Model I's sagittal coordinates z (``NZ``) and, as CasADi functions: the CoM, the soles (centre x, z and
    pitch of the left and right sole), the stance sole's Jacobian, the momenta dT/dz', dT/dz and dV/dz."""

    def __init__(self, urdf_path):
        model = parse_urdf(urdf_path)
        kin = SymbolicKinematics(model)
        q, R_b, p_b = kin.symbols
        z, zd = ca.SX.sym("z", NZ), ca.SX.sym("zd", NZ)
        full = [0] * kin.n_joints
        for k, name in enumerate(JOINTS):
            full[kin.joint_names.index(name)] = z[3 + k]
        subs = ([q, R_b, p_b], [ca.vertcat(*full), _rot_y(z[2]), ca.vertcat(z[0], 0, z[1])])
        self.mass = model.mass
        self.limits = {j.name: j.limits for j in model.joints if j.name in JOINTS and j.limits is not None}
        c, T, V = 0, 0, 0
        for name, link in model.links.items():
            if link.mass <= 0:
                continue
            R, p = kin.frames[name]
            r, Rz = ca.substitute([p + R @ ca.DM(link.com), R], *subs)
            v, w = ca.jtimes(r, z, zd), ca.jtimes(_pitch(Rz), z, zd)
            c = c + link.mass * r
            T = T + 0.5 * link.mass * ca.dot(v, v) + 0.5 * float(link.inertia[1, 1]) * w * w
            V = V + link.mass * G * r[2]
        self.com = ca.Function("com", [z], [c / self.mass])
        self.p = ca.Function("p", [z, zd], [ca.gradient(T, zd)])
        self.dTdz = ca.Function("dTdz", [z, zd], [ca.gradient(T, z)])
        self.dVdz = ca.Function("dVdz", [z], [ca.gradient(V, z)])
        soles = []
        for side in ("left", "right"):
            R, p = kin.frames[f"{side}_foot"]
            centre, Rz = ca.substitute([p + R @ ca.DM([SOLE_AHEAD, 0.0, -ANKLE_HEIGHT]), R], *subs)
            soles.append(ca.vertcat(centre[0], centre[2], _pitch(Rz)))
        self.soles = ca.Function("soles", [z], [ca.vertcat(*soles)])  # left x, z, pitch; right x, z, pitch
        # each sole's Jacobian (3 x NZ: its centre's x, z and its pitch), left then right
        self.J_soles = tuple(ca.Function(f"J_{side}", [z], [ca.jacobian(sole, z)])
                             for side, sole in zip(("left", "right"), soles))


def extend(Z, k: int, step: float):
    """Knot k of the periodic gait from the step's knots Z (N of them, columns or rows): beyond the step, the legs
    exchanged and moved by +-step."""
    n = Z.shape[1] if isinstance(Z, ca.MX) else len(Z)
    shift = np.zeros(NZ)
    shift[0] = step
    if 0 <= k < n:
        return Z[:, k] if isinstance(Z, ca.MX) else np.asarray(Z[k])
    j, sign = (k + n, -1.0) if k < 0 else (k - n, 1.0)
    if isinstance(Z, ca.MX):
        return _swap_world(Z[:, j], sign * step)
    return np.asarray(Z[j])[list(SWAP)] + sign * shift


def dynamics_at(model: PlanarModel, zm, z0, zp, h: float):
    """Q (NZ), the generalised force the motion through knots zm, z0, zp (h apart) needs: Lagrange's equations with
    the momenta at the half knots."""
    a, b = (zm + z0) / 2, (z0 + zp) / 2
    va, vb = (z0 - zm) / h, (zp - z0) / h
    return (model.p(b, vb) - model.p(a, va)) / h - (model.dTdz(a, va) + model.dTdz(b, vb)) / 2 + model.dVdz(z0)


def wrench_and_torques(model: PlanarModel, z0, Q, stance: int = 1):
    """The ground's wrench W = (F_x, F_z, M_y) on the stance sole centre (``stance``: 0 left, 1 right) from the pelvis's
    three rows of Q = S^T tau + J^T W, and the joint torques tau = Q_joints - J_joints^T W."""
    J = model.J_soles[stance](z0)
    W = ca.solve(J[:, :3].T, Q[:3]) if isinstance(Q, (ca.MX, ca.SX)) else np.linalg.solve(np.asarray(J[:, :3]).T, np.asarray(Q[:3]).ravel())
    tau = Q[3:] - J[:, 3:].T @ W
    return W, tau


def _joint_limits(opti, model: PlanarModel, zk) -> None:
    """The URDF's limits on the knot's joints."""
    for i, name in enumerate(JOINTS):
        if name in model.limits:
            lo, hi = model.limits[name]
            opti.subject_to(opti.bounded(lo, zk[3 + i], hi))


def _smoothness(knot, n: int):
    """The sum of squared second differences over knots 0..n-1 (``knot(k)`` beyond them too): the NLPs' small
    regulariser."""
    reg = 0
    for k in range(n):
        reg = reg + ca.sumsqr(knot(k + 1) - 2 * knot(k) + knot(k - 1))
    return reg


def _solve(opti, max_iter: int, tol: float):
    """IPOPT on ``opti``, quietly: (the solution, or the last iterate when it failed; whether it converged)."""
    opti.solver("ipopt", {"print_time": False}, {"print_level": 0, "max_iter": max_iter, "tol": tol, "sb": "yes"})
    try:
        sol, ok = opti.solve(), True
    except RuntimeError:
        sol, ok = opti.debug, False
    return sol, ok and bool(opti.stats()["success"])


def initial_guess(distance: float, step_time: float, com_height: float, knots: int = KNOTS) -> np.ndarray:
    """The pelvis on the CoM's line, the swing sole on ``repro.feasibility.core.swing_path``'s quintic (knots x NZ)."""
    from repro.feasibility.core import swing_path

    at = swing_path(distance, step_time, 0.05)
    hip_z = com_height - 0.11  # m, about the pelvis height at that CoM height (SwingModel.standing_base)
    out = np.zeros((knots, NZ))
    for k in range(knots):
        cx, (sx, sz), (tx, tz) = at(step_time * k / knots)
        out[k, 0], out[k, 1] = cx, hip_z
        out[k, 3:6] = leg_ik(sx - cx - SOLE_AHEAD, sz + ANKLE_HEIGHT - hip_z)
        out[k, 6:9] = leg_ik(tx - cx - SOLE_AHEAD, tz + ANKLE_HEIGHT - hip_z)
    return out


@dataclass
class StepResult:
    """One (D, T) solved: the objective's value and what the motion asks (SI units)."""

    distance: float  # m, D = 2 L
    step_time: float  # s
    objective: str
    converged: bool  # IPOPT's status was a success
    cop: float  # m, the largest |p_x| over the knots
    torque_ratio: float  # 1, the largest |tau_j| / effort_j
    peak_torque: dict = field(default_factory=dict)  # N m per joint
    friction: float = 0.0  # 1, the largest |F_x| / F_z
    normal: tuple = (0.0, 0.0)  # the smallest and largest F_z over the weight
    hat_pitch: float = 0.0  # rad, the HAT's pitch excursion (peak to peak)
    solution: np.ndarray | None = None  # knots x NZ

    @property
    def exists(self) -> bool:
        """IPOPT converged to a step within the sole (and, for "torque", within the efforts)."""
        ok = self.converged and self.cop <= SOLE_HALF + 1e-6
        return ok and (self.objective == "cop" or self.torque_ratio <= 1.0 + 1e-6)


def solve_step(model: PlanarModel, distance: float, step_time: float, com_height: float, efforts: dict,
               objective: str = "torque", mu: float = 1.0, knots: int = KNOTS, pelvis_pitch: float = 0.0,
               guess: np.ndarray | None = None) -> StepResult:
    """The NLP of the module docstring for one (D, T); ``efforts``: the URDF effort (N m) of each of ``JOINTS``."""
    if objective not in ("cop", "torque"):
        raise ValueError(f"objective must be 'cop' or 'torque', not {objective!r}")
    step = distance / 2
    h = step_time / knots
    opti = ca.Opti()
    Z = opti.variable(NZ, knots)
    s = opti.variable()
    effort = ca.DM([efforts[name] for name in JOINTS])
    mg = model.mass * G
    out = []  # per knot: F_x, F_z, p_x, tau (7)
    for k in range(knots):
        zk = extend(Z, k, step)
        sole = model.soles(zk)
        opti.subject_to([sole[3] == 0, sole[4] == 0, sole[5] == 0, sole[2] == 0])  # stance fixed, flat; swing flat
        opti.subject_to(opti.bounded(-pelvis_pitch, zk[2], pelvis_pitch) if pelvis_pitch > 0 else zk[2] == 0)
        if k == 0:
            opti.subject_to([sole[0] == -step, sole[1] == 0])
            first, last = model.soles(extend(Z, 1, step)), model.soles(extend(Z, knots - 1, step))
            for a, b in ((first[0], sole[0]), (first[1], sole[1]), (step, last[0]), (0, last[1])):
                opti.subject_to(opti.bounded(-TOUCH_SPEED * h, a - b, TOUCH_SPEED * h))
        else:
            opti.subject_to(sole[1] >= CLEARANCE * math.sin(math.pi * k / knots) ** 2)
        _joint_limits(opti, model, zk)
        Q = dynamics_at(model, extend(Z, k - 1, step), zk, extend(Z, k + 1, step), h)
        W, tau = wrench_and_torques(model, zk, Q)
        fx, fz, my = W[0], W[1], W[2]
        opti.subject_to([fz >= MIN_NORMAL * mg, fz <= MAX_NORMAL * mg, fx <= mu * fz, -fx <= mu * fz])
        if objective == "cop":
            opti.subject_to([my <= s * fz, -my <= s * fz])
        else:
            opti.subject_to([my <= SOLE_HALF * fz, -my <= SOLE_HALF * fz, tau <= s * effort, -tau <= s * effort])
        out.append(ca.vertcat(fx, fz, -my / fz, tau))
    opti.minimize(s + 1e-4 * _smoothness(lambda k: extend(Z, k, step), knots))
    z0 = initial_guess(distance, step_time, com_height, knots) if guess is None else guess
    opti.set_initial(Z, z0.T)
    opti.set_initial(s, 0.3 if objective == "cop" else 3.0)
    sol, ok = _solve(opti, 3000, 1e-8)
    vals = np.array([np.asarray(sol.value(o)).ravel() for o in out])  # knots x (3 + 7)
    tau = np.abs(vals[:, 3:]).max(axis=0)
    zs = np.asarray(sol.value(Z)).T
    return StepResult(distance, step_time, objective, ok, float(np.abs(vals[:, 2]).max()),
                      float((tau / np.asarray(effort).ravel()).max()),
                      {name: float(t) for name, t in zip(JOINTS, tau)},
                      float((np.abs(vals[:, 0]) / vals[:, 1]).max()),
                      (float(vals[:, 1].min() / mg), float(vals[:, 1].max() / mg)), float(np.ptp(zs[:, 9])), zs)


def dart_check(model: PlanarModel, robot, result: StepResult) -> dict[str, float]:
    """DART's inverse dynamics on the solution's knots (velocities and accelerations by central differences on the
    periodic extension), with the NLP's ground force applied at its centre of pressure on the stance sole: the
    largest difference from the NLP's joint torques (N m) and the largest residual of the pelvis's sagittal rows
    (pitch moment N m, x and z force N), which are zero when the two dynamics agree. The pelvis's roll row is left
    out: the planar model has no lateral balance (the support's roll moment, about 0.09 m x F_z)."""
    Z, n = result.solution, len(result.solution)
    step, h = result.distance / 2, result.step_time / n
    sk = robot.skel
    dof = {name: 6 + i for i, name in enumerate(robot.joint_names)}
    foot = sk.getBodyNode("right_foot")

    def full(z):
        q = np.zeros(sk.getNumDofs())
        q[1], q[3], q[5] = z[2], z[0], z[1]  # FreeJoint: rotation vector (pitch about y), translation
        for name, v in zip(JOINTS, z[3:]):
            q[dof[name]] = v
        return q

    torque_error = residual = 0.0
    for k in range(n):
        zm, z0, zp = (extend(Z, j, step) for j in (k - 1, k, k + 1))
        Q = np.asarray(dynamics_at(model, zm, z0, zp, h)).ravel()
        W, tau = wrench_and_torques(model, z0, Q)
        W, tau = np.asarray(W).ravel(), np.asarray(tau).ravel()
        qm, q0, qp = full(zm), full(z0), full(zp)
        sk.setPositions(q0)
        sk.setVelocities((qp - qm) / (2 * h))
        sk.setAccelerations((qp - 2 * q0 + qm) / h ** 2)
        sk.clearExternalForces()
        sole = np.asarray(model.soles(z0)).ravel()
        foot.setExtForce(np.array([W[0], 0.0, W[1]]), np.array([sole[3] - W[2] / W[1], -HIP_Y, sole[4]]), False, False)
        sk.computeInverseDynamics(True, False, False)
        f = np.asarray(sk.getForces())
        residual = max(residual, float(np.abs(f[[1, 3, 5]]).max()))
        torque_error = max(torque_error, max(abs(float(f[dof[name]]) - t) for name, t in zip(JOINTS, tau)))
    sk.clearExternalForces()
    return {"torque_error": torque_error, "residual": residual}


STEPS = ((0.3, 0.3), (0.6, 0.3), (0.9, 0.3), (0.6, 0.25), (0.8, 0.2), (1.13, 0.25))  # (D m, T s): the paper's gait,
# 1 and 1.5 m/s at 0.3 s steps, 1.2 m/s at 0.25 s, and the point-mass bound's longest swings at 0.2 and 0.25 s
SPEED_STEP_TIME = 0.3  # s, the steady gaits of Fig. 12's speeds (the stepping layer's nominal step)


def steps_table(model: PlanarModel, efforts: dict, com_height: float, mu: float):
    """``solve_step`` with the torque objective on ``STEPS`` and on the steady gaits of Fig. 12's speeds
    (``repro.feasibility.core.SPEEDS`` at ``SPEED_STEP_TIME``): a row per case."""
    import pandas as pd

    from repro.feasibility.core import SPEEDS

    cases = [("step", D, T) for D, T in STEPS] + [("speed", round(2 * v * SPEED_STEP_TIME, 4), SPEED_STEP_TIME)
                                                  for v in SPEEDS]
    rows = []
    for kind, D, T in cases:
        r = solve_step(model, D, T, com_height, efforts, objective="torque", mu=mu)
        rows.append({"case": kind, "distance_m": D, "step_time_s": T, "speed_m_s": round(D / (2 * T), 4),
                     "converged": r.converged, "exists": r.exists, "torque_ratio": r.torque_ratio,
                     "cop_m": r.cop, "friction": r.friction, "normal_min": r.normal[0], "normal_max": r.normal[1],
                     "hat_pitch_rad": r.hat_pitch,
                     **{f"tau_{name}_n_m": t for name, t in r.peak_torque.items()}})
        print(f"{kind} D {D:g} m T {T:g} s: torque ratio {r.torque_ratio:.2f}, converged {r.converged}", flush=True)
    return pd.DataFrame(rows).round(4)


def _sides(s: int):
    """Step s's stance and swing sole indices into ``PlanarModel.soles`` (0 left, 1 right): step 0 stands on the right."""
    return (1, 0) if s % 2 == 0 else (0, 1)


def solve_push_recovery(model: PlanarModel, efforts: dict, com_height: float, step_time: float, steps: int,
                        push: float, push_start: float, push_duration: float = 0.1, speed: float = 0.5,
                        knots: int = 25, mu: float = 1.0, max_step: float = 0.7):
    """A flat-footed recovery from one push, by trajectory optimisation over ``steps`` steps of ``step_time`` s.

    Before t = 0 the robot walks the torque-minimal steady gait of ``speed`` (``solve_step``); a horizontal force
    ``push`` (N, on the pelvis) acts from ``push_start`` for ``push_duration`` s; every step's landing point is free
    (within ``max_step`` of the stance sole), and the last step must be a steady step (the next one would repeat it,
    legs exchanged), so the gait ends walking at a steady speed, whatever it is. The constraints of each knot are
    ``solve_step``'s (soles flat, stance fixed, clearance, landing at rest, the ground's cone and normal force, the
    CoP on the sole, the joint limits) and the torques within the URDF efforts; the objective is the largest torque
    over its effort. Until the push the knots are the steady gait's (no anticipation); the CoM stays above
    ``MIN_COM_FRACTION`` of the steady gait's mean height. Returns a ``Recovery``."""
    from repro.feasibility.core import lipm_schedule

    T, N, S = step_time, knots, steps
    h = T / N
    K = S * N
    D0 = 2 * speed * T
    steady = solve_step(model, D0, T, com_height, efforts, objective="torque", mu=mu, knots=N)
    Z0 = steady.solution  # N x NZ, stance right at 0, swing left from -D0/2 to +D0/2
    L0 = D0 / 2
    min_com = MIN_COM_FRACTION * float(np.mean([np.asarray(model.com(z)).ravel()[2] for z in Z0]))
    history = np.asarray(extend(Z0, -1, L0))  # the knot before t = 0 (world: step 0's stance at 0)
    # the initial guess: the LIPM's neutral steps after the push, the legs by IK, the pelvis on the CoM's path
    run = lipm_schedule([(push_start, push_duration, np.array([push, 0.0]))], step_time=T, max_step=10.0,
                        com_height=com_height, mass=model.mass, speed=speed, width=0.0, duration=T * (S + 1) + 1e-9)
    # lipm_schedule starts at a step start with its stance at 0 and the previous foot at -speed T
    feet = [0.0] + [f[0] for f in run.feet][:S]
    P_guess = np.array(feet[:S + 1])
    opti = ca.Opti()
    Z = opti.variable(NZ, K)
    P = opti.variable(S + 1)
    t_ratio = opti.variable()
    opti.subject_to(P[0] == 0)
    effort = ca.DM([efforts[name] for name in JOINTS])
    mg = model.mass * G
    ground = []

    def knot(k):
        if k < 0:
            return ca.DM(history)
        if k >= K:  # the last step repeated, legs exchanged, moved by its own length
            return _swap_world(Z[:, k - N], P[S] - P[S - 1])
        return Z[:, k]

    opti.subject_to(knot(K - N - 1) == _swap_world(Z[:, K - 1], -(P[S] - P[S - 1])))  # the last step is steady
    # no anticipation: until the push the robot walks the steady gait
    for k in range(K):
        if k * h >= push_start:
            break
        s, j = divmod(k, N)
        zk = np.asarray(Z0[j]) if s % 2 == 0 else np.asarray(Z0[j])[list(SWAP)]
        zk = zk + np.eye(NZ)[0] * s * L0
        opti.subject_to(Z[:, k] == zk)
    for s in range(S):
        st, sw = _sides(s)
        prev = -L0 if s == 0 else P[s - 1]
        opti.subject_to(opti.bounded(-max_step, P[s + 1] - P[s], max_step))
        for j in range(N):
            k = s * N + j
            zk = knot(k)
            so = model.soles(zk)
            opti.subject_to([so[3 * st] == P[s], so[3 * st + 1] == 0, so[3 * st + 2] == 0, so[3 * sw + 2] == 0])
            opti.subject_to(zk[2] == 0)
            opti.subject_to(model.com(zk)[2] >= min_com)  # a walk, not a crouch
            if j == 0:
                nxt = model.soles(knot(k + 1))
                opti.subject_to([so[3 * sw] == prev, so[3 * sw + 1] == 0])
                opti.subject_to(opti.bounded(-TOUCH_SPEED * h, nxt[3 * sw] - so[3 * sw], TOUCH_SPEED * h))
                opti.subject_to(opti.bounded(-TOUCH_SPEED * h, nxt[3 * sw + 1], TOUCH_SPEED * h))
            else:
                opti.subject_to(so[3 * sw + 1] >= CLEARANCE * math.sin(math.pi * j / N) ** 2)
            if j == N - 1:
                opti.subject_to(opti.bounded(-TOUCH_SPEED * h, P[s + 1] - so[3 * sw], TOUCH_SPEED * h))
                opti.subject_to(opti.bounded(-TOUCH_SPEED * h, so[3 * sw + 1], TOUCH_SPEED * h))
            _joint_limits(opti, model, zk)
            Q = dynamics_at(model, knot(k - 1), zk, knot(k + 1), h)
            f_push = push if push_start <= k * h < push_start + push_duration else 0.0
            Q = Q - ca.DM([f_push] + [0.0] * (NZ - 1))  # the push's generalised force (at the pelvis origin)
            W, tau = wrench_and_torques(model, zk, Q, st)
            fx, fz, my = W[0], W[1], W[2]
            opti.subject_to([fz >= MIN_NORMAL * mg, fz <= MAX_NORMAL * mg, fx <= mu * fz, -fx <= mu * fz,
                             my <= SOLE_HALF * fz, -my <= SOLE_HALF * fz, tau <= t_ratio * effort,
                             -tau <= t_ratio * effort])
            ground.append(ca.vertcat(fx, fz))
    opti.minimize(t_ratio + 1e-4 * _smoothness(knot, K))
    # the guess
    guess = np.zeros((K, NZ))
    hip_z = float(np.mean(Z0[:, 1]))
    offset = float(np.mean(Z0[:, 0] - np.array([np.asarray(model.com(z)).ravel()[0] for z in Z0])))
    c_path = _lipm_com_path(push, push_start, push_duration, T, S, N, com_height, model.mass, speed, P_guess)
    for s in range(S):
        st, sw = _sides(s)
        prev = -L0 if s == 0 else P_guess[s - 1]
        for j in range(N):
            k = s * N + j
            u = j / N
            x_sw = prev + (P_guess[s + 1] - prev) * (10 * u ** 3 - 15 * u ** 4 + 6 * u ** 5)
            z_sw = 0.05 * math.sin(math.pi * u) ** 2
            xb = c_path[k] + offset
            g = np.zeros(NZ)
            g[0], g[1] = xb, hip_z
            legs = {sw: (x_sw, z_sw), st: (P_guess[s], 0.0)}
            for side, (x, zz) in legs.items():
                try:
                    a = leg_ik(x - xb - SOLE_AHEAD, zz + ANKLE_HEIGHT - hip_z)
                except ValueError:
                    a = leg_ik(math.copysign(0.3, x - xb), -0.5)
                g[3 + 3 * side:6 + 3 * side] = a
            guess[k] = g
    opti.set_initial(Z, guess.T)
    opti.set_initial(P, P_guess)
    opti.set_initial(t_ratio, 2.0)
    sol, ok = _solve(opti, 5000, 1e-7)
    zs = np.asarray(sol.value(Z)).T
    Ps = np.asarray(sol.value(P)).ravel()
    g = np.array([np.asarray(sol.value(f)).ravel() for f in ground])
    com = np.array([np.asarray(model.com(z)).ravel() for z in zs])
    return Recovery(ok, float(sol.value(t_ratio)), Ps, zs, float((Ps[S] - Ps[S - 1]) / T),
                    float(np.abs(np.diff(Ps)).max()), float(com[:, 2].min()), float(np.ptp(zs[:, 9])),
                    float((np.abs(g[:, 0]) / g[:, 1]).max()), (float(g[:, 1].min() / mg), float(g[:, 1].max() / mg)))


@dataclass
class Recovery:
    """``solve_push_recovery``'s result (SI units)."""

    converged: bool
    torque_ratio: float  # 1, the largest |tau_j| / effort_j
    footholds: np.ndarray  # m, the stance soles' x, step by step (the first at 0)
    knots: np.ndarray  # K x NZ
    final_speed: float  # m/s, the last (steady) step's length over its time
    longest_step: float  # m
    lowest_com: float  # m
    hat_pitch: float  # rad, the HAT's excursion (peak to peak)
    friction: float  # 1, the largest |F_x| / F_z
    normal: tuple  # the smallest and largest F_z over the weight

    @property
    def exists(self) -> bool:
        return self.converged and self.torque_ratio <= 1.0 + 1e-6


def _swap_world(zk, shift):
    """A knot with the legs exchanged and the pelvis moved by ``shift`` (m, an expression)."""
    out = ca.vertcat(*[zk[i] for i in SWAP])
    return out + ca.vertcat(shift, *([0] * (NZ - 1)))


def _lipm_com_path(push, push_start, push_duration, T, S, N, com_height, mass, speed, feet):
    """The LIPM's CoM x on the knots of ``solve_push_recovery``'s guess, its ZMP on the given footholds."""
    from repro.feasibility.core import _propagate, steady_start

    w = math.sqrt(G / com_height)
    c, v = steady_start(speed, T, 0.0, w, 1.0)
    c, v = np.array([c[0]]), np.array([v[0]])
    out = []
    h = T / N
    for s in range(S):
        for j in range(N):
            t = (s * N + j) * h
            out.append(float(c[0]))
            f = push if push_start <= t < push_start + push_duration else 0.0
            c, v = _propagate(c, v, np.array([feet[s] - f / (mass * w * w)]), w, h)
    return np.array(out)


RECOVERY_STEP_TIME = 0.25  # s, the point-mass bound's: 16/16 schedules with 0.6 m of reach
RECOVERY_STEPS = 6
RECOVERIES = (  # (push N on the pelvis, its start s, the speed walked before it m/s): Fig. 11's first push at four
    # phases of a step (the planar model's legs are alike, so one step spans the stride's phases), its second push
    # from the backward gait the first one leaves (about -1.5 m/s by the point-mass bound) at two
    (-1500.0, 0.26, 0.5), (-1500.0, 0.3, 0.5), (-1500.0, 0.375, 0.5), (-1500.0, 0.45, 0.5),
    (1500.0, 0.3, -1.5), (1500.0, 0.425, -1.5))


def recovery_table(model: PlanarModel, efforts: dict, com_height: float, mu: float):
    """``solve_push_recovery`` on ``RECOVERIES``: a row per case."""
    import pandas as pd

    rows = []
    for push, start, speed in RECOVERIES:
        r = solve_push_recovery(model, efforts, com_height, RECOVERY_STEP_TIME, RECOVERY_STEPS, push, start,
                                speed=speed, knots=20, mu=mu)
        rows.append({"push_n": push, "push_start_s": start, "speed_before_m_s": speed, "converged": r.converged,
                     "exists": r.exists, "torque_ratio": r.torque_ratio, "final_speed_m_s": r.final_speed,
                     "longest_step_m": r.longest_step, "lowest_com_m": r.lowest_com, "hat_pitch_rad": r.hat_pitch,
                     "friction": r.friction, "normal_min": r.normal[0], "normal_max": r.normal[1],
                     "footholds_m": " ".join(f"{x:.3f}" for x in r.footholds)})
        print(f"push {push:g} N at {start:g} s from {speed:g} m/s: torque ratio {r.torque_ratio:.2f}, "
              f"converged {r.converged}, final speed {r.final_speed:.2f} m/s", flush=True)
    return pd.DataFrame(rows).round(4)
