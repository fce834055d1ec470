"""The full-body force controller: the paper's layers composed in its order (Sec. II-III), one compiled tick.

Per control tick (``tick_forces`` then ``tick_torques``, numba, composing the kernels of the layer modules):
  1. f_u, the CoM PD of eq. 23 (upper layer S2; ``repro.control.gaf.com_pd_force``), plus M r_C,des''
     with ``controller.com.feedforward``;
  2. the desired GAF f_P = M g - f_u with gravity compensation, eq. 13 (lowest layer S1), its
     vertical reaction bounded below (``desired_gaf``);
  3. floating points (swing sole, hands): f_F of eq. 14 and, by eq. 15, their sum subtracted from
     the GAF (``repro.control.swing``), the bound again;
  4. the desired ZMP of f_P, truncated to the support polygon (the convex hull of the supporting
     corners, shrunk by ``controller.gaf.zmp_margin``; ``repro.control.support``), f_P recomputed
     (footnote 2, ``truncate_gaf``), and the balance layer's ZMP (that of the GAF before eq. 15);
  5. f_P distributed to the contact points by the minimum-norm inverse, eqs. 9-11
     (``repro.control.distribution.distribute_forces``), plus the couple of eq. 21 for the yaw
     moments of eqs. 19-20 (``repro.control.yaw``);
  -- ``controller.distribution: qp`` runs the QP here, one compiled call (``repro.control.qp.project``) --
  6. joint torques tau = J_S^T f_S - D q' (eq. 12, ``repro.control.torque``) + J_F^T f_F, the
     swing-sole attitude, eq. 12's tau_a, the torso attitude PD tau_A (eq. 24) and the pelvis
     attitude hold (a departure, ``repro.control.attitude``).
Flight branch (hopping, running: docs/hopping.md): with no supporting sole, or a GAF that asks no
vertical push (``controller.gaf.fz_min = 0``), steps 4-5 are skipped, f_P = 0, the ZMPs NaN and nothing
is distributed; ``References.joint_torque`` adds eq. 12's tau_a, and a NaN torso reference switches
eq. 24 off.

``Controller`` is a function of a state snapshot (``State``, world frame, DART's conventions) and the
``References``: ``Controller.tick(state, refs)`` returns the ``Command``. The Python loop
(``repro.run.python_loop``) senses the state from DART (``Controller.sense``, through ``compute(refs)``);
the compiled loop (``repro.fast.loop``) calls ``tick_forces`` and ``tick_torques`` from compiled code on
the state of its own kinematics. Both run the same compiled functions.
"""
from __future__ import annotations

import math
from collections import namedtuple
from dataclasses import dataclass, field

import dartpy
import numpy as np

from repro.schema import ControllerCfg
from repro.control.attitude import (ankle_sole_bound, ankle_yaw_bound, attitude_moment, pelvis_attitude_torques,
                                     torso_attitude_torques)
from repro.control.distribution import distribute_forces
from repro.control.gaf import GRAVITY_Z, bound_vertical, com_pd_force, desired_gaf, truncate_gaf, zmp_of_gaf
from repro.control.qp import QpResult, QpWorkspace, project_in_place
from repro.control.rotations import body_point, body_point_velocity
from repro.control.support import hull_into, project, shrink_into
from repro.control.swing import (FloatingTarget, compensate_gaf, floating_point_forces, moment_zmp_shift,
                                 sole_attitude_torques)
from repro.control.torque import add_point_force, ankle_damping_feedforward, joint_torques
from repro.control.yaw import floating_compensation_moment, heading_moment, yaw_couple
from repro.jit import njit
from repro.model.robot import N_BASE, SIDES, Robot
from repro.sim.ground import GROUND_Z

NAN3 = np.full(3, np.nan)


@dataclass
class References:
    """What the scenario asks of the controller at one instant (world frame, SI units)."""

    com: np.ndarray = field(default_factory=lambda: NAN3.copy())  # m; NaN axis: not controlled
    com_velocity: np.ndarray = field(default_factory=lambda: np.zeros(3))  # m/s; NaN: not damped
    com_acceleration: np.ndarray = field(default_factory=lambda: np.zeros(3))  # m/s^2, used only by controller.com.feedforward
    torso_rpy: np.ndarray = field(default_factory=lambda: np.zeros(3))  # rad; NaN: eq. 24 off
    torso_rate: np.ndarray = field(default_factory=lambda: np.zeros(3))  # rad/s, world frame
    support: tuple[str, ...] = ("left", "right")  # feet that carry the GAF
    floating: list[FloatingTarget] = field(default_factory=list)  # eq. 14 targets
    yaw: float = 0.0  # rad, base heading reference of eq. 19
    joint_torque: np.ndarray | None = None  # N m per actuated joint: eq. 12's tau_a from the scenario (None: zero)


def frozen(a) -> np.ndarray:
    """A read-only copy of ``a``: a tick's ``References`` may share it with the next ticks' (a write raises)."""
    a = np.array(a, dtype=float)
    a.flags.writeable = False
    return a


