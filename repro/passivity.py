"""The passivity certificate of a run of the paper's controller: storage S, supply, dissipation D.

Sec. II-III claim that the gravity compensation of eq. 13 makes the closed loop passive "with
respect to additional inputs as well as external forces". Measured on a trace (CONTRACT.md) and
its resolved config, with D(t) = integral of supply - (S(t) - S(0)): passive when D(t) >= -tol
at all logged times.

Storage (J)
-----------
    S = T + V_C + V_A + V_B + V_Y + V_F + V_R

- T, the kinetic energy of the whole robot: T(t) = T(0) + energy_change(t) - m g (z_C(t) - z_C(0)),
  from the energy book's E = T + m g z_C (``repro.sim.energy``, DART's own kinetic energy, a
  state function, not an integral); T(0) from the run's initial state (``repro.model.pose.stand``).
- V_C = 1/2 sum_a K_PC,a (r_C,a - rbar_C,a)^2 over the axes with a reference (eq. 23; a NaN
  reference axis is not controlled and stores nothing), K_PC = (kp_xy, kp_xy, kp_z).
- V_A = 1/2 K_PA |e_A|^2, e_A the rotation vector of R_HAT Rbar_HAT^T (eq. 24, torso).
- V_B = 1/2 K_B sum_i a_i e_B,i^2, e_B the pelvis' rotation vector against level, a the
  ``controller.pelvis.axes`` mask (the pelvis hold, a departure).
- V_Y = 1/2 K_PY wrap(e_3 - ebar_3)^2 (eq. 19, heading; ebar_3 = 0 in every scenario).
- V_F = 1/2 sum_j sum_a K_PF,a (r_Fj - rbar_Fj)_a^2 over the swing sole's floating points
  (eq. 14; its corners, each target the logged sole target plus the corner's offset), and
  V_R = 1/2 K_R |e_R|^2 for the swing sole's level/zero-yaw hold (``swing.attitude_kp``).

Gravity is not in S: that is the paper's gravity compensation. With J_S relative to the CoM,
the joint power of eq. 12's first term is sum_j f_Sj . (v_Sj - v_C) (up to the moment of the
contact forces about the CoM, which the ZMP distribution makes zero but for the yaw couples), and
-f_P . v_C = -(M g - f_u) . v_C = m g zdot_C + f_u . v_C: the joints supply exactly the power
m g zdot_C that gravity takes, and f_u . v_C = -dV_C/dt + supply - K_DC |v_C - vbar_C|^2.

The corner springs' potential 1/2 k d^2 is not in S either: the controller's torques load them
(sum_j f_Sj . v_Sj) and the ground returns the same power when it realises the commanded forces
(F_j = -f_Sj), so the two cancel and a storage with the springs' potential would count their
loading twice. What the ground does not realise (F_j != -f_Sj: the springs' own dynamics, the
legs' inertia, which the static relation of eq. 12 ignores) is a term of no sign; the certificate
measures it (``causes``, "ground realisation"), together with the springs' potential for scale.

Supply (W, integrated to J)
---------------------------
- the push: push . v_base at the pelvis origin, where ``Scenario.push`` applies it, integrated
  as sum_k push_k . (p_base,k - p_base,k-1) (the logged push is the mean over the log period
  ending at row k, so this is the exact work of a force constant over each period);
- the moving references, where they are functions of time (squat: z_C and torso pitch; reach:
  the CoM shift and the swing sinusoids; Fig. 12: the speed reference): the springs' part, the
  change of V at fixed state, sum_k 1/2 [V(x_k, rho_k+1) - V(x_k, rho_k) + V(x_k+1, rho_k+1) -
  V(x_k+1, rho_k)] (exact for quadratic V), and the dampers' part -K_D (v - vbar) . vbar
  (trapezoid). The walking swing target is the SWC constraint h(x) of eq. 22, a function of the
  state, not an input: its motion and the support exchanges are inside the system, so they
  show in D.

Tolerance (J), fixed from the numerics of the run alone (never from the verdict)
-------------------------------------------------------------------------------
    tol(t) = max_{s<=t} |r(s)|  +  e_push(t)  +  e_ref(t)  +  e_round(t)

r = E - E(0) - W, the energy book's residual (what DART's integrator and constraints add or remove
that no force accounts for: D would show it as storage gained or lost); e_push and e_ref, the
quadrature errors of the push work and of the reference supply, each estimated as the running
max of |the integral - the same integral on every second row| (the push's also with DART's
semi-implicit Euler share, sum |F| |dv| h / 2 with h the physics step: the pelvis moves by
v_n+1 h while the energy changes by F h (v_n + v_n+1) / 2); e_round, the trace's 10
significant digits (4 x 5e-10 of |energy_change| + m g z_C + the supplies). The book's own push
work (``work_push``) is not used: ``push_book_check_J`` compares it with the trace's. Under DART's contact solver the
contact work is not booked, so the first term is unknown: ``tol_note`` says so and tol has only
the other two.

A tolerance the size of the energies D compares admits any D: where tol(t_end) exceeds 5 % of the
largest |S(t) - S(t_0)| or |supply(t)| from t_0 (``CONCLUSIVE_SHARE``), the energy book does not close well enough to decide, and the
certificate says not passive, ``conclusive`` false, its cause "inconclusive", unless D + tol < 0
somewhere already (tol(t) bounds the errors up to t, so that is a violation). Fixed from the runs
that decide (the certified squat: tol(t_end) 0.25 J against 61 J supplied, 0.4 %; a passive drop
closes the book to 1.2 % of the contact work, tests/test_energy.py) and from a run that does not:
stand_push with eq. 12's damping negated 3 times injected 6.9 kJ (D = -6935 J at 1 s) while joint
chatter left a book residual of 116 kJ, 17 times the storage's change, and the certificate said
passive. Compared with |S| alone (the first form of this rule) the squat, whose storage stays
within 2.5 J while 61 J flow through it, was called inconclusive: D compares the supply with the
storage's change, so both are the scale.

Differs from the paper: the paper states the passivity and shows no storage function; the
attitude potentials 1/2 K |e|^2 are exact for rotations about one fixed axis and approximate
otherwise (errors below 0.1 rad in every shipped run).
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from repro.control.rotations import rpy_matrices_into
from repro.measure import G  # m/s^2, the simulator's gravity

WINDOW = 1.0  # s, length of the per-window figures
ROUNDING = 5e-10  # relative rounding of a value written with 10 significant digits (repro.traces.FLOAT_FORMAT)


# --- vectorized geometry -------------------------------------------------------------------------
def rpy_matrices(rpy: np.ndarray) -> np.ndarray:
    """n x 3 x 3 rotation matrices R = Rz(yaw) Ry(pitch) Rx(roll) of n x 3 roll-pitch-yaw (rad)."""
    rpy = np.ascontiguousarray(rpy, dtype=float).reshape(-1, 3)
    out = np.empty((len(rpy), 3, 3))
    rpy_matrices_into(rpy, out)  # each row matrix_from_rpy's numbers, in one compiled loop
    return out


def quaternion_matrices(q: np.ndarray) -> np.ndarray:
    """n x 3 x 3 rotation matrices of n x 4 unit quaternions (w, x, y, z)."""
    w, x, y, z = np.asarray(q, dtype=float).T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
    ], -2)


def rotation_vectors(R: np.ndarray, R_des: np.ndarray | None = None) -> np.ndarray:
    """n x 3 world-frame rotation vectors (rad) of R R_des^T (``repro.control.rotations.rotation_error``, vectorized)."""
    E = R if R_des is None else R @ np.swapaxes(R_des, -1, -2)
    c = np.clip((np.trace(E, axis1=-2, axis2=-1) - 1.0) / 2.0, -1.0, 1.0)
    angle = np.arccos(c)
    v = np.stack([E[..., 2, 1] - E[..., 1, 2], E[..., 0, 2] - E[..., 2, 0], E[..., 1, 0] - E[..., 0, 1]], -1)
    s = np.sin(angle)
    k = np.where(angle < 1e-9, 0.5, angle / (2.0 * np.where(s == 0, 1.0, s)))
    return v * k[..., None]


def angular_velocities(R: np.ndarray, t: np.ndarray) -> np.ndarray:
    """n x 3 world-frame angular velocities (rad/s) of a sequence of rotations, central differences."""
    n = len(R)
    w = np.zeros((n, 3))
    if n < 2:
        return w
    step = rotation_vectors(R[1:], R[:-1]) / np.diff(t)[:, None]  # rotation from row k to k+1
    w[0], w[-1] = step[0], step[-1]
    w[1:-1] = 0.5 * (step[:-1] + step[1:])
    return w


def _wrap(a):
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


# --- the storage terms ---------------------------------------------------------------------------
@dataclass
class Terms:
    """Per-row storage terms (J), each a function V(state, reference) evaluated on the trace."""

    cfg: dict
    model: str
    trace: pd.DataFrame
    swing_side: np.ndarray = field(init=False)  # per row: "l", "r" or "" (no floating sole)

    def __post_init__(self):
        tr, sc = self.trace, self.cfg["scenario"]
        has_target = np.isfinite(tr.swing_x_des.to_numpy())
        if sc["type"] == "walking" and "stance" in tr.columns:
            side = np.where(tr.stance.to_numpy() == 0.0, "r", "l")
        elif sc["type"] == "reach":
            side = np.full(len(tr), "r" if sc["support"] == "left" else "l")
        else:
            side = np.full(len(tr), "")
        self.swing_side = np.where(has_target, side, "")

    # state and reference arrays -----------------------------------------------------------------
    def com_state(self):
        return self.trace[["com_x", "com_y", "com_z"]].to_numpy()

    def com_ref(self):
        return self.trace[["com_x_des", "com_y_des", "com_z_des"]].to_numpy()

    def torso_state(self):
        return rpy_matrices(self.trace[["torso_roll", "torso_pitch", "torso_yaw"]].to_numpy())

    def torso_ref(self):
        rpy = self.trace[["torso_roll_des", "torso_pitch_des", "torso_yaw_des"]].to_numpy()
        if self.cfg["controller"]["attitude"].get("yaw", "world") == "pelvis":  # eq. 24's yaw held to the pelvis's
            rpy = rpy + np.outer(self.trace["base_yaw"].to_numpy(), [0.0, 0.0, 1.0])
        return rpy_matrices(rpy)

    def swing_state(self):
        """(left, right) corners or centre points, n x k x 3 (m), and each sole's rotation."""
        from repro.measure import _sole_offsets  # noqa: the model's sole box

        offsets = self.point_offsets()
        out = {}
        for s in ("l", "r"):
            p = f"{s}foot_"
            c = self.trace[[p + "x", p + "y", p + "z"]].to_numpy()
            R = rpy_matrices(self.trace[[p + "roll", p + "pitch", p + "yaw"]].to_numpy())
            out[s] = (c[:, None, :] + np.einsum("nij,kj->nki", R, offsets), R)
        return out

    def point_offsets(self) -> np.ndarray:
        from repro.measure import _sole_offsets

        if self.cfg["controller"]["swing"]["points"] == "corners":
            return _sole_offsets(self.model)
        return np.zeros((1, 3))

    def swing_ref(self):
        return self.trace[["swing_x_des", "swing_y_des", "swing_z_des"]].to_numpy(), self.swing_side

    # the potentials -----------------------------------------------------------------------------
    def V_com(self, r_C, r_des):
        c = self.cfg["controller"]["com"]
        kp = np.array([c["kp_xy"], c["kp_xy"], c["kp_z"]])
        e = np.where(np.isnan(r_des), 0.0, r_C - r_des)
        return 0.5 * (kp * e * e).sum(axis=1)

    def V_torso(self, R, R_des):
        e = rotation_vectors(R, R_des)
        return 0.5 * self.cfg["controller"]["attitude"]["kp"] * (e * e).sum(axis=1)

    def V_swing(self, state, ref):
        sw = self.cfg["controller"]["swing"]
        kp = np.array([sw["kp"], sw["kp"], sw["kp"] if sw.get("kp_z") is None else sw["kp_z"]])
        target, side = ref
        offsets = self.point_offsets()
        V = np.zeros(len(target))
        for s in ("l", "r"):
            m = side == s
            if not m.any():
                continue
            pts, R = state[s]
            d = pts[m] - (target[m][:, None, :] + offsets[None])
            V[m] += 0.5 * (kp * d * d).sum(axis=(1, 2))
            if sw.get("attitude_kp", 0.0) > 0 and self.cfg["scenario"]["type"] == "walking":  # flat: level, zero yaw
                e = rotation_vectors(R[m])
                V[m] += 0.5 * sw["attitude_kp"] * (e * e).sum(axis=1)
        return V

    def V_pelvis(self):
        p = self.cfg["controller"]["pelvis"]
        if not p.get("enabled", False):
            return np.zeros(len(self.trace))
        e = rotation_vectors(quaternion_matrices(self.trace[["base_qw", "base_qx", "base_qy", "base_qz"]].to_numpy()))
        return 0.5 * p["kp"] * (np.asarray(p["axes"]) * e * e).sum(axis=1)

    def V_heading(self):
        y = self.cfg["controller"]["yaw"]
        if not y.get("heading", False):
            return np.zeros(len(self.trace))
        return 0.5 * y["kp"] * _wrap(self.trace.base_yaw.to_numpy()) ** 2


