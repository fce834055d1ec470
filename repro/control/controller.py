"""The full-body force controller: the paper's layers composed in its order (Sec. II-III).

Per control tick:
  1. f_u, the CoM PD of eq. 23 (upper layer S2);
  2. the desired GAF f_P = M g - f_u with gravity compensation, eq. 13 (lowest layer S1), its
     vertical reaction bounded below;
  3. the desired ZMP of f_P, truncated to the support polygon, f_P recomputed (footnote 2);
  4. f_P distributed to the contact points by the minimum-norm inverse, eqs. 9-11;
  5. joint torques tau = J_S^T f_S - D q' (eq. 12), plus the torso attitude PD tau_A (eq. 24)
     and the pelvis attitude hold (a departure, see ``repro.control.attitude``).
Floating points (swing sole, hands) add J_F^T f_F with f_F of eq. 14 and, by eq. 15, are
subtracted from the GAF before step 3; the yaw moments of eqs. 19-20 add B^# forces (eq. 21)
after step 4. Flight branch (hopping, running: docs/hopping.md): with no supporting sole, or a GAF that asks no
vertical push (``controller.gaf.fz_min = 0``), steps 3-4 and the yaw forces are skipped and nothing is
distributed; ``References.joint_torque`` adds eq. 12's tau_a, and a NaN torso reference switches eq. 24 off.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from repro.schema import ControllerCfg
from repro.control.attitude import attitude_moment, pelvis_attitude_torques, torso_attitude_torques
from repro.control.distribution import distribute_contact_forces
from repro.control.gaf import com_pd_force, desired_gaf, truncate_gaf_to_support
from repro.control.rotations import rpy_from_matrix
from repro.control.support import convex_hull
from repro.control.swing import FloatingTarget, compensate_gaf, floating_point_forces
from repro.control.qp import QpResult, QpWorkspace, distribute
from repro.control.torque import joint_torques
from repro.control.yaw import heading_moment, swing_compensation_moment, yaw_contact_forces
from repro.model.robot import Robot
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


class Controller:
    """Composes the layers of the paper for one robot; each layer takes its own config section."""

    def __init__(self, robot: Robot, cfg: ControllerCfg):
        self.robot, self.cfg = robot, cfg
        c = cfg.com
        self.kp = np.array([c.kp_xy, c.kp_xy, c.kp_z])
        self.kd = np.array([c.kd_xy, c.kd_xy, c.kd_z])
        self.damping = joint_damping(robot, cfg.damping)
        self.ankles = {f"{side}_foot": np.array([robot.joint_index(f"{side}_ankle_{a}") for a in ("yaw", "pitch", "roll")])
                       for side in ("left", "right")}
        self.hat = robot.skel.getBodyNode("hat")
        self.pelvis = robot.skel.getBodyNode(0)
        self.swing_kp, self.swing_kd = swing_gains(cfg.swing)  # eq. 14's K_PF, K_DF (fixed for the run)
        self.qp_workspace = QpWorkspace()  # daqp models warm-started from this run's previous ticks
        if cfg.distribution == "qp":  # set up before the run: one sole's corners, or both soles'
            n = len(next(iter(robot.feet.values())).corners_local)
            self.qp_workspace.prepare((n, 2 * n), cfg.qp)

    def compute(self, refs: References) -> Command:
        robot, cfg = self.robot, self.cfg
        r_C, v_C = robot.com(), robot.com_velocity()
        R_p, w_pel = robot.rotation(self.pelvis), robot.angular_velocity(self.pelvis)  # eq. 19 and the pelvis hold
        dq = robot.velocities()[6:]

        f_u = com_pd_force(r_C, v_C, refs.com, refs.com_velocity, self.kp, self.kd)  # eq. 23
        if cfg.com.feedforward:  # departure: M r_C,des'' added to eq. 23 (the paper: "no feed-forward")
            f_u = f_u + robot.mass * np.nan_to_num(refs.com_acceleration)
        f_P = desired_gaf(f_u, robot.mass, cfg.gaf.fz_min)  # eq. 13

        # floating points, eq. 14, and their compensation in the GAF, eq. 15
        tau_F = np.zeros(robot.n_joints)
        r_F_all, f_F_all = [np.zeros((0, 3))], [np.zeros((0, 3))]
        for ft in refs.floating:
            body = robot.skel.getBodyNode(ft.body_name)
            r_F = robot.points_world(body, ft.points_local)
            v_F = robot.points_velocity(body, ft.points_local)
            f_F = floating_point_forces(r_F, v_F, ft.position, ft.velocity, self.swing_kp, self.swing_kd)
            J_body = robot.body_jacobian_joints(body)  # once: the points' Jacobian and the sole attitude's
            tau_F += robot.points_jacobian(body, ft.points_local, J_body).T @ f_F.reshape(-1)
            if ft.flat and (cfg.swing.attitude_kp > 0 or cfg.swing.attitude_kd > 0):
                # swing-sole attitude: a moment on the sole through its ankle joints (reacted by the shank)
                M_f = attitude_moment(robot.rotation(body), robot.angular_velocity(body), np.zeros(3), np.zeros(3),
                                      cfg.swing.attitude_kp, cfg.swing.attitude_kd)
                ankle = self.ankles[ft.body_name]
                tau_F[ankle] += J_body[:3, ankle].T @ M_f
            r_F_all.append(r_F)
            f_F_all.append(f_F)
        r_F_all, f_F_all = np.vstack(r_F_all), np.vstack(f_F_all)
        f_P_balance = f_P.copy()
        if cfg.swing.compensate and len(f_F_all):
            f_P = compensate_gaf(f_P, f_F_all)
            f_P[2] = min(f_P[2], -cfg.gaf.fz_min)

        feet = [robot.feet[s] for s in refs.support]
        J_feet = [robot.body_jacobian_joints(f.body) for f in feet]
        points = np.vstack([robot.points_world(f.body, f.corners_local) for f in feet]) if feet else np.zeros((0, 3))
        tau_z, qp = 0.0, None
        if not feet or not f_P[2] < 0.0:
            # flight branch: no sole in contact, or no vertical push asked of the ground (fz_min = 0): a
            # unilateral contact then carries no force, so there is nothing to distribute (the truncation
            # would divide by f_zP = 0); eq. 12 keeps -D q' + J_F^T f_F + tau_a
            z = truncate_gaf_to_support(f_P, r_C, np.zeros((0, 2)), GROUND_Z, cfg.gaf.zmp_margin)  # f_P = 0, NaN ZMP
            zmp_balance, f_S = z.zmp, np.zeros_like(points)
        else:
            hull = convex_hull(points)
            z = truncate_gaf_to_support(f_P, r_C, hull, ground_z=GROUND_Z, margin=cfg.gaf.zmp_margin)
            # the balance layer's ZMP (before eq. 15) differs only when floating-point forces moved the GAF
            zmp_balance = z.zmp if np.array_equal(f_P_balance, f_P) else \
                truncate_gaf_to_support(f_P_balance, r_C, hull, GROUND_Z, cfg.gaf.zmp_margin).zmp
            f_S = distribute_contact_forces(z.f_P, z.zmp, points)  # eqs. 10-11

            # yaw moments, eqs. 19-21
            if cfg.yaw.heading:
                yaw = rpy_from_matrix(R_p)[2]
                tau_z += heading_moment(yaw, refs.yaw, w_pel[2], cfg.yaw.kp, cfg.yaw.kd)
            if cfg.yaw.compensate_swing and len(f_F_all):
                tau_z += swing_compensation_moment(r_F_all, f_F_all, z.zmp)
            if tau_z != 0.0:
                f_S = f_S + yaw_contact_forces(tau_z, points)
            f_S, qp = distribute(cfg, f_S, points, self.qp_workspace)  # pinv: as is; qp: unilateral + friction (repro.control.qp)

        J_S = np.vstack([robot.points_jacobian(f.body, f.corners_local, J) for f, J in zip(feet, J_feet)]) if feet \
            else np.zeros((0, robot.n_joints))
        tau = joint_torques(J_S, f_S, dq, self.damping) + tau_F  # eq. 12
        if refs.joint_torque is not None:
            tau = tau + refs.joint_torque  # eq. 12's tau_a

        # eq. 24: torso attitude, a local feedback through the torso joints
        tg = robot.groups["torso"]
        J_hat = robot.body_jacobian_joints(self.hat)
        R_hat, w_hat = robot.rotation(self.hat), robot.angular_velocity(self.hat)
        if not np.isnan(refs.torso_rpy).any():  # a NaN reference: eq. 24 off (hopping's flight holds the joints)
            M_t = attitude_moment(R_hat, w_hat, refs.torso_rpy, refs.torso_rate, cfg.attitude.kp, cfg.attitude.kd)
            tau[tg] += torso_attitude_torques(J_hat[:3][:, tg], M_t)

        if cfg.pelvis.enabled and feet:
            M_p = attitude_moment(R_p, w_pel, np.zeros(3), np.zeros(3), cfg.pelvis.kp, cfg.pelvis.kd, cfg.pelvis.axes)
            load = np.array([-f_S[4 * k:4 * k + 4, 2].sum() for k in range(len(feet))])
            w = np.clip(load, 0, None)
            w = w / w.sum() if w.sum() > 0 else np.full(len(feet), 1.0 / len(feet))
            tau += pelvis_attitude_torques([J[:3] for J in J_feet], list(w), M_p)

        return Command(tau, z.f_P, z.zmp, z.zmp_raw, f_S, points, f_F_all, zmp_balance, tau_z, qp)