@dataclass
class Command:
    """The controller's output and the quantities a trace records."""

    tau: np.ndarray  # N m per actuated joint
    f_P: np.ndarray  # GAF after truncation, N (force on the ground)
    zmp_des: np.ndarray  # truncated desired ZMP (x, y), m
    zmp_raw: np.ndarray  # ZMP of the untruncated GAF, m
    f_S: np.ndarray  # distributed contact forces, alpha x 3, N (force on the ground)
    support_points: np.ndarray  # alpha x 3, m
    f_F: np.ndarray  # floating-point forces, beta x 3, N
    zmp_balance: np.ndarray  # ZMP of the balance layer's GAF (before eq. 15), truncated, m
    tau_z: float  # yaw moment wanted on the robot (eqs. 19-20), N m
    qp: QpResult | None = None  # the QP's tick when controller.distribution = qp

    @classmethod
    def from_torques(cls, tau) -> "Command":
        """A command of joint torques only (another controller, ``repro.control.custom``): diagnostics NaN or empty."""
        nan2, empty = np.full(2, np.nan), np.zeros((0, 3))
        return cls(np.asarray(tau, dtype=float), NAN3.copy(), nan2, nan2.copy(), empty, empty.copy(), empty.copy(),
                   nan2.copy(), np.nan)


def swing_gains(swing) -> tuple:
    """(K_PF, K_DF) of eq. 14 for ``controller.swing``: scalars, or (x, y, z) 3-vectors when the vertical has its own.

    Differs from the paper (when ``kp_z`` or ``kd_z`` is set): eq. 14's gains are equal on the three
    axes. A stiffer vertical pair brings the swing sole down in time at walking speeds above
    0.5 m/s without the larger horizontal forces whose eq. 15 compensation the ZMP truncation
    cuts (docs/walking.md, the appendix's speed-walking trials).
    """
    if swing.kp_z is None and swing.kd_z is None:
        return swing.kp, swing.kd
    kp_z = swing.kp if swing.kp_z is None else swing.kp_z
    kd_z = swing.kd if swing.kd_z is None else swing.kd_z
    return np.array([swing.kp, swing.kp, kp_z]), np.array([swing.kd, swing.kd, kd_z])


def joint_damping(robot: Robot, damping) -> np.ndarray:
    """The diagonal of eq. 12's D (N m s/rad per joint) from ``controller.damping``: legs, torso, arms."""
    g = robot.groups
    d = np.zeros(robot.n_joints)
    d[g["legs"]] = damping.legs
    d[g["torso"]] = damping.torso
    if len(g["arms"]):
        d[g["arms"]] = damping.arms
    return d


# The tick's parameters and references are numpy structured records (numba reads them as records:
# ``par.kp``, ``refs.com``), each field named once here with its unit. The compiled functions take a
# one-element array of the dtype (a record array costs numba's dispatcher as little as a plain array)
# and read its element.
# refs: the References of one tick
REFS = np.dtype([
    ("com", np.float64, 3),  # m, CoM reference (NaN axis: not controlled)
    ("vel", np.float64, 3),  # m/s, its velocity (NaN: not damped)
    ("acc", np.float64, 3),  # m/s^2, its acceleration (controller.com.feedforward)
    ("rpy", np.float64, 3),  # rad, torso roll-pitch-yaw of eq. 24 (NaN: eq. 24 off)
    ("rate", np.float64, 3),  # rad/s, torso rate, world frame
    ("yaw", np.float64),  # rad, base heading reference of eq. 19
], align=True)
# par: the controller config, filled by ``parameters``
PAR = np.dtype([
    ("kp", np.float64, 3), ("kd", np.float64, 3),  # N/m, N s/m: eq. 23's K_PC, K_DC (x, y, z)
    ("mass", np.float64),  # kg, M of eq. 13
    ("fz_min", np.float64),  # N, eq. 13's lower bound on the GAF's vertical push
    ("margin", np.float64),  # m, the support polygon shrunk by this (controller.gaf.zmp_margin)
    ("att_kp", np.float64), ("att_kd", np.float64),  # N m/rad, N m s/rad: eq. 24
    ("att_yaw_pelvis", np.bool_),  # eq. 24's yaw reference and rate relative to the pelvis's (departure)
    ("pelvis", np.bool_), ("pel_kp", np.float64), ("pel_kd", np.float64),  # the pelvis hold (departure)
    ("pel_axes", np.float64, 3),  # 1, its weights of world roll, pitch, yaw
    ("pel_bound", np.bool_),  # the hold's roll and pitch moment within each supporting sole's room (departure)
    ("pel_excess", np.bool_),  # what the soles cannot take given to the pelvis by the torso joints, against the HAT
    ("heading", np.bool_), ("yaw_kp", np.float64), ("yaw_kd", np.float64),  # eq. 19, N m/rad, N m s/rad
    ("feedforward", np.bool_),  # M r_C,des'' added to eq. 23 (departure)
    ("sw_kp", np.float64, 3), ("sw_kd", np.float64, 3),  # N/m, N s/m per point: eq. 14's K_PF, K_DF (x, y, z)
    ("sw_att_kp", np.float64), ("sw_att_kd", np.float64),  # N m/rad, N m s/rad: swing-sole attitude (departure)
    ("compensate", np.bool_),  # eq. 15
    ("yaw_swing", np.bool_),  # eq. 20
    ("compensate_moment", np.bool_),  # eq. 15 for the floating forces' roll and pitch moment (departure)
    ("moment_fit", np.bool_),  # that moment only as far as the support polygon allows, the GAF kept
    ("ank_b", np.float64),  # N m s/rad: the ankles' passive damping fed forward (departure; 0: off)
    ("ank_all", np.bool_),  # that feed-forward on the supporting soles' ankles too, not only the held swing soles'
    ("ankles", np.int64, (2, 3)),  # the left and right ankle joints (yaw, pitch, roll)
    ("ank_bound", np.bool_),  # every supporting ankle's roll and pitch torque within its sole's room (departure)
    ("ank_bound_b", np.float64),  # N m s/rad: the passive ankle damper that bound counts (0: none)
    ("yaw_bound", np.bool_),  # every supporting ankle's yaw moment within its sole's friction (departure)
    ("yaw_bound_mu", np.float64),  # 1: the Coulomb coefficient that bound assumes (controller.qp.mu)
], align=True)
# floating bodies, one record per slot (MAX_FLOATING): its point count k (0: slot unused), whether its sole is
# held level (flat), whether that sole's yaw is held to the pelvis's heading instead of zero (heading, a departure)
# and the three joints of that sole attitude (-1: none); flo (MAX_FLOATING x 3 x
# MAX_FLOATING_POINTS x 3) holds its points in the body frame, their targets and target rates (world, m, m/s)
FLOATING = np.dtype([("k", np.int64), ("flat", np.bool_), ("heading", np.bool_), ("joints", np.int64, 3)],
                    align=True)