def _exogenous_swing(cfg: dict) -> bool:
    """The swing target is a function of time (reach), not of the state (SWC, eq. 22)."""
    return cfg["scenario"]["type"] != "walking"


def _spring_supply(V, x, rho) -> np.ndarray:
    """Per-interval change of V(x, rho) due to rho at fixed x, the midpoint split (J, length n-1)."""
    n = len(rho[0]) if isinstance(rho, tuple) else len(rho)
    if n < 2:
        return np.zeros(0)

    def sl(a, s):
        if isinstance(a, tuple):
            return tuple(sl(b, s) for b in a)
        if isinstance(a, dict):
            return {k: sl(b, s) for k, b in a.items()}
        return a[s]

    a, b = slice(0, n - 1), slice(1, n)
    d0 = np.nan_to_num(V(sl(x, a), sl(rho, b)) - V(sl(x, a), sl(rho, a)))
    d1 = np.nan_to_num(V(sl(x, b), sl(rho, b)) - V(sl(x, b), sl(rho, a)))
    return 0.5 * (d0 + d1)


def _trapezoid_cumulative(p: np.ndarray, t: np.ndarray) -> np.ndarray:
    p = np.nan_to_num(p)
    out = np.zeros(len(t))
    out[1:] = np.cumsum(0.5 * (p[1:] + p[:-1]) * np.diff(t))
    return out


