"""The verification checks: each compares the things it is given and returns a named Check.

Every function takes what it compares as arguments (Jacobians, forces, masses, matrices or the
function under test), so a test can hand it a perturbed input and see it fail. A check passes
when its max error is <= its tolerance; the errors are absolute, in the unit given in ``detail``.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from repro.model.robot import N_BASE

GRAVITY = np.array([0.0, 0.0, -9.81])  # m/s^2, as repro.control.gaf


@dataclass
class Check:
    name: str
    equation: str  # the paper's equation(s) the check is about
    max_error: float
    tolerance: float
    passed: bool
    detail: str = ""

    def as_dict(self) -> dict:
        return asdict(self)


def _check(name, equation, error, tolerance, detail="") -> Check:
    error = float(error) if np.isfinite(error) else float("inf")
    return Check(name, equation, error, float(tolerance), bool(error <= tolerance), detail)


def max_abs_difference(actual, expected) -> float:
    """max_i |a_i - b_i| over a list of array pairs (inf if a shape differs or a value is NaN)."""
    worst = 0.0
    for a, b in zip(actual, expected, strict=True):
        a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
        if a.shape != b.shape or not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
            return float("inf")
        worst = max(worst, float(np.max(np.abs(a - b))) if a.size else 0.0)
    return worst


def check_match(name, equation, actual, expected, tolerance, detail="") -> Check:
    """Generic: the arrays in ``actual`` equal those in ``expected`` within ``tolerance``."""
    return _check(name, equation, max_abs_difference(actual, expected), tolerance, detail)


# --- gaf: gravity compensation and Newton's law -------------------------------------------------

def check_static_gravity_free(name, J_S, f_S, static_terms, tolerance) -> Check:
    """tau = J_S^T f_S equals the joint rows of DART's static inverse dynamics (eqs. 5, 12-13).

    Per sample: DART's static torque is tau_DART = [c(x, 0) - sum_j J_j^T F_j]_joints with the
    reactions F_j = -f_Sj, i.e. [c + J^T f_S]_joints. ``J_S`` (3 alpha x n), ``f_S`` (alpha x 3, N)
    and ``static_terms`` (dart_probe.StaticTerms) are lists over samples. Equality needs
    sum f_S = M g (derivation in docs/verification.md).
    """
    tau_js, tau_dart = [], []
    for J, f, st in zip(J_S, f_S, static_terms, strict=True):
        f = np.asarray(f, dtype=float).ravel()
        tau_js.append(np.asarray(J).T @ f)
        tau_dart.append((st.gravity_forces + st.point_jacobians.T @ f)[N_BASE:])
    return check_match(name, "eqs. 5, 12-13: tau = J_S^T f_S, sum f_S = M g", tau_js, tau_dart, tolerance,
                       "N m, joint torques")


def check_static_equilibrium(name, accelerations, mass_matrices, tolerance) -> Check:
    """With tau = J_S^T f_S and the reactions -f_S applied at rest, DART's x'' is zero (all rows).

    The error is the unbalanced generalized force M(x) x'' (N on the base translation, N m on
    the rotations and joints), so the tolerance does not depend on how light a link is.
    """
    residual = [np.asarray(M) @ np.asarray(a) for a, M in zip(accelerations, mass_matrices, strict=True)]
    return check_match(name, "eqs. 5, 12-13: static equilibrium, M x'' = 0", residual,
                       [np.zeros_like(r) for r in residual], tolerance, "N and N m, generalized force")


def check_newton(name, mass, com_accelerations, f_S, tolerance) -> Check:
    """Eq. 5: M r_C'' = M g - f_P with f_P = sum_j f_Sj (eq. 7), per sample; ``mass`` in kg."""
    lhs = [mass * np.asarray(a) for a in com_accelerations]
    rhs = [mass * GRAVITY - np.asarray(f).reshape(-1, 3).sum(axis=0) for f in f_S]
    return check_match(name, "eq. 5: M r_C'' = M g - f_P, f_P = sum f_S (eq. 7)", lhs, rhs, tolerance, "N")


# --- distribution: eqs. 9-11 and 16-18 ------------------------------------------------------------

def check_right_inverse(name, matrices, right_inverse, tolerance) -> Check:
    """A A^# = I for each matrix, with A^# = right_inverse(A) (eq. 10)."""
    errors = []
    for A in matrices:
        try:
            P = np.asarray(A) @ right_inverse(np.asarray(A))
        except (np.linalg.LinAlgError, ValueError):  # singular, or shapes that do not multiply
            errors.append(np.inf)
            continue
        errors.append(np.max(np.abs(P - np.eye(P.shape[0]))) if P.shape[0] == P.shape[1] else np.inf)
    return _check(name, "eq. 10: A_z A_z^# = I", max(errors), tolerance, "dimensionless")