MAX_FLOATING = 4  # two soles and two hands (Fig. 4(b): one sole and both hands)
MAX_FLOATING_POINTS = 4  # points per floating body (a sole's corners, a hand's four points)
_NO_FLOATING = np.zeros(MAX_FLOATING, dtype=FLOATING)  # what pack_floating starts each tick's fl from
_NO_FLOATING["joints"] = -1
MAX_POINTS = 8  # supporting corners: two soles of 4
WORLD = dartpy.dynamics.Frame.World()

State = namedtuple("State", "r_C v_C Jc T_feet J_feet R_pel w_pel R_hat w_hat J_hat dq T_flo J_flo V_flo")
State.__doc__ = """The kinematic state a tick reads (world frame, DART's conventions; n actuated joints, Jacobians' joint
columns only): r_C, v_C (3) the CoM and its velocity (m, m/s); Jc (3 x n) the CoM Jacobian; T_feet (2 x 4 x 4)
and J_feet (2 x 6 x n, [angular; linear] at the body origin) of the left and right foot; R_pel (3 x 3), w_pel (3,
rad/s) of the pelvis; R_hat, w_hat and J_hat (6 x n) of the HAT; dq (n, rad/s) the joint rates; T_flo, J_flo and
V_flo (MAX_FLOATING x ..., V = [w; v of the origin]) of the floating bodies in the References' order."""