def _grad(a: np.ndarray, t: np.ndarray) -> np.ndarray:
    return np.gradient(a, t, axis=0) if len(t) > 1 else np.zeros_like(a)


def reference_supply(terms: Terms) -> dict[str, np.ndarray]:
    """Cumulative energy (J) the time-varying references put in, per channel ("com", "torso", "swing"):
    springs' and dampers' parts (module docstring)."""
    tr, cfg = terms.trace, terms.cfg
    t = tr.t.to_numpy()
    n = len(t)
    out = {}
    w = out["com"] = np.zeros(n)
    # CoM: springs' part, then the dampers' -K_DC (v - vbar) . vbar
    w[1:] += np.cumsum(_spring_supply(terms.V_com, terms.com_state(), terms.com_ref()))
    c = cfg["controller"]["com"]
    kd = np.array([c["kd_xy"], c["kd_xy"], c["kd_z"]])
    ref = terms.com_ref()
    vbar = np.nan_to_num(_grad(np.nan_to_num(ref), t))
    if "com_vx_des" in tr.columns:
        vbar[:, 0] = np.nan_to_num(tr.com_vx_des.to_numpy())
    v = tr[["com_vx", "com_vy", "com_vz"]].to_numpy()
    w += _trapezoid_cumulative(-(kd * (v - vbar) * vbar).sum(axis=1), t)
    # torso attitude (eq. 24)
    w = out["torso"] = np.zeros(n)
    R, R_des = terms.torso_state(), terms.torso_ref()
    w[1:] += np.cumsum(_spring_supply(terms.V_torso, R, R_des))
    wbar = angular_velocities(R_des, t)
    if np.abs(wbar).max(initial=0.0) > 0:
        w_hat = angular_velocities(R, t)
        w += _trapezoid_cumulative(-cfg["controller"]["attitude"]["kd"] * ((w_hat - wbar) * wbar).sum(axis=1), t)
    # swing sole, when its target is a function of time (reach)
    w = out["swing"] = np.zeros(n)
    if _exogenous_swing(cfg) and (terms.swing_side != "").any():
        state = terms.swing_state()
        w[1:] += np.cumsum(_spring_supply(terms.V_swing, state, terms.swing_ref()))
        sw = cfg["controller"]["swing"]
        kdv = np.array([sw["kd"], sw["kd"], sw["kd"] if sw.get("kd_z") is None else sw["kd_z"]])
        target, side = terms.swing_ref()
        tbar = np.nan_to_num(_grad(np.nan_to_num(target), t))
        on = side != ""
        tbar[~on] = 0.0
        # the gradient straddling the target's first row is a jump, not a velocity
        edge = np.zeros(n, dtype=bool)
        edge[1:] |= on[1:] != on[:-1]
        edge[:-1] |= on[1:] != on[:-1]
        tbar[edge] = 0.0
        p = np.zeros(n)
        for s in ("l", "r"):
            m = side == s
            if m.any():
                vp = _grad(state[s][0], t)  # n x k x 3
                p[m] += -(kdv * (vp[m] - tbar[m][:, None, :]) * tbar[m][:, None, :]).sum(axis=(1, 2))
        w += _trapezoid_cumulative(p, t)
    return out