def solve_min_norm_qp(A: np.ndarray, b: np.ndarray) -> np.ndarray:
    """argmin |f|^2 subject to A f = b, by CasADi's QP solver (qrqp, an active-set method).

    Independent of eq. 10's closed form: the solver sees only the Hessian 2 I and the equality
    constraints. Raises RuntimeError if the solver does not report success.
    """
    import casadi as ca

    m, n = A.shape
    solver = ca.conic("min_norm", "qrqp", {"h": ca.Sparsity.dense(n, n), "a": ca.Sparsity.dense(m, n)},
                      {"print_iter": False, "print_header": False, "print_info": False, "error_on_fail": True})
    sol = solver(h=2 * ca.DM.eye(n), g=ca.DM.zeros(n), a=ca.DM(A), lba=ca.DM(b), uba=ca.DM(b))
    return np.asarray(sol["x"]).ravel()


def check_min_norm(name, forces, qp_forces, tolerance) -> Check:
    """The distributed forces (eq. 11, alpha x 3) equal the QP's min |f|^2 s.t. A f = b."""
    return check_match(name, "eqs. 10-11: minimum-norm solution of eq. 9", forces, qp_forces, tolerance, "N")


def centre_of_pressure(forces, points) -> np.ndarray:
    """Eq. 8: x_P = sum x_Sj f_zSj / sum f_zSj, likewise y (written here again, independently)."""
    f, p = np.asarray(forces), np.asarray(points)
    return np.array([p[:, 0] @ f[:, 2], p[:, 1] @ f[:, 2]]) / f[:, 2].sum()


def check_centre_of_pressure(name, forces, points, zmps, tolerance) -> Check:
    """The CoP (eq. 8) of the distributed forces is the desired ZMP they were distributed for."""
    cops = [centre_of_pressure(f, p) for f, p in zip(forces, points, strict=True)]
    return check_match(name, "eqs. 8, 10: CoP of f_S = desired ZMP", cops, zmps, tolerance, "m")


def check_force_sum(name, forces, gafs, tolerance) -> Check:
    """Eq. 7: sum_j f_Sj = f_P for the distributed forces."""
    sums = [np.asarray(f).sum(axis=0) for f in forces]
    return check_match(name, "eq. 7: sum f_S = f_P", sums, gafs, tolerance, "N")


def check_printed_form_singular(name, matrices, tolerance) -> Check:
    """The printed A_z^T (A_z^T A_z)^-1 of eq. 10 cannot be formed: A_z^T A_z (alpha x alpha) is singular.

    Error = max over matrices of the reciprocal condition number s_min / s_max of A_z^T A_z, which
    is ~1e-17 (rank 3) for alpha > 3. Passes when every such matrix is numerically singular
    (error <= tolerance), i.e. when the erratum is real for these contact sets.
    """
    rconds, ranks = [], []
    for A in matrices:
        s = np.linalg.svd(np.asarray(A).T @ np.asarray(A), compute_uv=False)
        rconds.append(s[-1] / s[0])
        ranks.append(f"{np.linalg.matrix_rank(np.asarray(A).T @ np.asarray(A))}/{len(s)}")
    detail = f"reciprocal condition number of A_z^T A_z; ranks {sorted(set(ranks))}, cond >= {1 / max(rconds):.1e}"
    return _check(name, "eq. 10 erratum: A_z^T A_z singular (printed A_z^#)", max(rconds), tolerance, detail)


def check_yaw_right_inverse(name, moment_matrices, right_inverses, tolerance) -> Check:
    """B B^# = 1 (eqs. 17-18); B is 1 x 2 alpha, B^# is 2 alpha x 1 (the forces for tau_z = 1 N m)."""
    products = [np.asarray(B).reshape(1, -1) @ np.asarray(Bs).reshape(-1, 1) for B, Bs in
                zip(moment_matrices, right_inverses, strict=True)]
    return check_match(name, "eqs. 17-18: B B^# = 1", products, [np.ones((1, 1))] * len(products), tolerance,
                       "dimensionless")


def yaw_moment(forces_xy, points) -> float:
    """Eq. 16: tau_z = sum_j (x_Sj f_ySj - y_Sj f_xSj), about the origin of ``points`` (N m)."""
    f, p = np.asarray(forces_xy), np.asarray(points)
    return float(np.sum(p[:, 0] * f[:, 1] - p[:, 1] * f[:, 0]))


def check_yaw_moment(name, forces_xy, points, targets, tolerance) -> Check:
    """The yaw moment (eq. 16) of the forces B^# tau_z (eq. 18) equals the target tau_z."""
    moments = [yaw_moment(f, p) for f, p in zip(forces_xy, points, strict=True)]
    return check_match(name, "eqs. 16, 18: tau_z(B^# tau_z) = tau_z", moments, list(targets), tolerance, "N m")