@njit
def tick_forces(r_C, v_C, T_feet, R_pel, w_pel, T_flo, V_flo, support, fl, refs, flo, corners, par, f_P, zmp_des,
                zmp_raw, zmp_balance, f_S, f_F, r_F, v_F, points, work):
    """The tick up to the distribution: eqs. 23, 13, 14-15, the truncation, eqs. 10-11 and the yaw forces of
    eqs. 19-21 in f_S; returns (alpha, tau_z, beta), the supporting corners' count, eq. 19-20's yaw moment
    (N m, on the robot) and the floating points' count.

    Inputs: the ``State`` entries r_C, v_C, T_feet, R_pel, w_pel, T_flo, V_flo; support the indices of the
    supporting feet (0 left, 1 right) in References.support's order (empty: flight); fl (MAX_FLOATING records
    of FLOATING) and flo the floating bodies; refs and par one-element arrays of REFS and PAR;
    corners (2 x c x 3) the soles' corners in the foot frame.
    Outputs: f_P (3) after truncation, zmp_des, zmp_raw, zmp_balance (2), f_S and points (their first alpha
    = c len(support) rows of MAX_POINTS x 3), f_F, r_F, v_F (the floating points' forces, positions and
    velocities, their first beta rows); work (3 MAX_POINTS x 2) is scratch.
    """
    nc = corners.shape[1]
    cfg, ref = par[0], refs[0]  # the records
    mass = cfg.mass
    com_pd_force(r_C, v_C, ref.com, ref.vel, cfg.kp, cfg.kd, f_P)  # eq. 23, f_u held in f_P until eq. 13
    if cfg.feedforward:  # departure: M r_C,des'' (NaN -> 0)
        for a in range(3):
            f_P[a] = f_P[a] + mass * (0.0 if math.isnan(ref.acc[a]) else ref.acc[a])
    f_u = (f_P[0], f_P[1], f_P[2])
    desired_gaf(f_u, mass, cfg.fz_min, f_P)  # eq. 13

    beta = 0  # eq. 14 at every floating body's points
    for b in range(fl.shape[0]):
        k = fl[b].k
        for j in range(k):
            p = body_point(T_flo[b], flo[b, 0, j])
            v = body_point_velocity(T_flo[b], V_flo[b], p)
            for a in range(3):
                r_F[beta + j, a], v_F[beta + j, a] = p[a], v[a]
        floating_point_forces(r_F[beta:beta + k], v_F[beta:beta + k], flo[b, 1], flo[b, 2], k, cfg.sw_kp, cfg.sw_kd,
                              f_F[beta:beta + k])
        beta += k
    fb0, fb1, fb2 = f_P[0], f_P[1], f_P[2]  # the balance layer's GAF
    if cfg.compensate and beta > 0:  # eq. 15, its vertical bounded again
        compensate_gaf(f_P, f_F, beta)
        bound_vertical(f_P, cfg.fz_min)
    compensated = f_P[0] != fb0 or f_P[1] != fb1 or f_P[2] != fb2

    alpha = 0  # the supporting corners in the world
    for k in support:
        for j in range(nc):
            points[alpha, 0], points[alpha, 1], points[alpha, 2] = body_point(T_feet[k], corners[k, j])
            alpha += 1
    if alpha == 0 or not f_P[2] < 0.0:  # flight branch: no support or no push, no force
        for a in range(3):
            f_P[a] = 0.0
        for a in range(2):
            zmp_raw[a], zmp_des[a], zmp_balance[a] = np.nan, np.nan, np.nan
        for j in range(alpha):
            for a in range(3):
                f_S[j, a] = 0.0
        return alpha, 0.0, beta

    # footnote 2: the ZMP of f_P, truncated to the (shrunk) support polygon, f_P recomputed
    hull = work[MAX_POINTS:]
    nh = hull_into(points, alpha, work[:MAX_POINTS], hull)
    shrink_into(hull, nh, cfg.margin)
    dx, dy = 0.0, 0.0  # departure: the centre of pressure moved so that the ground supplies the floating forces' moment
    shifted = cfg.compensate_moment and cfg.compensate and beta > 0
    if shifted:
        dx, dy = moment_zmp_shift(r_F, f_F, beta, r_C, f_P[2])
    if shifted and cfg.moment_fit:  # the GAF truncated as printed, then the moment as far as the polygon allows
        truncate_gaf(f_P, r_C, hull, nh, GROUND_Z, 0.0, 0.0, zmp_raw, zmp_des)
        zmp_raw[0], zmp_raw[1] = zmp_des[0] + dx, zmp_des[1] + dy
        zmp_des[0], zmp_des[1] = project(zmp_raw[0], zmp_raw[1], hull, nh)
    else:  # the moment first: where the moved ZMP leaves the polygon, the GAF's horizontal force yields
        truncate_gaf(f_P, r_C, hull, nh, GROUND_Z, dx, dy, zmp_raw, zmp_des)
    if compensated:  # the balance layer's ZMP: that of the GAF before eq. 15, truncated
        zb = zmp_of_gaf((fb0, fb1, fb2), r_C, GROUND_Z)
        zmp_balance[0], zmp_balance[1] = project(zb[0], zb[1], hull, nh)
    else:
        zmp_balance[0], zmp_balance[1] = zmp_des[0], zmp_des[1]

    distribute_forces(f_P, zmp_des, points, alpha, f_S)  # eqs. 10-11

    tau_z = 0.0  # eqs. 19-20, added as eq. 21's couple
    if cfg.heading:
        tau_z += heading_moment(math.atan2(R_pel[1, 0], R_pel[0, 0]), ref.yaw, w_pel[2], cfg.yaw_kp, cfg.yaw_kd)
    if cfg.yaw_swing and beta > 0:
        tau_z += floating_compensation_moment(r_F, f_F, beta, zmp_des)
    if tau_z != 0.0:
        yaw_couple(tau_z, points, alpha, f_S)
    return alpha, tau_z, beta


@njit
def torso_reference(rpy, rate, R_pel, w_pel, yaw_pelvis):
    """Eq. 24's reference (roll-pitch-yaw, rad; world rate, rad/s; two 3-tuples) from the scenario's ``rpy`` and
    ``rate``. With ``yaw_pelvis`` (``controller.attitude.yaw: pelvis``, a departure) the pelvis's heading (R_pel's) and
    yaw rate (w_pel's z) are added: in yaw the PD then acts on the torso's yaw relative to the base."""
    if yaw_pelvis:
        return ((rpy[0], rpy[1], rpy[2] + math.atan2(R_pel[1, 0], R_pel[0, 0])),
                (rate[0], rate[1], rate[2] + w_pel[2]))
    return (rpy[0], rpy[1], rpy[2]), (rate[0], rate[1], rate[2])