def push_work(trace: pd.DataFrame, point: str = "base") -> np.ndarray:
    """Cumulative work (J) of the logged push at the pelvis origin (``point`` "base") or on the CoM ("com")."""
    cols = ["base_x", "base_y", "base_z"] if point == "base" else ["com_x", "com_y", "com_z"]
    f = trace[["push_x", "push_y", "push_z"]].to_numpy()
    x = trace[cols].to_numpy()
    w = np.zeros(len(trace))
    w[1:] = np.cumsum((f[1:] * np.diff(x, axis=0)).sum(axis=1))
    return w


def initial_kinetic_energy(meta: dict) -> tuple[float, str]:
    """T(0) (J) of the run's initial state, rebuilt as ``repro.run.run_config`` builds it."""
    cfg = meta["config"]
    try:
        from repro.model.pose import stand
        from repro.model.robot import load_robot
        from repro.schema import InitialCfg, SimCfg
        from repro.sim.dart_contact import REST_PENETRATION

        sim, initial = SimCfg.model_validate(cfg["sim"]), InitialCfg.model_validate(cfg["initial"])
        robot = load_robot(cfg["model"])
        sink = REST_PENETRATION if sim.contact.model == "dart" else robot.mass * G / (8 * sim.contact.stiffness)
        stand(robot, initial.knee, sink=sink, com_velocity=initial.com_velocity, feet_y=initial.feet_y,
              feet_x=tuple(initial.feet_x))
        return float(robot.skel.computeKineticEnergy()), "the initial state rebuilt from the config"
    except Exception as exc:  # a trace from elsewhere: the CoM's share, a lower bound
        v = np.asarray(cfg.get("initial", {}).get("com_velocity", [0.0, 0.0, 0.0]), dtype=float)
        return 0.5 * meta["total_mass"] * float(v @ v), f"1/2 m |v_C(0)|^2 ({type(exc).__name__}: the state could not be rebuilt)"


# --- the certificate -----------------------------------------------------------------------------
@dataclass
class Certificate:
    """D(t) >= -tol for all t? With the series behind it (per row) and the figures of the JSON."""

    t: np.ndarray
    storage: np.ndarray  # S(t), J
    supply: np.ndarray  # integral of the supply since t = 0, J
    dissipation: np.ndarray  # D(t), J
    summary: dict
    tolerance: np.ndarray | None = None  # tol(t), J (NaN before t_0)

    @property
    def passive(self) -> bool:
        return bool(self.summary["passive"])


def _com_channel(terms: Terms, meta: dict, ref: dict) -> dict[str, np.ndarray]:
    """The CoM's share of D and its parts (cumulative J): where the ground reaction departs from eq. 23's f_u - M g.

    D_C = W_push,C + W_ref,C - (S_C(t) - S_C(0)), S_C = 1/2 M |v_C|^2 + V_C. By Newton,
    dS_C/dt = (grf + M g + push) . v_C + dV_C/dt, so with grf = (f_u - M g) + the departures,
    D_C = int K_DC |v_C - vbar_C|^2 - sum of the departures' work on the CoM: the f_z bound,
    eq. 15's swing-force compensation, the ZMP truncation, the QP (and anything else between the
    truncated GAF and the commanded contact forces), and the ground's realisation of the command.
    """
    tr, cfg = terms.trace, terms.cfg
    t = tr.t.to_numpy()
    M = float(meta["total_mass"])
    c, gaf = cfg["controller"]["com"], cfg["controller"]["gaf"]
    kp = np.array([c["kp_xy"], c["kp_xy"], c["kp_z"]])
    kd = np.array([c["kd_xy"], c["kd_xy"], c["kd_z"]])
    r, v = terms.com_state(), tr[["com_vx", "com_vy", "com_vz"]].to_numpy()
    rd = terms.com_ref()
    vbar = np.nan_to_num(_grad(np.nan_to_num(rd), t))
    damped = np.ones((len(t), 3), dtype=bool)
    if "com_vx_des" in tr.columns:
        vbar[:, 0] = np.nan_to_num(tr.com_vx_des.to_numpy())
        damped[:, 0] = np.isfinite(tr.com_vx_des.to_numpy())
    damped[:, 1] = np.isfinite(rd[:, 1])
    f_u = -kp * np.where(np.isnan(rd), 0.0, r - rd) - kd * np.where(damped, v - vbar, 0.0)  # eq. 23
    mg = M * G
    # the chain of reactions on the robot (N), each the negative of a GAF (force on the ground)
    P = -f_u.copy()
    P[:, 2] -= mg  # f_P = M g - f_u (eq. 13)
    P_ideal = P.copy()
    P[:, 2] = np.minimum(P[:, 2], -gaf["fz_min"])
    P_bound = P.copy()
    if cfg["controller"]["swing"].get("compensate", True) and (terms.swing_side != "").any():
        fF = _swing_force_sum(terms)
        P = P - fF  # eq. 15
        P[:, 2] = np.minimum(P[:, 2], -gaf["fz_min"])
    P_comp = P.copy()
    zmp = tr[["zmp_x_des", "zmp_y_des"]].to_numpy()
    h = r[:, 2]
    trunc = np.isfinite(zmp).all(axis=1)
    P[trunc, :2] = (zmp[trunc] - r[trunc, :2]) * (-P[trunc, 2])[:, None] / h[trunc, None]
    P_trunc = P.copy()
    # gaf_*_cmd is the reaction the commanded forces ask for, -sum f_S (repro.control.distribution)
    P_cmd = -tr[["gaf_x_cmd", "gaf_y_cmd", "gaf_z_cmd"]].to_numpy() if "gaf_x_cmd" in tr.columns else P_trunc
    P_cmd = np.where(np.isfinite(P_cmd), P_cmd, P_trunc)
    grf = tr[["grf_x", "grf_y", "grf_z"]].to_numpy()
    dx = np.zeros_like(r)
    dx[1:] = np.diff(r, axis=0)

    def work(F):  # cumulative work (J) of a reaction F on the robot along the CoM's path
        return np.cumsum(np.nan_to_num((F * dx).sum(axis=1)))

    T_C = 0.5 * M * (v * v).sum(axis=1)
    S_C = T_C + terms.V_com(r, rd)
    D_C = push_work(tr, "com") + ref["com"] - (S_C - S_C[0])
    parts = {
        "CoM damping K_DC (dissipates)": _trapezoid_cumulative((kd * np.where(damped, v - vbar, 0.0) ** 2).sum(axis=1), t),
        "f_z bound of eq. 13": work(P_bound - P_ideal),  # reaction = -GAF: -(P_bound - P_ideal) on the robot
        "eq. 15 swing-force compensation": work(P_comp - P_bound),
        "ZMP truncation": work(P_trunc - P_comp),
        ("QP clamping (unilateral corners, friction cone)" if cfg["controller"]["distribution"] == "qp"
         else "distribution (eqs. 10-11, 21) vs the truncated GAF"): work(P_cmd - P_trunc),
        "ground realisation (corner springs' dynamics, the legs' inertia)": work(-grf - P_cmd),
    }
    # each part is its contribution to D_C: a departure dP of the GAF does work -dP . dx on the
    # robot (reaction = -GAF), storage gained without supply, so D_C gains work(dP); the ground's
    # departure grf - (-P_cmd) likewise
    out = {"D_com": D_C}
    for k, w in parts.items():
        out[k] = w
    out["CoM channel residual (Newton balance: numerics, or a force missing from push_*)"] = D_C - sum(parts.values())
    return out


