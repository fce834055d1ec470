"""Contact force distribution by a QP with unilateral and friction constraints (a departure).

The paper distributes the GAF by the minimum-norm inverse of eqs. 10-11, which may command a
corner to pull (NOTES.md). ``controller.distribution: qp`` instead solves, each control tick,

    min_f  1/2 ||f - f_ref||^2
    s.t.   sum_j f_Sj = f_P                                  (eq. 7, 3 rows: the GAF)
           sum_j (x_Sj, y_Sj) f_zSj = f_zP (x_P, y_P)         (eqs. 8-9, 2 rows: the CoP at the ZMP)
           sum_j (x_Sj f_ySj - y_Sj f_xSj) = tau_ref          (eq. 16, 1 row: the yaw moment)
           -f_zSj >= fz_min                                   (unilateral, every point j)
           c_k f_xSj + s_k f_ySj <= mu cos(pi/K) (-f_zSj)     (friction pyramid, K faces, every j)

for the forces f (alpha x 3, N) the robot applies to the ground (sign of ``repro.control.gaf``:
normal force n_j = -f_zSj > 0). f_ref are the paper's forces, eqs. 10-11 plus the yaw forces
B^# tau_z of eq. 21 when the yaw layer asks for a moment; the targets f_P, (x_P, y_P) and tau_ref
are f_ref's own sum, CoP and yaw moment (about the centroid of the points), so the QP keeps the
wrench the paper's layers asked for and changes only how it is shared. The pyramid is the K-gon
inscribed in the Coulomb circle |f_t| <= mu n. Small dense problem (3 alpha variables, alpha K
+ 6 rows), solved by daqp.

Why the distance to f_ref and not ||f||^2: for the normal forces the two costs are the same
problem. f_ref,z = A_z^# b is the minimum-norm solution of A_z f_z = b (the CoP and vertical
rows above), so on that affine set ||f_z||^2 = ||f_ref,z||^2 + ||f_z - f_ref,z||^2 and the QP
minimises eq. 10's norm exactly. The paper's horizontal forces (eq. 11: the same weighting as
the vertical ones, every f_Sj parallel to f_P) are not the minimum-norm solution of the
physical rows alone; measuring the distance to them keeps the QP's answer equal to the paper's
(to solver precision) whenever the paper's forces already push and lie inside the cone.

When the equalities cannot all hold (a ZMP on the support edge leaves some corner below
fz_min, or |f_P,xy| outside the cone of the total normal force), rows become weighted costs, in
this order (the *fallback level*, logged as ``qp_fallback``):

  0  all rows hard;
  1  CoP and yaw rows soft (weight ``w_moment``, 1/m^2), the GAF rows hard;
  2  the horizontal GAF rows soft as well (weight ``w_force``), the vertical GAF hard;
  3  every row soft;
  4  daqp failed even so: the paper's forces clipped (n_j >= fz_min, tangential forces scaled
     into the pyramid). Never seen in the runs of docs/qp.md; kept so a tick always has forces.

Differs from the paper: the paper's eq. 10 has no inequality constraints; this whole module is a
departure, selected by ``controller.distribution: qp`` (default ``pinv``, the paper's).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass
from functools import lru_cache

import daqp
import numpy as np

from repro.schema import ControllerCfg, QpCfg

INF = 1.0e30  # daqp's "no bound"
HARD, SOFT = 5, 0  # daqp sense codes: equality / inequality
LEVEL_NAMES = ("all hard", "CoP and yaw soft", "horizontal GAF soft", "all soft", "clipped pinv")
# rows of the equality block: 0-2 GAF x, y, z; 3-4 CoP x, y; 5 yaw moment
HARD_ROWS_BY_LEVEL = ((0, 1, 2, 3, 4, 5), (0, 1, 2), (2,), ())
_LEVEL_ROWS = [(np.array(h, dtype=int), np.array([i for i in range(6) if i not in h], dtype=int)) for h in HARD_ROWS_BY_LEVEL]
# levels whose hard rows are GAF rows only (1, 2): those rows of E do not depend on the points, so the level's
# constraint matrix is constant (written in its template; no tick rewrites it or hands it to daqp's update)
_A_FIXED = tuple(all(r < 3 for r in h) for h in HARD_ROWS_BY_LEVEL)


@dataclass
class QpResult:
    """One tick of the QP: the forces and how they were obtained."""

    f_S: np.ndarray  # alpha x 3, N, force on the ground
    level: int  # fallback level, 0..4 (module docstring)
    exitflag: int  # daqp's exit flag of the accepted solve (1 optimal), 0 at level 4
    iterations: int  # daqp iterations summed over the attempts
    solver_s: float  # wall time of daqp's model update + solve, summed over the attempts, s
    wall_s: float  # wall-clock time of the whole distribution (matrices, solves), s
    cpu_s: float  # CPU time of this thread for the same (excludes preemption by other processes), s; NaN unless
    # controller.qp.log_timing (reading the thread's CPU clock is a system call: 5 us a tick on the project machine)


def _no_clock() -> float:
    """The CPU clock of a QP step whose timing is not logged: NaN, without the system call."""
    return math.nan


@lru_cache(maxsize=8)
def _cone_rows(alpha: int, faces: int, mu: float) -> np.ndarray:
    """(alpha faces) x (3 alpha) rows G with G f <= 0: the inscribed friction pyramid.

    Face k of point j: cos(theta_k) f_xj + sin(theta_k) f_yj + mu cos(pi/K) f_zj <= 0, with
    theta_k = 2 pi k / K: the K-gon inscribed in the circle |f_t| = mu n, n = -f_z.
    """
    th = 2 * np.pi * np.arange(faces) / faces
    face = np.column_stack([np.cos(th), np.sin(th), np.full(faces, mu * np.cos(np.pi / faces))])
    G = np.zeros((alpha * faces, 3 * alpha))
    for j in range(alpha):
        G[j * faces:(j + 1) * faces, 3 * j:3 * j + 3] = face
    G.setflags(write=False)
    return G


@lru_cache(maxsize=32)
def _template(alpha: int, faces: int, mu: float, fz_min: float, level: int):
    """daqp's constraint data of one level, equality targets left at zero: (A, upper, lower, sense).

    Simple bounds first (f_z <= -fz_min, f_x and f_y free), then the pyramid rows G f <= 0, then
    the level's hard equality rows (filled per tick, or here when they are constant: ``_A_FIXED``).
    Read-only: callers copy what they fill.
    """
    G = _cone_rows(alpha, faces, mu)
    hard = _LEVEL_ROWS[level][0]
    n_eq = len(hard)
    A = np.vstack([G, wrench_rows(np.zeros((alpha, 2)))[hard] if _A_FIXED[level] else np.zeros((n_eq, 3 * alpha))])
    upper = np.concatenate([np.full(3 * alpha, INF), np.zeros(len(G) + n_eq)])
    upper[2:3 * alpha:3] = -fz_min
    lower = np.concatenate([np.full(3 * alpha + len(G), -INF), np.zeros(n_eq)])
    sense = np.zeros(len(upper), dtype=np.int32)
    sense[len(upper) - n_eq:] = HARD
    for arr in (A, upper, lower, sense):
        arr.setflags(write=False)
    return A, upper, lower, sense


def wrench_rows(points_c: np.ndarray) -> np.ndarray:
    """The 6 x 3 alpha matrix E of the equality rows (module docstring), points relative to any origin.

    E f = [sum f_x, sum f_y, sum f_z, sum x_j f_zj, sum y_j f_zj, sum (x_j f_yj - y_j f_xj)].
    """
    alpha = len(points_c)
    E = np.zeros((6, 3 * alpha))
    E[0, 0::3] = E[1, 1::3] = E[2, 2::3] = 1.0
    E[3, 2::3] = points_c[:, 0]
    E[4, 2::3] = points_c[:, 1]
    E[5, 0::3] = -points_c[:, 1]
    E[5, 1::3] = points_c[:, 0]
    return E


def clip_to_constraints(f_S: np.ndarray, cfg: QpCfg) -> np.ndarray:
    """Forces moved into the constraint set: n_j >= fz_min, tangential force scaled into the pyramid."""
    f = np.array(f_S, dtype=float)
    f[:, 2] = np.minimum(f[:, 2], -cfg.fz_min)
    limit = cfg.mu * np.cos(np.pi / cfg.cone_faces) * (-f[:, 2])
    t = np.linalg.norm(f[:, :2], axis=1)
    scale = np.where(t > limit, limit / np.maximum(t, 1e-300), 1.0)
    f[:, :2] *= scale[:, None]
    return f


def _cop_reachable(p, q) -> bool:
    """True when the point q (2) lies in the convex hull of the points p (alpha x 2, or (x, y) pairs), no hull built.

    q is in the hull exactly when no half-plane bounded by a line through q holds every point,
    i.e. when the directions from q to the points leave no angular gap wider than pi. Plain
    Python: for 4-8 points it is several times faster than the numpy equivalent.
    """
    qx, qy = float(q[0]), float(q[1])
    pts = p.tolist() if isinstance(p, np.ndarray) else p
    xs, ys = [x for x, _ in pts], [y for _, y in pts]
    if qx < min(xs) - 1e-9 or qx > max(xs) + 1e-9 or qy < min(ys) - 1e-9 or qy > max(ys) + 1e-9:
        return False  # outside the bounding box (by more than the angle test's tolerance): the cheap exit
    d = [(x - qx, y - qy) for x, y in pts]
    if any(abs(dx) + abs(dy) < 1e-12 for dx, dy in d):
        return True
    a = sorted(math.atan2(dy, dx) for dx, dy in d)
    widest = max(b - a_ for a_, b in zip(a, a[1:] + [a[0] + 2 * math.pi]))
    return widest <= math.pi + 1e-12


class _Level:
    """One fallback level of one point count: its constant data and the buffers a tick fills."""

    __slots__ = ("hard", "soft", "w", "n_eq", "A", "upper", "lower", "sense", "A_fixed", "EsW", "H", "we", "Ew", "c")

    def __init__(self, alpha: int, cfg: QpCfg, level: int):
        hard, soft = _LEVEL_ROWS[level]
        A, upper, lower, sense = _template(alpha, cfg.cone_faces, cfg.mu, cfg.fz_min, level)
        self.n_eq = len(hard)
        self.hard = _as_slice(hard)  # rows of E in the hard block: a slice selects the same values as the index
        self.soft = _as_slice(soft) if len(soft) else None
        self.w = np.where(soft < 3, cfg.w_force, cfg.w_moment) if len(soft) else None
        # the tick writes its hard rows and their targets into these in place and hands them to daqp
        self.A, self.upper, self.lower, self.sense = A.copy(), upper.copy(), lower.copy(), sense
        self.A_fixed = _A_FIXED[level]  # its hard rows are constant, already in the template's A
        # buffers of the soft rows' cost terms, made on the level's first use (``_level_terms``): a cold call
        # without a workspace builds every level's tables and uses one
        self.EsW = self.H = self.we = self.Ew = self.c = None

    def make_buffers(self, alpha: int) -> None:
        """Allocate the buffers ``_level_terms`` fills in place each tick."""
        n, k = 3 * alpha, self.w.shape[0]
        self.EsW, self.H, self.we, self.Ew, self.c = np.zeros((n, k)), np.zeros((n, n)), np.zeros(k), np.zeros(n), np.zeros(n)


def _as_slice(rows: np.ndarray):
    """``rows`` (increasing indices) as a slice when they are contiguous, else as they are."""
    r = rows.tolist()
    if not r:
        return slice(0, 0)
    return slice(r[0], r[-1] + 1) if r == list(range(r[0], r[-1] + 1)) else rows


class _Tables:
    """What one point count needs on every tick and that no tick changes: built once per workspace."""

    __slots__ = ("G", "E", "E_slots", "eye", "G_xy", "mu_in", "levels", "n_min")

    def __init__(self, alpha: int, cfg: QpCfg):
        self.G, E0, self.eye, G_xy, self.mu_in = _constants(alpha, cfg.cone_faces, cfg.mu)
        self.G_xy = [tuple(row) for row in G_xy.tolist()]
        self.E = E0.copy()  # the wrench rows; the tick overwrites the point-dependent entries:
        # flat indices of E[3, 2::3], E[5, 1::3] (x_j), E[4, 2::3] (y_j), E[5, 0::3] (-y_j)
        n = 3 * alpha
        j = np.arange(alpha)
        self.E_slots = np.concatenate([3 * n + 3 * j + 2, 5 * n + 3 * j + 1, 4 * n + 3 * j + 2, 5 * n + 3 * j])
        self.levels = [_Level(alpha, cfg, level) for level in range(len(_LEVEL_ROWS))]
        self.n_min = alpha * cfg.fz_min  # N, least total normal force


def _cfg_key(cfg: QpCfg) -> tuple:
    return cfg.cone_faces, cfg.mu, cfg.fz_min, cfg.w_force, cfg.w_moment


WARM_UP_CALLS = 12  # calls of each warm-up problem in QpWorkspace.prepare


def _warm_up_problems(alpha: int, cfg: QpCfg) -> list[tuple[np.ndarray, np.ndarray]]:
    """Forces and points (alpha points on a 0.1 m circle) whose QP starts at each level 0-3 (docstring of the module).

    Level 0: every point loaded by N; 1: the CoP outside the points (one point pushes 3N, the
    opposite one pulls N); 2: level 0 plus a horizontal force twice the cone's; 3: every point pulls.
    N grows with fz_min so that the levels hold for any config.
    """
    th = 2 * np.pi * np.arange(alpha) / alpha
    points = np.column_stack([0.1 * np.cos(th), 0.1 * np.sin(th), np.zeros(alpha)])
    N = 100.0 + 10.0 * alpha * cfg.fz_min
    load = np.tile([0.0, 0.0, -N], (alpha, 1))
    off = np.zeros_like(load)
    off[0, 2], off[alpha // 2, 2] = -3 * N, N
    sliding = load.copy()
    sliding[:, 0] = 2 * cfg.mu * N
    return [(load, points), (off, points), (sliding, points), (-load, points)]


class QpWorkspace:
    """The daqp models of one controller, kept between its ticks (one per point count and level).

    Each (alpha, level) gets a ``daqp.Model`` set up once and updated in place after that: no
    workspace allocation per tick, and every solve starts from the active set of the last solve of
    that model (daqp's warm start), which cuts the iterations from about 4 to about 1
    (docs/qp.md). A model whose solve failed starts its next solve cold. The workspace also keeps,
    per point count, the constant matrices and the buffers the ticks fill in place (``_Tables``).
    One workspace belongs to one run: a module-level cache would make a trace depend on the runs
    before it in the process. The answers equal a cold ``daqp.solve`` of the same problem to
    1e-12 N (test).
    """

    def __init__(self):
        self._models: dict[tuple[int, int], list] = {}  # (alpha, level) -> [model, start warm]
        self._tables: dict[int, _Tables] = {}
        self._key = None  # the QpCfg values the tables were built for

    def tables(self, alpha: int, cfg: QpCfg) -> _Tables:
        """The point count's ``_Tables`` (built on first use; a workspace serves one QpCfg, a new one rebuilds)."""
        key = _cfg_key(cfg)
        if key != self._key:
            self._models.clear()
            self._tables.clear()
            self._key = key
        t = self._tables.get(alpha)
        if t is None:
            t = self._tables[alpha] = _Tables(alpha, cfg)
        return t

    def prepare(self, alphas, cfg: QpCfg) -> None:
        """Set up every (alpha, level) model before the run, so that no tick pays daqp's setup.

        A model's first setup allocates its workspace and costs about 100 us more than an update;
        taken on the tick where a sole lifts off or a level is first used, it was the slowest
        solving tick of the stand_push runs (docs/qp.md). The whole tick is then run on problems
        of each level (``_warm_up_problems``), since its first calls are slower than later ones.
        Each prepared model still starts its first real solve cold (its sense, the active set, is
        reset from the level's template then), as an unprepared one does: the traces are the same.
        """
        for alpha in alphas:
            t = self.tables(alpha, cfg)
            for level, lv in enumerate(t.levels):
                if (alpha, level) in self._models:
                    continue
                model = daqp.Model()
                model.setup(t.eye.copy(), np.zeros(3 * alpha), lv.A.copy(), lv.upper.copy(), lv.lower.copy(),
                            lv.sense.copy())
                self._models[(alpha, level)] = [model, False]
            # Run the whole tick a few times per level before the run: the first calls of this code
            # path cost 30-70 us more than later ones (daqp's first solve of a model, the
            # interpreter's specialisation of the code, numpy's first calls), and the first solving
            # tick of a run, often seconds after the start, would pay that on top of its own cost.
            for _ in range(WARM_UP_CALLS):
                for f_ref, points in _warm_up_problems(alpha, cfg):
                    project_contact_forces(f_ref, points, cfg, shortcut=False, workspace=self)
        for entry in self._models.values():
            entry[1] = False  # so every model's first real solve still starts cold, as before

    def solve(self, key, H, c, A, upper, lower, sense, update_H: bool, update_A: bool = True):
        """daqp on one level's data: (x, exitflag, iterations, daqp update + solve wall time [s]).

        A warm model's update leaves out H unless ``update_H`` and A unless ``update_A`` (daqp then keeps the
        values it has, which are the same: the level's cost without soft rows is I, its matrix without point
        rows constant)."""
        t0 = time.perf_counter()
        entry = self._models.get(key)
        if entry is None:
            model = daqp.Model()
            model.setup(H.copy(), c, A.copy(), upper.copy(), lower.copy(), sense.copy())
            entry = self._models[key] = [model, True]
        elif entry[1]:
            entry[0].update(H=H if update_H else None, f=c, A=A if update_A else None, bupper=upper, blower=lower)
        else:
            entry[0].update(H=H.copy(), f=c, A=A, bupper=upper, blower=lower, sense=sense.copy())
        x, _, exitflag, info = entry[0].solve()
        entry[1] = exitflag == 1
        return x, exitflag, int(info["iterations"]), time.perf_counter() - t0


def _level_terms(eye: np.ndarray, lv: _Level, E: np.ndarray, x_ref: np.ndarray, e: np.ndarray):
    """One level's cost (H, c) of min 1/2 f'Hf + c'f, its hard rows and targets written into ``lv``'s buffers.

    H = I + E_s' W E_s, c = -f_ref - E_s' W e_s over the level's soft rows s (none: H = I, c = -f_ref).
    The soft terms are computed into the level's buffers (``out=``): the same ufuncs and matrix products on the
    same operands as the expressions above, so the same bits (I + M and M + I are one IEEE sum), without the
    five temporary arrays a tick would otherwise allocate.
    """
    if lv.soft is None:
        H, c = eye, -x_ref
    else:
        Es = E[lv.soft]
        if lv.H is None:
            lv.make_buffers(len(x_ref) // 3)
        H = np.matmul(np.multiply(Es.T, lv.w, out=lv.EsW), Es, out=lv.H)
        H += eye
        c = np.negative(x_ref, out=lv.c)
        c -= np.matmul(Es.T, np.multiply(lv.w, e[lv.soft], out=lv.we), out=lv.Ew)
    if lv.n_eq:
        if not lv.A_fixed:
            lv.A[-lv.n_eq:] = E[lv.hard]
        lv.upper[-lv.n_eq:] = lv.lower[-lv.n_eq:] = e[lv.hard]
    return H, c


@lru_cache(maxsize=32)
def _constants(alpha: int, faces: int, mu: float):
    """Per point count: the pyramid G, the 6 x 3 alpha wrench rows' fixed entries, I, row weights' slots."""
    G = _cone_rows(alpha, faces, mu)
    E0 = wrench_rows(np.zeros((alpha, 2)))
    eye = np.eye(3 * alpha)
    for arr in (E0, eye):
        arr.setflags(write=False)
    return G, E0, eye, G[:faces, :2].copy(), mu * np.cos(np.pi / faces)


def project_contact_forces(f_ref: np.ndarray, points: np.ndarray, cfg: QpCfg, shortcut: bool = True,
                           workspace: QpWorkspace | None = None) -> QpResult:
    """The feasible contact forces (alpha x 3, N) nearest the paper's, with the same wrench (module docstring).

    ``f_ref`` (alpha x 3, N, force on the ground) are the paper's forces: eqs. 10-11 plus the yaw
    forces of eq. 21 if any; ``points`` (alpha x 3, m) the contact points, same (world) frame. The
    targets of the equality rows are the wrench of f_ref: its sum (the GAF), its CoP (the ZMP) and
    its yaw moment. With ``shortcut`` a feasible f_ref is returned without calling the solver (it
    is the optimum, cost zero); ``shortcut=False`` always solves (the tests compare both).
    ``workspace``: the run's QpWorkspace (warm-started models); None solves cold in a new one.

    Written for the control tick's time budget (docs/qp.md, "Solve time per tick"): constant
    data and buffers come from the workspace, scalar tests run on Python floats, and every number
    handed to daqp is computed by the same operations as in the plain formulation (the traces are
    the same bytes).
    """
    cpu_clock = time.thread_time if cfg.log_timing else _no_clock  # a system call (5 us here): only when logged
    t0, c0 = time.perf_counter(), cpu_clock()
    f_ref = np.asarray(f_ref, dtype=float)
    points = np.asarray(points, dtype=float)
    alpha = len(points)
    if workspace is None:
        workspace = QpWorkspace()
    tb = workspace.tables(alpha, cfg)
    x_ref = f_ref.reshape(-1)
    if shortcut and max(x_ref[2::3].tolist()) <= -cfg.fz_min and (tb.G @ x_ref).max() <= 0.0:
        # f_ref meets every constraint: it is the optimum (zero cost), no solve needed
        return QpResult(f_ref.copy(), 0, 1, 0, 0.0, time.perf_counter() - t0, cpu_clock() - c0)
    # the points about their centroid (well-scaled moment rows), on Python floats: the same sums,
    # in the same order, as points[:, :2] - points[:, :2].sum(axis=0) / alpha
    pts = points.tolist()
    sx = sy = 0.0
    for x, y, _ in pts:
        sx += x
        sy += y
    sx, sy = sx / alpha, sy / alpha
    p = [(x - sx, y - sy) for x, y, _ in pts]
    px, py = [x for x, _ in p], [y for _, y in p]
    E = tb.E  # wrench_rows(p), its four point-dependent rows filled in place
    E.flat[tb.E_slots] = px + px + py + [-y for y in py]  # rows 3, 5 (f_y) <- x; rows 4, 5 (f_x) <- y, -y
    e = E @ x_ref
    ex, ey, n_z, mx, my = e[:5].tolist()
    n_z = -n_z  # total normal force, N
    # Which levels can hold (exact tests, so no level that could hold is skipped):
    # the vertical GAF row needs n_z >= alpha fz_min; the horizontal GAF rows need f_P,xy inside the
    # K-gon of n_z (the Minkowski sum of the points' pyramids); the CoP rows need the CoP of the
    # forces above fz_min, q = (n_z CoP - fz_min sum p_j) / (n_z - alpha fz_min), inside the hull.
    vertical_ok = n_z >= tb.n_min
    gaf_ok = vertical_ok and max(cx * ex + cy * ey for cx, cy in tb.G_xy) <= tb.mu_in * n_z
    spare = n_z - tb.n_min
    cop_ok = gaf_ok and spare > 0 and _cop_reachable(p, (-mx / spare, -my / spare))
    first = 0 if cop_ok else 1 if gaf_ok else 2 if vertical_ok else 3
    iterations, solver_s = 0, 0.0
    for level in range(first, len(_LEVEL_ROWS)):
        lv = tb.levels[level]
        H, c = _level_terms(tb.eye, lv, E, x_ref, e)
        x, exitflag, its, dt = workspace.solve((alpha, level), H, c, lv.A, lv.upper, lv.lower, lv.sense,
                                               update_H=lv.soft is not None, update_A=not lv.A_fixed)
        iterations += its
        solver_s += dt
        if exitflag == 1:
            return QpResult(np.asarray(x).reshape(alpha, 3), level, exitflag, iterations, solver_s,
                            time.perf_counter() - t0, cpu_clock() - c0)
    f = clip_to_constraints(f_ref, cfg)
    return QpResult(f, len(_LEVEL_ROWS), 0, iterations, solver_s, time.perf_counter() - t0, cpu_clock() - c0)


def distribute(cfg: ControllerCfg, f_S: np.ndarray, points: np.ndarray,
               workspace: QpWorkspace | None = None) -> tuple[np.ndarray, QpResult | None]:
    """The controller's last distribution step: the paper's forces as they are (``pinv``), or projected (``qp``).

    ``f_S`` (alpha x 3, N, on the ground) are the forces of eqs. 10-11 and 21. Returns the forces
    to command and the QP's result (None for ``pinv``).
    """
    if cfg.distribution != "qp":
        return f_S, None
    res = project_contact_forces(f_S, points, cfg.qp, workspace=workspace)
    return res.f_S, res


def commanded_force_checks(f_S: np.ndarray, mu: float) -> tuple[int, int]:
    """(pulling points, points outside the friction cone) of commanded forces on the ground.

    A point pulls when its commanded normal force n_j = -f_zSj < 0; a pushing point is outside
    the (circular) cone of Coulomb coefficient ``mu`` when |f_t,j| > mu n_j (1e-9 N slack).
    """
    f = np.asarray(f_S, dtype=float)
    n = -f[:, 2]
    pull = n < 0
    outside = ~pull & (np.linalg.norm(f[:, :2], axis=1) > mu * n + 1e-9)
    return int(pull.sum()), int(outside.sum())


TRACE_COLUMNS = ["pull_corners", "cone_violations", "qp_fallback", "qp_wall_us", "qp_cpu_us", "qp_solver_us"]
"""Extra trace.csv columns (shared/CONTRACT.md welcomes extra columns), from the logged tick:
pull_corners: commanded points pulling (n_j < 0); cone_violations: pushing points commanded
outside the contact model's Coulomb cone; qp_fallback: the QP's fallback level (0 all rows hard;
NaN with pinv); qp_wall_us / qp_cpu_us / qp_solver_us: wall time, thread CPU time of the QP
step, and the wall time of daqp's model update + solve, us."""


def trace_values(cmd, cfg) -> list[float]:
    """The TRACE_COLUMNS of one controller Command under the full config ``cfg``.

    Cone violations are counted against the contact model's coefficient (sim.contact.friction).
    The timing columns are NaN unless controller.qp.log_timing is on: wall times differ from run
    to run, and a trace must be the same bytes for the same config.
    """
    pull, outside = commanded_force_checks(cmd.f_S, cfg.sim.contact.friction)
    return [pull, outside, *qp_columns(getattr(cmd, "qp", None), cfg.controller.qp.log_timing)]


def qp_columns(qp: QpResult | None, log_timing: bool) -> list[float]:
    """The last four TRACE_COLUMNS (qp_fallback and the three times, us) of a tick's QP result; NaN for pinv (None)."""
    if qp is None:
        return [np.nan, np.nan, np.nan, np.nan]
    if not log_timing:
        return [qp.level, np.nan, np.nan, np.nan]
    return [qp.level, qp.wall_s * 1e6, qp.cpu_s * 1e6, qp.solver_s * 1e6]