@njit
def tick_torques(Jc, T_feet, J_feet, R_pel, w_pel, R_hat, w_hat, J_hat, dq, T_flo, J_flo, V_flo, support, fl, refs,
                 tau_a, nc, par, damping, torso, tau, f_S, f_F, r_F, points):
    """The tick after the distribution: tau (N m) of eq. 12 with the (distributed) f_S, J_F^T f_F and the sole
    attitude, tau_a, eq. 24 and the pelvis hold weighted by f_S's vertical loads. nc corners per sole; tau_a (n)
    eq. 12's tau_a (zeros when References.joint_torque is None); damping (n) the diagonal of D; torso the torso
    joints' indices; the rest as ``tick_forces``'s."""
    cfg, ref = par[0], refs[0]  # the records
    joint_torques(tau, T_feet, J_feet, Jc, support, nc, points, f_S, dq, damping)  # eq. 12
    o = 0
    for b in range(fl.shape[0]):  # tau_F = J_F^T f_F (eq. 14's forces through the points' Jacobian relative to the CoM)
        k = fl[b].k
        T = T_flo[b]
        for j in range(o, o + k):
            add_point_force(tau, J_flo[b], Jc, r_F[j, 0] - T[0, 3], r_F[j, 1] - T[1, 3], r_F[j, 2] - T[2, 3],
                            f_F[j, 0], f_F[j, 1], f_F[j, 2])
        o += k
        if k > 0 and fl[b].flat and (cfg.sw_att_kp > 0 or cfg.sw_att_kd > 0):
            # the sole's yaw held to zero, or (departure, FloatingTarget.heading) to the pelvis's heading
            yaw = math.atan2(R_pel[1, 0], R_pel[0, 0]) if fl[b].heading else 0.0
            sole_attitude_torques(tau, T, V_flo[b], J_flo[b], fl[b].joints, cfg.sw_att_kp, cfg.sw_att_kd, yaw)
        if k > 0 and fl[b].flat and cfg.ank_b > 0:  # departure: the swing ankle's passive damper fed forward
            ankle_damping_feedforward(tau, w_pel, J_flo[b], fl[b].joints, dq, cfg.ank_b)
    if cfg.ank_b > 0 and cfg.ank_all:  # and the supporting soles' ankles'
        for k in support:
            ankle_damping_feedforward(tau, w_pel, J_feet[k], cfg.ankles[k], dq, cfg.ank_b)
    for i in range(tau.shape[0]):  # eq. 12's tau_a
        tau[i] = tau[i] + tau_a[i]

    # eq. 24: torso attitude through the torso joints (a NaN reference: off)
    if not (math.isnan(ref.rpy[0]) or math.isnan(ref.rpy[1]) or math.isnan(ref.rpy[2])):
        rpy, rate = torso_reference(ref.rpy, ref.rate, R_pel, w_pel, cfg.att_yaw_pelvis)
        M = attitude_moment(R_hat, w_hat, rpy, rate, cfg.att_kp, cfg.att_kd, (1.0, 1.0, 1.0))
        torso_attitude_torques(tau, J_hat, torso, M)

    if cfg.pelvis:  # pelvis hold through the supporting legs
        M = attitude_moment(R_pel, w_pel, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), cfg.pel_kp, cfg.pel_kd, cfg.pel_axes)
        e0, e1 = pelvis_attitude_torques(tau, J_feet, support, f_S, nc, M, cfg.pel_bound, points, T_feet)
        if cfg.pel_excess:  # departure: the torso joints give the pelvis the moment the soles could not, the HAT the reaction
            torso_attitude_torques(tau, J_hat, torso, (-e0, -e1, 0.0))
    if cfg.ank_bound:  # departure: every supporting ankle within its sole's room, the rest out of the leg
        ankle_sole_bound(tau, J_feet, support, f_S, nc, points, T_feet, cfg.ankles, cfg.ank_bound_b, w_pel, dq)
    if cfg.yaw_bound:  # departure: every supporting ankle's yaw within its sole's friction, the rest out of the leg
        ankle_yaw_bound(tau, J_feet, support, f_S, nc, points, T_feet, cfg.ankles, cfg.yaw_bound_mu, cfg.ank_bound_b,
                        w_pel, dq)


@njit
def tick(r_C, v_C, Jc, T_feet, J_feet, R_pel, w_pel, R_hat, w_hat, J_hat, dq, T_flo, J_flo, V_flo, support, fl, refs,
         flo, tau_a, corners, par, damping, torso, tau, f_P, zmp_des, zmp_raw, zmp_balance, f_S, f_F, r_F, v_F, points,
         work):
    """One whole tick with eq. 10's distribution (pinv): ``tick_forces`` then ``tick_torques``; returns
    (alpha, tau_z, beta). The first 14 arguments are a ``State``."""
    alpha, tau_z, beta = tick_forces(r_C, v_C, T_feet, R_pel, w_pel, T_flo, V_flo, support, fl, refs, flo, corners,
                                     par, f_P, zmp_des, zmp_raw, zmp_balance, f_S, f_F, r_F, v_F, points, work)
    tick_torques(Jc, T_feet, J_feet, R_pel, w_pel, R_hat, w_hat, J_hat, dq, T_flo, J_flo, V_flo, support, fl, refs,
                 tau_a, corners.shape[1], par, damping, torso, tau, f_S, f_F, r_F, points)
    return alpha, tau_z, beta