def _swing_force_sum(terms: Terms) -> np.ndarray:
    """sum_j f_Fj (n x 3, N), eq. 14's forces on the swing sole: logged (walking) or rebuilt from the trace."""
    tr = terms.trace
    if {"swing_fx", "swing_fy", "swing_fz"} <= set(tr.columns):
        f = tr[["swing_fx", "swing_fy", "swing_fz"]].to_numpy()
        return np.nan_to_num(f)
    sw = terms.cfg["controller"]["swing"]
    kp = np.array([sw["kp"], sw["kp"], sw["kp"] if sw.get("kp_z") is None else sw["kp_z"]])
    kd = np.array([sw["kd"], sw["kd"], sw["kd"] if sw.get("kd_z") is None else sw["kd_z"]])
    t = tr.t.to_numpy()
    target, side = terms.swing_ref()
    tbar = np.nan_to_num(_grad(np.nan_to_num(target), t))
    offsets = terms.point_offsets()
    state = terms.swing_state()
    f = np.zeros((len(t), 3))
    for s in ("l", "r"):
        m = side == s
        if m.any():
            pts = state[s][0]
            vp = _grad(pts, t)
            d = pts[m] - (target[m][:, None, :] + offsets[None])
            f[m] = (-kp * d - kd * (vp[m] - tbar[m][:, None, :])).sum(axis=1)
    return f


def exchange_jumps(terms: Terms) -> np.ndarray:
    """Cumulative jumps (J) of V_F at the rows where the swing sole changes (a support exchange, a lift):
    the change of the swing springs' potential at fixed state, the midpoint split of ``_spring_supply``."""
    n = len(terms.trace)
    out = np.zeros(n)
    side = terms.swing_side
    if n < 2 or not (side != "").any():
        return out
    d = _spring_supply(terms.V_swing, terms.swing_state(), terms.swing_ref())
    switch = side[1:] != side[:-1]
    out[1:] = np.cumsum(np.where(switch, d, 0.0))
    return out


def _spring_potential(trace: pd.DataFrame, cfg: dict, model: str) -> np.ndarray:
    """1/2 k sum_corners max(0, GROUND_Z - z)^2 (J): the corner springs' normal potential."""
    from repro.measure import sole_corners
    from repro.sim.ground import GROUND_Z

    c = cfg["sim"]["contact"]
    if c.get("model") != "corner_springs":
        return np.full(len(trace), np.nan)
    d = np.concatenate([np.clip(GROUND_Z - sole_corners(trace, s, model)[..., 2], 0, None) for s in ("left", "right")], axis=1)
    return 0.5 * c["stiffness"] * (d * d).sum(axis=1)


def _max_abs(a) -> float:
    a = np.asarray(a, dtype=float)
    a = a[np.isfinite(a)]
    return float(np.abs(a).max()) if len(a) else 0.0


def _running_max_abs(a) -> np.ndarray:
    return np.maximum.accumulate(np.nan_to_num(np.abs(np.asarray(a, dtype=float))))


