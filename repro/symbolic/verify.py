"""``repro verify``: the symbolic checks of the paper's kinematics, GAF and distribution equations.

Gathers samples (seeded random configurations) from DART and from the CasADi model of the same
URDF, runs every check in ``repro.symbolic.checks`` and reports a table and a JSON file
``{"checks": [{"name", "equation", "max_error", "tolerance", "passed", "detail"}, ...]}``.
Tolerances are stated next to their reason below; docs/verification.md lists the measured errors.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from repro.control.distribution import (distribute_contact_forces, distribute_yaw_moment, distribution_matrix,
                                        min_norm_right_inverse, moment_matrix)
from repro.model.robot import MODELS, N_BASE, Robot, load_robot
from repro.symbolic import checks as C
from repro.symbolic import dart_probe as D
from repro.symbolic.kinematics import SymbolicKinematics

N_CONFIGS = 20  # seeded random configurations per model
SEED = 0
CONTACT_LINKS = ("left_foot", "right_foot")

TOL_JS = 1e-9  # m/rad: controller J_S vs CasADi AD, both exact up to rounding (~1e-15)
FD_STEP = 1e-6  # rad, central differences
# m/rad: central-difference error ~ h^2/6 |r'''| (~1e-13) + eps |r| / h (~1e-10 for |r| ~ 1 m)
TOL_FD = 1e-7
TOL_POS = 1e-12  # m: CoM and corner positions, exact up to rounding of ~1 m lengths
TOL_TAU = 1e-9  # N m: static torques of up to ~1e3 N m, exact up to rounding
TOL_RESIDUAL = 1e-8  # N, N m: unbalanced generalized force M x'', rounding of ~1e3 N forces (~1e-11)
TOL_FORCE = 1e-8  # N: Newton's law on forces of ~1e3 N
TOL_DIST = 1e-10  # distribution identities (dimensionless, m, N m), exact up to rounding (~cond(A) eps)
TOL_DIST_FORCE = 1e-8  # N: the same rounding (~1e-12) on GAFs of ~1e3 N
TOL_QP = 1e-8  # N: the QP solver (KKT solved to ~1e-14 relative) against the closed form, forces of ~1e3 N
TOL_SINGULAR = 1e-12  # reciprocal condition number below which A_z^T A_z counts as singular


@dataclass
class ModelSamples:
    """What DART and CasADi say about one model at seeded random states (lists over samples)."""

    name: str
    robot: Robot
    kin: SymbolicKinematics
    feet: list
    states: list = field(default_factory=list)  # x = [base (6), q (n)]
    J_controller: list = field(default_factory=list)  # Robot.points_jacobian, 3 alpha x n
    J_casadi: list = field(default_factory=list)
    J_casadi_fd: list = field(default_factory=list)
    J_dart_fd: list = field(default_factory=list)
    com_casadi: list = field(default_factory=list)
    com_dart: list = field(default_factory=list)
    points_casadi: list = field(default_factory=list)  # alpha x 3, world
    points_dart: list = field(default_factory=list)


def available_models() -> list[str]:
    return [name for name, path in MODELS.items() if path.is_file()]


def gather_samples(name: str, n_configs: int = N_CONFIGS, seed: int = SEED) -> ModelSamples:
    robot = load_robot(name)
    kin = SymbolicKinematics.from_file(robot.path, robot.joint_names, CONTACT_LINKS)
    s = ModelSamples(name, robot, kin, D.contact_feet(robot, CONTACT_LINKS))
    rng = np.random.default_rng(seed)
    for _ in range(n_configs):
        x = D.random_state(robot, rng)
        q, (R, p) = x[N_BASE:], D.base_pose(x)
        D.set_state(robot, x)
        s.states.append(x)
        s.J_controller.append(D.controller_contact_jacobian(robot, s.feet))
        s.com_dart.append(robot.com())
        s.points_dart.append(D.contact_points(robot, s.feet))
        s.J_casadi.append(kin.contact_jacobian(q, R, p))
        s.com_casadi.append(kin.com(q, R, p))
        s.points_casadi.append(kin.contact_points(q, R, p))
        s.J_casadi_fd.append(D.central_difference(lambda qq: kin.relative_points(qq, R, p), q, FD_STEP))
        s.J_dart_fd.append(D.dart_jacobian_fd(robot, s.feet, x, FD_STEP))
    return s


def jacobian_checks(s: ModelSamples) -> list[C.Check]:
    m = f"[{s.name}]"
    eq = "eq. 12: J_S = d(r_S - r_C)/dq"
    return [
        C.check_match(f"jacobian.J_S.controller_vs_casadi{m}", eq, s.J_controller, s.J_casadi, TOL_JS,
                      f"m/rad, {len(s.states)} random configurations, Robot.points_jacobian vs CasADi AD"),
        C.check_match(f"jacobian.J_S.casadi_vs_fd{m}", eq, s.J_casadi, s.J_casadi_fd, TOL_FD,
                      f"m/rad, central differences of the CasADi r_S - r_C, step {FD_STEP:g} rad"),
        C.check_match(f"jacobian.J_S.controller_vs_fd{m}", eq, s.J_controller, s.J_dart_fd, TOL_FD,
                      f"m/rad, central differences of DART's r_S - r_C, step {FD_STEP:g} rad"),
        C.check_match(f"jacobian.com.casadi_vs_dart{m}", "r_C (Sec. III-A), CoM of the URDF masses", s.com_casadi,
                      s.com_dart, TOL_POS, "m, CasADi r_C vs skel.getCOM()"),
        C.check_match(f"jacobian.contact_points.casadi_vs_dart{m}", "r_S (Fig. 4): sole corners", s.points_casadi,
                      s.points_dart, TOL_POS, "m, CasADi sole corners vs Robot.points_world"),
    ]


def static_forces(mass: float, points: np.ndarray, com: np.ndarray) -> np.ndarray:
    """Contact forces f_S (alpha x 3, N) for standing still: f_P = M g, desired ZMP under the CoM (eq. 10)."""
    return distribute_contact_forces(mass * C.GRAVITY, np.asarray(com)[:2], points)


def static_torques(s: ModelSamples, f_S: list) -> tuple[list, list]:
    """tau = J_S^T f_S per sample (controller's J_S), and DART's static terms."""
    taus = [J.T @ f.ravel() for J, f in zip(s.J_controller, f_S)]
    terms = [D.static_terms(s.robot, s.feet, x) for x in s.states]
    return taus, terms


def gaf_checks(s: ModelSamples, seed: int = SEED) -> list[C.Check]:
    m = f"[{s.name}]"
    mass = s.kin.mass
    f_static = [static_forces(mass, p, c) for p, c in zip(s.points_dart, s.com_dart)]
    taus, terms = static_torques(s, f_static)
    rest = [D.forward_dynamics(s.robot, s.feet, x, np.zeros_like(x), tau, f) for x, tau, f in zip(s.states, taus, f_static)]
    rng = np.random.default_rng(seed + 1)
    com_acc, f_random = [], []
    for x in s.states:
        dx = rng.normal(0.0, 1.0, len(x))
        tau = rng.normal(0.0, 20.0, s.kin.n_joints)
        f = mass * C.GRAVITY / len(s.points_dart[0]) + rng.normal(0.0, 100.0, (len(s.points_dart[0]), 3))
        com_acc.append(D.forward_dynamics(s.robot, s.feet, x, dx, tau, f).com_acceleration)
        f_random.append(f)
    return [
        C.check_static_gravity_free(f"gaf.static_torque_is_JS_T_fS{m}", s.J_controller, f_static, terms, TOL_TAU),
        C.check_static_equilibrium(f"gaf.static_equilibrium{m}", [r.accelerations for r in rest],
                                   [r.mass_matrix for r in rest], TOL_RESIDUAL),
        C.check_newton(f"gaf.newton_eq5_full_dynamics{m}", mass, com_acc, f_random, TOL_FORCE),
    ]


@dataclass
class DistributionSamples:
    """Contact sets (relative to the CoM, as printed), GAFs, ZMPs and yaw targets (lists)."""

    points: list = field(default_factory=list)  # alpha x 3, m
    gafs: list = field(default_factory=list)  # f_P, N
    zmps: list = field(default_factory=list)  # (x_P, y_P), m
    yaw_targets: list = field(default_factory=list)  # tau_z, N m


def _sole_on_ground(foot, centre_xy, yaw: float) -> np.ndarray:
    """The 4 corners (4 x 3, m) of a flat sole with its centre at ``centre_xy`` and heading ``yaw`` (rad)."""
    c, s = np.cos(yaw), np.sin(yaw)
    local = (foot.corners_local - foot.centre_local)[:, :2]
    xy = local @ np.array([[c, s], [-s, c]]) + centre_xy
    return np.column_stack([xy, np.zeros(4)])


def distribution_samples(s: ModelSamples, seed: int = SEED, n: int = N_CONFIGS) -> DistributionSamples:
    """Flat soles on the ground, relative to the CoM's ground projection (as printed, r_S from the CoM).

    Per sample: both soles (alpha = 8) at random placements (feet 0.1-0.4 m apart, within 0.2 m
    of the CoM, yaw within 0.5 rad) and the left sole alone (alpha = 4); a GAF of 0.5-1.5 M g down
    with +-100 N horizontal, a ZMP near the soles' centroid, a yaw target of ~50 N m.
    """
    rng = np.random.default_rng(seed + 2)
    left, right = s.robot.feet["left"], s.robot.feet["right"]
    d = DistributionSamples()
    for _ in range(n):
        mid = rng.uniform(-0.2, 0.2, 2)
        half = 0.5 * rng.uniform(0.1, 0.4)
        heading = rng.uniform(-0.5, 0.5)
        side = np.array([-np.sin(heading), np.cos(heading)])
        both = np.vstack([_sole_on_ground(left, mid + half * side, heading + rng.uniform(-0.5, 0.5)),
                          _sole_on_ground(right, mid - half * side, heading + rng.uniform(-0.5, 0.5))])
        for P in (both, both[:4]):
            d.points.append(P)
            d.gafs.append(np.array([rng.normal(0, 100), rng.normal(0, 100), -s.kin.mass * 9.81 * rng.uniform(0.5, 1.5)]))
            d.zmps.append(P[:, :2].mean(axis=0) + rng.normal(0.0, 0.03, 2))
            d.yaw_targets.append(rng.normal(0.0, 50.0))
    return d


def qp_forces(points, gaf, zmp) -> np.ndarray:
    """min |f_S|^2 subject to eq. 9 for each axis: A_z f_k = f_kP [x_P, y_P, 1] (k = x, y, z)."""
    A = distribution_matrix(points)
    w = np.array([zmp[0], zmp[1], 1.0])
    alpha = A.shape[1]
    A_full = np.kron(np.eye(3), A)  # unknowns [f_x (alpha), f_y (alpha), f_z (alpha)]
    b = np.concatenate([gaf[k] * w for k in range(3)])
    return C.solve_min_norm_qp(A_full, b).reshape(3, alpha).T


def distribution_checks(d: DistributionSamples, right_inverse=min_norm_right_inverse) -> list[C.Check]:
    A = [distribution_matrix(p) for p in d.points]
    forces = [distribute_contact_forces(f, z, p) for f, z, p in zip(d.gafs, d.zmps, d.points)]
    yaw = [distribute_yaw_moment(t, p) for t, p in zip(d.yaw_targets, d.points)]
    return [
        C.check_right_inverse("distribution.Az_right_inverse", A, right_inverse, TOL_DIST),
        C.check_min_norm("distribution.min_norm_equals_qp", forces,
                         [qp_forces(p, f, z) for p, f, z in zip(d.points, d.gafs, d.zmps)], TOL_QP),
        C.check_force_sum("distribution.forces_sum_to_gaf", forces, d.gafs, TOL_DIST_FORCE),
        C.check_centre_of_pressure("distribution.cop_is_desired_zmp", forces, d.points, d.zmps, TOL_DIST),
        C.check_printed_form_singular("distribution.printed_inverse_singular", A, TOL_SINGULAR),
        C.check_yaw_right_inverse("distribution.B_right_inverse", [moment_matrix(p) for p in d.points],
                                  [distribute_yaw_moment(1.0, p) for p in d.points], TOL_DIST),
        C.check_yaw_moment("distribution.yaw_moment_equals_target", yaw, d.points, d.yaw_targets, TOL_DIST),
    ]


def run_verification(models: list[str] | None = None, n_configs: int = N_CONFIGS, seed: int = SEED) -> list[C.Check]:
    """Every check, for every model whose URDF exists (model I, and model II once it is written)."""
    results = []
    for i, name in enumerate(models or available_models()):
        s = gather_samples(name, n_configs, seed)
        results += jacobian_checks(s) + gaf_checks(s, seed)
        if i == 0:
            results += distribution_checks(distribution_samples(s, seed))
    return results


def write_json(results: list[C.Check], path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"checks": [c.as_dict() for c in results]}, indent=2) + "\n")


def table(results: list[C.Check]):
    from rich.markup import escape
    from rich.table import Table

    t = Table(title="repro verify: symbolic checks (CasADi, DART, finite differences)")
    for col, kw in (("check", {"no_wrap": True}), ("equation", {}), ("max error", {"justify": "right"}),
                    ("tolerance", {"justify": "right"}), ("result", {})):
        t.add_column(col, **kw)
    for c in results:
        t.add_row(escape(c.name), escape(c.equation), f"{c.max_error:.2e}", f"{c.tolerance:.0e}",
                  "[green]pass[/green]" if c.passed else "[bold red]FAIL[/bold red]")
    return t