def ankle_joints(robot: Robot, side: str) -> list[int]:
    """The indices of one leg's ankle joints (yaw, pitch, roll) among the actuated joints: the joints of its sole's
    attitude (FLOATING.joints) and of the ankle damper's feed-forward (PAR.ankles)."""
    return [robot.joint_index(f"{side}_ankle_{a}") for a in ("yaw", "pitch", "roll")]


def parameters(robot: Robot, cfg: ControllerCfg) -> np.ndarray:
    """The tick's ``par`` (a one-element PAR array) of a controller config for a robot of ``robot.mass`` kg."""
    c, s = cfg.com, cfg.swing
    par = np.zeros(1, dtype=PAR)
    p = par[0]
    p["kp"], p["kd"] = (c.kp_xy, c.kp_xy, c.kp_z), (c.kd_xy, c.kd_xy, c.kd_z)
    p["mass"], p["fz_min"], p["margin"] = robot.mass, cfg.gaf.fz_min, cfg.gaf.zmp_margin
    p["att_kp"], p["att_kd"], p["att_yaw_pelvis"] = cfg.attitude.kp, cfg.attitude.kd, cfg.attitude.yaw == "pelvis"
    p["pelvis"], p["pel_kp"], p["pel_kd"], p["pel_axes"] = (cfg.pelvis.enabled, cfg.pelvis.kp, cfg.pelvis.kd,
                                                            cfg.pelvis.axes)
    p["pel_bound"], p["pel_excess"] = cfg.pelvis.sole_bound, cfg.pelvis.excess == "torso"
    p["heading"], p["yaw_kp"], p["yaw_kd"], p["yaw_swing"] = (cfg.yaw.heading, cfg.yaw.kp, cfg.yaw.kd,
                                                              cfg.yaw.compensate_swing)
    p["feedforward"] = c.feedforward
    p["sw_kp"], p["sw_kd"] = swing_gains(cfg.swing)  # eq. 14, scalars broadcast
    p["sw_att_kp"], p["sw_att_kd"], p["compensate"] = s.attitude_kp, s.attitude_kd, s.compensate
    p["compensate_moment"], p["moment_fit"] = s.compensate_moment, s.moment_priority == "balance"
    p["ank_b"], p["ank_all"] = cfg.damping.ankle_model, cfg.damping.ankle_feedforward == "all"
    p["ankles"] = [ankle_joints(robot, side) for side in SIDES]
    p["ank_bound"], p["ank_bound_b"] = cfg.ankle_bound.enabled, cfg.ankle_bound.damper
    p["yaw_bound"], p["yaw_bound_mu"] = cfg.yaw.sole_bound, cfg.qp.mu
    return par