def tolerance(trace: pd.DataFrame, terms: Terms, W_push_fd: np.ndarray, ref_total: np.ndarray) -> tuple[np.ndarray, dict, str]:
    """tol(t) (J, per row, non-decreasing) and its parts' values at the end (module docstring).

    Each part is the running maximum of its error up to t: errors accumulated by t bound D(t)'s.
    """
    n = len(trace)
    parts, note = {}, ""
    cols = ("energy_change", "work_joints", "work_contact", "work_push")
    if all(c in trace.columns for c in cols) and not trace.work_contact.isna().all():
        parts["energy book residual"] = _running_max_abs(trace.energy_change - trace.work_joints - trace.work_contact - trace.work_push)
    else:
        parts["energy book residual"] = np.zeros(n)
        note = "the energy book does not close under DART's contact solver (contact work not booked): tol has no integrator share"
    # the push work's quadrature: recomputed on every second row (the push averaged over each pair of
    # periods), compared at those rows; never against the book's work_push, which a trace whose push
    # columns were edited would not match (``push_book_check_J`` reports that comparison)
    wp = np.zeros(n)
    if n > 4:
        f = trace[["push_x", "push_y", "push_z"]].to_numpy()
        x = trace[["base_x", "base_y", "base_z"]].to_numpy()
        f2 = 0.5 * (f[2::2] + f[1:-1:2][: len(f[2::2])])
        w2 = np.concatenate([[0.0], np.cumsum((f2 * np.diff(x[::2], axis=0)[: len(f2)]).sum(axis=1))])
        m = min(len(w2), len(W_push_fd[::2]))
        wp[::2][:m] = np.abs(w2[:m] - W_push_fd[::2][:m])
        wp[1::2] = wp[::2][: len(wp[1::2])]
    # DART's semi-implicit Euler moves the pelvis by v_n+1 dt while the energy changes by
    # F dt (v_n + v_n+1) / 2: per step F . a dt^2 / 2, summed |F| |dv| h / 2 (h the physics step)
    if n > 2:
        f = trace[["push_x", "push_y", "push_z"]].to_numpy()
        v = _grad(trace[["base_x", "base_y", "base_z"]].to_numpy(), trace.t.to_numpy())
        dv = np.zeros(n)
        dv[1:] = np.linalg.norm(np.diff(v, axis=0), axis=1)
        wp = wp + np.cumsum(np.nan_to_num(np.linalg.norm(f, axis=1) * dv)) * 0.5 * terms.cfg["sim"]["physics_step"]
    parts["push work quadrature"] = np.maximum.accumulate(np.nan_to_num(wp))
    # quadrature: the reference supply recomputed on every second row, compared at those rows
    q = np.zeros(n)
    half = trace.iloc[::2].reset_index(drop=True)
    if len(half) > 2:
        ref_half = sum(reference_supply(Terms(terms.cfg, terms.model, half)).values())
        q[::2] = np.abs(ref_half - ref_total[::2])
        q[1::2] = q[::2][: len(q[1::2])]
    parts["reference supply quadrature"] = np.maximum.accumulate(q)
    # the trace's 10 significant digits (repro.traces.FLOAT_FORMAT): T is a difference of
    # energy_change and m g z_C, each rounded to 5e-10 of itself, at t and at t_0
    if "energy_change" in trace.columns and len(trace):
        m_g_z = terms.cfg.get("_mass_g", 0.0) * np.abs(trace.com_z.to_numpy()) if "_mass_g" in terms.cfg else 0.0
        scale = np.abs(trace.energy_change.to_numpy()) + m_g_z + np.abs(np.nan_to_num(W_push_fd)) + np.abs(np.nan_to_num(ref_total))
        parts["trace rounding (10 significant digits)"] = np.maximum.accumulate(4 * ROUNDING * np.nan_to_num(scale))
    tol = sum(parts.values())
    return tol, parts, note


def _interval_contributions(series: dict[str, np.ndarray], a: int, b: int) -> dict[str, float]:
    return {k: float(v[b] - v[a]) for k, v in series.items()}


CONCLUSIVE_SHARE = 0.05  # tol(t_end) above this share of the largest storage change or supply: no verdict (module docstring)

SETTLE_TIME_CONSTANTS = 5.0  # decay time constants of the ground's vertical mode the start is given to settle


def settling_time(cfg: dict, mass: float) -> float:
    """t_0 (s) from which D is measured: 5 decay time constants of the robot on its corner springs.

    The runs start from a pose that is not the closed loop's equilibrium (every corner sunk by the
    same m g / (8 k)); the springs release that mismatch into the robot within the first few ms.
    The vertical mode of the mass m on n = 8 corners of stiffness k and damping c decays as
    exp(-zeta omega t), zeta omega = n c / (2 m), so 5 time constants are t_0 = 10 m / (n c)
    (0.31 s for 75 kg on 8 x 300 N s/m). DART's contact (no springs): t_0 = 0.
    """
    c = cfg["sim"]["contact"]
    if c.get("model") != "corner_springs" or c.get("damping", 0.0) <= 0:
        return 0.0
    return SETTLE_TIME_CONSTANTS * 2.0 * mass / (8 * c["damping"])