class Controller:
    """The paper's controller for one robot: parameters and buffers made once, ``tick(state, refs)`` per control tick.

    ``fixed`` holds the arrays every tick reads, fixed for the run: the soles' corners, ``par``, D, the
    torso joints. ``compute(refs)`` is ``tick(sense(refs), refs)``, the Python loop's (and another
    controller's, ``repro.control.custom``) interface. The diagnostics of the last tick are the attributes
    f_P, zmp_des, zmp_raw, zmp_balance, tau_z, alpha (f_S[:alpha], points[:alpha]), beta (f_F[:beta]) and qp.
    With ``controller.distribution: qp`` the QP step runs between ``tick_forces`` and ``tick_torques``
    (``distribute_qp``, on ``qp_workspace``, prepared before the run: one sole's corners, or both soles').
    """

    def __init__(self, robot: Robot, cfg: ControllerCfg):
        self.robot, self.cfg, n = robot, cfg, robot.n_joints
        corners = np.ascontiguousarray([robot.feet[s].corners_local for s in SIDES], dtype=float)
        self.fixed = (corners, parameters(robot, cfg), joint_damping(robot, cfg.damping),
                      np.ascontiguousarray(robot.groups["torso"], dtype=np.int64))
        self.ankles = {robot.feet[s].body.getName(): ankle_joints(robot, s) for s in SIDES}
        self._support = {s: np.array([SIDES.index(x) for x in s], dtype=np.int64)
                         for s in (("left", "right"), ("right", "left"), ("left",), ("right",), ())}
        nc = corners.shape[1]
        self.refs, self.fl = np.zeros(1, dtype=REFS), np.zeros(MAX_FLOATING, dtype=FLOATING)
        self.refs_flat = self.refs.view(np.float64)  # pack_refs' view of it
        self.flo = np.zeros((MAX_FLOATING, 3, MAX_FLOATING_POINTS, 3))
        self._bodies: dict = {}  # floating bodies' DART nodes by name, looked up once (``body``)
        self.tau_a = np.zeros(n)
        self.tau, self.f_P, self.zmp_des, self.zmp_raw, self.zmp_balance = (np.zeros(k) for k in (n, 3, 2, 2, 2))
        self.f_S, self.points = np.zeros((MAX_POINTS, 3)), np.zeros((MAX_POINTS, 3))
        nf = MAX_FLOATING * MAX_FLOATING_POINTS
        self.f_F, self.r_F, self.v_F = np.zeros((nf, 3)), np.zeros((nf, 3)), np.zeros((nf, 3))
        self.work = np.zeros((3 * MAX_POINTS, 2))
        self.alpha, self.beta, self.tau_z, self.qp = 0, 0, 0.0, None
        self.qp_workspace = QpWorkspace()
        if cfg.distribution == "qp":
            self.qp_workspace.prepare((nc, 2 * nc), cfg.qp)
        self._feet = [robot.feet[s].body for s in SIDES]
        self._pelvis, self._hat = robot.skel.getBodyNode(0), robot.skel.getBodyNode("hat")
        self.state = State(np.zeros(3), np.zeros(3), np.zeros((3, n)), np.zeros((2, 4, 4)), np.zeros((2, 6, n)),
                           np.zeros((3, 3)), np.zeros(3), np.zeros((3, 3)), np.zeros(3), np.zeros((6, n)), np.zeros(n),
                           np.zeros((MAX_FLOATING, 4, 4)), np.zeros((MAX_FLOATING, 6, n)), np.zeros((MAX_FLOATING, 6)))

    def pack_floating(self, floating: list[FloatingTarget], fl: np.ndarray, flo: np.ndarray) -> list:
        """refs.floating into the tick's fl (FLOATING records) and flo; returns the floating bodies (DART body nodes), in order.

        ``pack_layout`` then ``pack_targets``; ValueError for more than MAX_FLOATING bodies or MAX_FLOATING_POINTS
        points on one, an unknown body, or a flat body that is not a foot (the sole attitude acts through the ankle
        joints).
        """
        bodies = self.pack_layout(floating, fl)
        pack_targets(floating, flo)
        return bodies

    def pack_layout(self, floating: list[FloatingTarget], fl: np.ndarray) -> list:
        """What ``floating_layout`` names into the tick's fl (FLOATING records): each body's point count, whether it is
        held flat and its ankle joints; returns the floating bodies (DART body nodes), in order. The errors of
        ``pack_floating``."""
        check_floating_count(floating)
        fl[:] = _NO_FLOATING[:len(fl)]  # one structured copy (zeroing and setting two fields: 1.9 us)
        bodies = []
        for b, ft in enumerate(floating):
            body = self.body(ft.body_name)
            k = len(ft.points_local)
            if k > MAX_FLOATING_POINTS:
                raise ValueError(f"{k} floating points on {ft.body_name}: the controller takes at most "
                                 f"{MAX_FLOATING_POINTS} per body")
            fl["k"][b], fl["flat"][b], fl["heading"][b] = k, ft.flat, ft.flat and ft.heading
            if ft.flat:
                if ft.body_name not in self.ankles:
                    raise ValueError(f"a flat floating body {ft.body_name}: only a foot's sole attitude is held")
                fl["joints"][b] = self.ankles[ft.body_name]
            bodies.append(body)
        return bodies

    def body(self, name: str):
        """The DART body node ``name`` of a floating target, looked up once per run; ValueError when the model has none."""
        body = self._bodies.get(name)
        if body is None:
            body = self.robot.skel.getBodyNode(name)
            if body is None:
                raise ValueError(f"floating points on {name!r}: the model has no such body")
            self._bodies[name] = body
        return body

    def pack(self, refs) -> np.ndarray:
        """The References into the tick's refs, fl, flo and tau_a buffers; returns the support indices."""
        pack_refs(refs, self.refs_flat)
        self.pack_floating(refs.floating, self.fl, self.flo)
        pack_joint_torque(refs, self.tau_a)
        return self._support[tuple(refs.support)]

    def sense(self, refs=None) -> State:
        """``self.state`` filled from DART through ``Robot``'s kinematics (the robot the controller reads: the
        simulated one, or the perturbed model of ``repro.sim.perturb``); the floating bodies those of
        ``refs.floating`` (none when ``refs`` is None)."""
        r, st = self.robot, self.state
        st.r_C[:], st.v_C[:], st.Jc[:] = r.com(), r.com_velocity(), r.com_jacobian_joints()
        for k, body in enumerate(self._feet):
            st.T_feet[k], st.J_feet[k] = r.world_transform(body), r.body_jacobian_joints(body)
        st.R_pel[:], st.w_pel[:] = r.rotation(self._pelvis), r.angular_velocity(self._pelvis)
        st.R_hat[:], st.w_hat[:] = r.rotation(self._hat), r.angular_velocity(self._hat)
        st.J_hat[:] = r.body_jacobian_joints(self._hat)
        st.dq[:] = r.velocities()[N_BASE:]
        floating = refs.floating if refs is not None else ()
        check_floating_count(floating)
        for b, ft in enumerate(floating):
            body = self.body(ft.body_name)
            st.T_flo[b], st.J_flo[b] = r.world_transform(body), r.body_jacobian_joints(body)
            st.V_flo[b] = body.getSpatialVelocity(WORLD, WORLD)
        return st

    def tick(self, state: State, refs) -> Command:
        """The Command of the paper's controller at ``state`` under ``refs`` (copies; the buffers hold the same)."""
        support = self.pack(refs)
        corners, par, damping, torso = self.fixed
        out = (self.f_P, self.zmp_des, self.zmp_raw, self.zmp_balance, self.f_S, self.f_F, self.r_F, self.v_F,
               self.points, self.work)
        if self.cfg.distribution != "qp":
            self.alpha, self.tau_z, self.beta = tick(*state, support, self.fl, self.refs, self.flo, self.tau_a,
                                                     corners, par, damping, torso, self.tau, *out)
            self.qp = None
        else:
            st = state
            self.alpha, self.tau_z, self.beta = tick_forces(st.r_C, st.v_C, st.T_feet, st.R_pel, st.w_pel, st.T_flo,
                                                            st.V_flo, support, self.fl, self.refs, self.flo, corners,
                                                            par, *out)
            self.qp = distribute_qp(self.cfg, self.f_S, self.points, self.alpha, self.qp_workspace, self.f_P)
            tick_torques(st.Jc, st.T_feet, st.J_feet, st.R_pel, st.w_pel, st.R_hat, st.w_hat, st.J_hat, st.dq,
                         st.T_flo, st.J_flo, st.V_flo, support, self.fl, self.refs, self.tau_a, corners.shape[1], par,
                         damping, torso, self.tau, self.f_S, self.f_F, self.r_F, self.points)
        return self.command()

    def compute(self, refs: References) -> Command:
        """The Command at the robot's present state (``sense``) under ``refs``."""
        return self.tick(self.sense(refs), refs)

    def command(self) -> Command:
        """The last tick as a ``Command`` (copies)."""
        return snapshot(self.tau, self.f_P, self.zmp_des, self.zmp_raw, self.f_S, self.points, self.f_F,
                        self.zmp_balance, self.alpha, self.tau_z, self.beta, self.qp)


def floating_layout(floating) -> list:
    """The (body name, point count, flat, heading) of each of References.floating: what ``Controller.pack_layout``
    packs, so that a loop packs it again only when it changes (a walking gait's changes at its exchanges only)."""
    return [(ft.body_name, len(ft.points_local), ft.flat, ft.heading) for ft in floating]


def pack_targets(floating, flo: np.ndarray) -> None:
    """Each floating body's points (body frame), their targets and target rates (References.floating) into the tick's
    flo, after ``Controller.pack_layout`` (which checks the counts)."""
    for b, ft in enumerate(floating):
        k = len(ft.points_local)
        flo[b, 0, :k], flo[b, 1, :k], flo[b, 2, :k] = ft.points_local, ft.position, ft.velocity


def check_floating_count(floating) -> None:
    """ValueError when References.floating names more bodies than the tick's MAX_FLOATING slots."""
    if len(floating) > MAX_FLOATING:
        raise ValueError(f"floating points on {len(floating)} bodies: the controller takes at most {MAX_FLOATING}")


def pack_refs(refs, flat: np.ndarray) -> None:
    """A tick's ``References`` (CoM, its velocity and acceleration, torso rpy and rate, yaw) into ``flat``, the float64
    view of a one-element REFS array (``view(np.float64)``: REFS is 16 floats in field order). The writes take 0.8 us,
    the record's fields 2.1 us; the caller makes the view once, which costs 0.3 us a call."""
    flat[0:3], flat[3:6], flat[6:9] = refs.com, refs.com_velocity, refs.com_acceleration
    flat[9:12], flat[12:15], flat[15] = refs.torso_rpy, refs.torso_rate, refs.yaw


def pack_joint_torque(refs, out: np.ndarray) -> None:
    """``References.joint_torque`` (eq. 12's tau_a, N m) into ``out``; zeros when it is None."""
    if refs.joint_torque is None:
        out[:] = 0.0
    else:
        out[:] = refs.joint_torque


def distribute_qp(cfg: ControllerCfg, f_S: np.ndarray, points: np.ndarray, alpha: int, workspace: QpWorkspace,
                  f_P: np.ndarray):
    """The QP (``repro.control.qp.project_in_place``) of f_S[:alpha] at points[:alpha], its forces written into f_S;
    returns the ``QpResult``, or None without solving after the flight branch (``tick_forces`` left no vertical push
    in f_P). Both loops call it."""
    if not f_P[2] < 0.0:
        return None
    return project_in_place(f_S, points, alpha, cfg.qp, workspace)


def snapshot(tau, f_P, zmp_des, zmp_raw, f_S, points, f_F, zmp_balance, alpha, tau_z, beta, qp) -> Command:
    """A tick's outputs (the tick's buffers, alpha, tau_z, beta, its ``QpResult`` or None) as a ``Command`` of
    copies, which the next tick does not overwrite."""
    return Command(tau.copy(), f_P.copy(), zmp_des.copy(), zmp_raw.copy(), f_S[:alpha].copy(), points[:alpha].copy(),
                   f_F[:beta].copy(), zmp_balance.copy(), float(tau_z), qp)