def certify(trace: pd.DataFrame, meta: dict, window: float = WINDOW, t0: float | None = None) -> Certificate:
    """S, supply and D of a run (module docstring) and the summary the JSON holds."""
    cfg = meta["config"]
    model = cfg.get("model", "model_i")
    tr = trace.reset_index(drop=True)
    t = tr.t.to_numpy()
    M = float(meta["total_mass"])
    cfg = {**cfg, "_mass_g": M * G}  # for the rounding share of the tolerance
    terms = Terms(cfg, model, tr)
    T0, T0_note = initial_kinetic_energy(meta)
    T = T0 + tr.energy_change.to_numpy() - M * G * (tr.com_z.to_numpy() - tr.com_z.iloc[0])
    V = {
        "kinetic T": T,
        "CoM V_C (eq. 23)": terms.V_com(terms.com_state(), terms.com_ref()),
        "torso V_A (eq. 24)": terms.V_torso(terms.torso_state(), terms.torso_ref()),
        "pelvis hold V_B": terms.V_pelvis(),
        "heading V_Y (eq. 19)": terms.V_heading(),
        "swing sole V_F (eq. 14)": terms.V_swing(terms.swing_state(), terms.swing_ref()) if (terms.swing_side != "").any() else np.zeros(len(t)),
    }
    S = sum(V.values())
    ref = reference_supply(terms)
    ref_total = sum(ref.values())
    W_push = push_work(tr, "base")
    supply = W_push + ref_total
    D_from_0 = supply - (S - S[0])
    t_start = settling_time(cfg, M) if t0 is None else float(t0)
    if len(t) and t[-1] < 2 * t_start:  # a run that ended (fell, diverged) before it settled: from t = 0
        t_start = 0.0
    i0 = int(np.searchsorted(t, t_start - 1e-9)) if len(t) else 0
    i0 = min(i0, max(len(t) - 1, 0))

    def rebase(a):  # a cumulative series measured from row i0 (NaN before it)
        out = np.asarray(a, dtype=float) - a[i0]
        out[:i0] = np.nan
        return out

    supply, D = rebase(supply), rebase(D_from_0)
    W_push_rb = rebase(W_push)
    ref = {k: rebase(v) for k, v in ref.items()}
    tr_rb = tr.copy()
    for c_ in ("energy_change", "work_joints", "work_contact", "work_push"):
        if c_ in tr_rb:
            tr_rb[c_] = rebase(tr_rb[c_].to_numpy())
    tol, tol_parts, tol_note = tolerance(tr_rb.iloc[i0:].reset_index(drop=True), Terms(cfg, model, tr.iloc[i0:].reset_index(drop=True)),
                                         W_push_rb[i0:], rebase(ref_total)[i0:])
    pad = np.full(i0, np.nan)
    tol = np.concatenate([pad, tol])
    tol_parts = {k: np.concatenate([pad, v]) for k, v in tol_parts.items()}

    i_min = int(np.nanargmin(D)) if len(D) else 0
    min_D = float(D[i_min]) if len(D) else 0.0
    slack = D + tol  # >= 0 at every row from t_0: passive
    i_m = int(np.nanargmin(slack)) if len(D) else 0
    margin = float(slack[i_m]) if len(D) else 0.0
    # D + tol < 0 anywhere is a violation whatever tol does later (tol(t) bounds the errors up to t); no
    # violation proves passivity only if the book closed: a tolerance the size of the energies D compares
    # (the storage's change, the supply) admits any D
    S_scale = float(max(np.nanmax(np.abs(S[i0:] - S[i0])), np.nanmax(np.abs(supply[i0:])))) if len(t) else 0.0
    violated = bool(len(t) and np.isfinite(margin) and margin < 0.0)
    tol_small = bool(not len(t) or tol[-1] <= CONCLUSIVE_SHARE * S_scale)
    conclusive = violated or tol_small
    passive = bool(np.isfinite(margin) and margin >= 0.0 and conclusive)
    i_a = int(np.nanargmax(D[: i_min + 1])) if len(D) else 0
    i_z = int(np.nanargmin(D_from_0)) if len(D) else 0

    com = {k: rebase(v) for k, v in _com_channel(terms, meta, reference_supply(terms)).items()}
    series = {k: v for k, v in com.items() if k != "D_com"}
    contrib = dict(series)  # each already a contribution to D (a departure's work on the robot, negated)
    jumps = rebase(exchange_jumps(terms))
    contrib["support exchanges (the swing springs' potential switched at fixed state)"] = -jumps
    contrib["internal motion (joints, attitude, swing sole, push off the CoM)"] = D - com["D_com"] + jumps
    drop = _interval_contributions(contrib, i_a, i_min)
    V_K = _spring_potential(tr, cfg, model)
    flips = sum(int(np.abs(np.diff(tr[c].to_numpy()[i_a:i_min + 1])).sum()) for c in ("lfoot_contact", "rfoot_contact") if c in tr)
    tau_cols = [c for c in tr.columns if c.startswith("tau_")]
    notes = {
        "T(0)": f"{T0:.4g} J, {T0_note}",
        "torque limits": (f"{'clamped to the URDF effort (sim.torque_limits)' if cfg['sim'].get('torque_limits') else 'none enforced (DART ignores the URDF effort limit)'}; "
                          f"max |tau| {_max_abs(tr[tau_cols].to_numpy()) if tau_cols else float('nan'):.4g} N m"),
        "corner springs' potential": (f"1/2 k d^2 from {np.nanmin(V_K):.3g} to {np.nanmax(V_K):.3g} J over the run; "
                                      f"{V_K[i_min] - V_K[i_a]:+.3g} J over the worst interval" if np.isfinite(V_K).any() else "not a corner-spring run"),
    }
    causes = []
    if not conclusive:
        causes.append({"term": f"inconclusive: tol(t_end) = {tol[-1]:.4g} J exceeds {CONCLUSIVE_SHARE:.0%} of the largest "
                               f"storage change or supply, {S_scale:.4g} J (the energy book does not close)", "J": None})
    if not passive:
        neg = sorted(((v, k) for k, v in drop.items() if v < 0), key=lambda p: p[0])
        causes += [{"term": k, "J": round(v, 6)} for v, k in neg]
        if flips:
            causes.append({"term": f"contact switching: {flips} contact-flag change(s) over the worst interval", "J": None})
    windows = []
    edges = np.arange(t[i0], t[-1] - 1e-9, window) if len(t) else []
    for w0 in edges:
        m = (t >= w0 - 1e-9) & (t <= w0 + window + 1e-9)
        if m.sum() < 2:
            continue
        idx = np.flatnonzero(m)
        a, b = idx[0], idx[-1]
        windows.append({"t0_s": round(float(t[a]), 6), "t1_s": round(float(t[b]), 6),
                        "supply_J": float(supply[b] - supply[a]), "storage_change_J": float(S[b] - S[a]),
                        "dissipated_J": float(D[b] - D[a]), "min_D_J": float(np.nanmin(D[m])),
                        "passive": bool(np.nanmin(slack[m]) >= 0)})
    D_between = D + jumps  # D with the exchanges' jumps counted as supplied
    slack_b = D_between + tol
    summary = {
        "passive": passive,
        "conclusive": conclusive,
        # the same rule: no violation decides only where the book closed
        "between_exchanges": {"passive": bool(np.nanmin(slack_b) >= 0 and tol_small) if len(t) else True,
                              "min_D_J": float(np.nanmin(D_between)) if len(t) else 0.0,
                              "margin_J": float(np.nanmin(slack_b)) if len(t) else 0.0,
                              "exchange_jumps_J": float(jumps[-1]) if len(t) else 0.0,
                              "n_switches": int((terms.swing_side[1:] != terms.swing_side[:-1]).sum())},
        "min_D_J": min_D, "t_min_D_s": float(t[i_min]) if len(t) else 0.0,
        "t0_s": float(t[i0]) if len(t) else 0.0,
        "min_D_from_t_equals_0": {"min_D_J": float(D_from_0[i_z]) if len(t) else 0.0, "at_s": float(t[i_z]) if len(t) else 0.0},
        "tolerance_J": float(tol[i_m]) if len(t) else 0.0, "tolerance_at_end_J": float(tol[-1]) if len(t) else 0.0,
        "tolerance_parts_J": {k: float(v[i_m]) for k, v in tol_parts.items()} if len(t) else {}, "tolerance_note": tol_note,
        "margin_J": margin, "t_margin_s": float(t[i_m]) if len(t) else 0.0,
        "supply_total_J": float(supply[-1]) if len(t) else 0.0,
        "push_work_J": float(W_push_rb[-1]) if len(t) else 0.0,
        "push_book_check_J": _max_abs(W_push_rb[i0:] - tr_rb.work_push.to_numpy()[i0:]) if "work_push" in tr else None,
        "reference_supply_J": {k: float(v[-1]) for k, v in ref.items()},
        "storage_J": {"S(0)": float(S[0]), "S(t0)": float(S[i0]), "S(end)": float(S[-1]), "max": float(S.max()),
                      "terms_at_end": {k: float(v[-1]) for k, v in V.items()}},
        # the last row with a finite D (hopping's storage has no torso term in flight, where eq. 24 is off)
        "D_end_J": float(D[np.isfinite(D)][-1]) if np.isfinite(D).any() else 0.0,
        "t_D_end_s": float(t[np.isfinite(D)][-1]) if np.isfinite(D).any() else 0.0,
        "worst_interval": {"t_from_s": float(t[i_a]), "t_to_s": float(t[i_min]), "D_drop_J": float(D[i_min] - D[i_a]),
                           "contributions_J": drop},
        "cause": causes[0]["term"] if causes else None,
        "causes": causes,
        "windows": windows,
        "notes": notes,
        "run": {"status": meta.get("status"), "t_end_s": meta.get("t_end"), "scenario": cfg["scenario"]["type"],
                "name": cfg.get("name")},
    }
    return Certificate(t, S, supply, D, summary, tol)


def certify_run(run: Path) -> Certificate:
    """``certify`` of a run folder (trace.csv and meta.json, CONTRACT.md)."""
    from repro.traces import read_meta, read_trace

    run = Path(run)
    return certify(read_trace(run / "trace.csv"), read_meta(run / "meta.json"))


def write_json(cert: Certificate, path: Path) -> None:
    Path(path).write_text(json.dumps(cert.summary, indent=2, sort_keys=True, default=float) + "\n")


# --- the REPORT's metric -------------------------------------------------------------------------
NEEDED = ("t", "com_x", "com_vx", "com_x_des", "torso_pitch", "torso_pitch_des", "base_x", "base_qw", "base_yaw",
          "lfoot_x", "lfoot_roll", "swing_x_des", "push_x", "energy_change", "grf_x", "zmp_x_des")


def passivity_metrics(trace: pd.DataFrame, meta: dict) -> list:
    """The certificate as a ``repro.metrics.Metric``: margin = min_t (D(t) + tol(t)) >= 0 J (a claim of Sec. II-III).

    Empty for a trace without the columns it needs (a synthetic trace) or with fewer than 3 rows."""
    from repro.measure import Metric

    if any(c not in trace.columns for c in NEEDED) or len(trace) < 3:
        return []
    s = certify(trace, meta).summary
    between = s["between_exchanges"]
    note = (f"min D = {s['min_D_J']:.3g} J at t = {s['t_min_D_s']:.2f} s (D from t0 = {s['t0_s']:.2f} s), tol there "
            f"{s['tolerance_J']:.3g} J; supplied {s['supply_total_J']:.4g} J (push {s['push_work_J']:.4g} J), "
            f"dissipated {s['D_end_J']:.4g} J by t = {s['t_D_end_s']:.2f} s")
    if between["n_switches"] > 1:
        note += f"; between support exchanges: margin {between['margin_J']:.3g} J (the exchanges' jumps {between['exchange_jumps_J']:.4g} J)"
    if not s["conclusive"]:
        note += f"; {s['cause']}"
    elif s["cause"]:
        note += f"; cause: {s['cause']} ({s['causes'][0]['J']:.4g} J over t = {s['worst_interval']['t_from_s']:.2f}-{s['worst_interval']['t_to_s']:.2f} s)"
    if s["tolerance_note"]:
        note += f"; {s['tolerance_note']}"
    # a known limit (docs/passivity.md): the supply of a reference switched off (NaN) and back on is not modelled
    off = trace.com_z_des.isna().to_numpy() if "com_z_des" in trace.columns else np.zeros(len(trace), dtype=bool)
    switches_on = int((off[:-1] & ~off[1:]).sum())
    if switches_on:
        note += (f"; not evidence, so not counted: the CoM reference switches back on {switches_on} times and each is "
                 f"booked as a jump of the reference from 0, which inflates the supply (docs/passivity.md, known limits)")
    return [Metric("passivity certificate: margin min_t (D(t) + tol(t)), repro passivity", s["margin_J"], "J", ">= 0 J",
                   None if switches_on else bool(s["passive"]), note)]
