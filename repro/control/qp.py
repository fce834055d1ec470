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

import ctypes
import math
import time
import weakref
from dataclasses import dataclass
from functools import lru_cache
from importlib.metadata import version

import daqp
import llvmlite.binding
import numpy as np
from numba import types

from repro.jit import njit
from repro.schema import ControllerCfg, QpCfg

INF = 1.0e30  # daqp's "no bound"
HARD, SOFT = 5, 0  # daqp sense codes: equality / inequality
LEVEL_NAMES = ("all hard", "CoP and yaw soft", "horizontal GAF soft", "all soft", "clipped pinv")
# rows of the equality block: 0-2 GAF x, y, z; 3-4 CoP x, y; 5 yaw moment
HARD_ROWS_BY_LEVEL = ((0, 1, 2, 3, 4, 5), (0, 1, 2), (2,), ())
N_LEVELS = len(HARD_ROWS_BY_LEVEL)  # levels solved by daqp (0-3); level 4 is the clipped fallback

# --- daqp's C API, called from compiled code ------------------------------------------------------------------------
# The daqp Python package's shared object exports its C functions. The compiled QP step calls three of them
# (daqp_update_ldp, daqp_solve, and at set-up setup_daqp_main) on structs this module lays out in numpy buffers, with
# the sizes and field offsets of the installed version, read from its DWARF debug information
# (``gdb -batch -ex "ptype /o DAQPProblem" daqp.cpython-311-x86_64-linux-gnu.so``). The calls are the ones
# ``daqp.Model.setup``, ``update`` and ``solve`` make (checked: the same x, exit flag and iteration count on every
# tick of recorded walking runs and on random problems, tests/test_qp_compiled.py). Pointers cross as 64-bit ints
# (the x86-64 and AArch64 calling conventions pass both in the same registers).
DAQP_VERSION = "0.11.0"  # the layouts below are this version's; requirements.lock pins it
if version("daqp") != DAQP_VERSION:
    raise ImportError(f"daqp {version('daqp')} is installed: repro.control.qp lays out daqp {DAQP_VERSION}'s C structs "
                      f"(install daqp=={DAQP_VERSION}, or read the new layouts from its debug information)")
_LIB = ctypes.CDLL(daqp.__file__)  # the same library the compiled calls resolve (loaded once per process)
llvmlite.binding.load_library_permanently(daqp.__file__)
_daqp_update_ldp = types.ExternalFunction("daqp_update_ldp", types.intc(types.intc, types.intp, types.intp))
_daqp_solve = types.ExternalFunction("daqp_solve", types.void(types.intp, types.intp))
_clock_gettime = types.ExternalFunction("clock_gettime", types.intc(types.intc, types.intp))
CLOCK_MONOTONIC = 1  # Linux; the clock of time.perf_counter
for _name, _args, _res in (("allocate_daqp_settings", [ctypes.c_void_p], None),
                           ("setup_daqp_main", [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int],
                            ctypes.c_int),
                           ("free_daqp_workspace", [ctypes.c_void_p], None), ("free_daqp_ldp", [ctypes.c_void_p], None)):
    getattr(_LIB, _name).argtypes, getattr(_LIB, _name).restype = _args, _res
# daqp_update_ldp's mask bits (daqp's constants.h): which of the problem's arrays to read again
UPDATE_RINV, UPDATE_M, UPDATE_V, UPDATE_D, UPDATE_SENSE = 1, 2, 4, 8, 16
# One model's int64 row (``_Models.ib``): DAQPWorkspace (328 bytes), DAQPProblem (80), DAQPResult (64), then the
# constraint senses (int32). DAQPProblem: int n, m, ms at bytes 0, 4, 8; pointers H, f, A, bupper, blower, sense,
# break_points at 16-64; int nh, problem_type at 72, 76. DAQPResult: pointers x, lam at 0, 8; double fval at 16;
# int exitflag, iter at 32, 36.
W_WORK, W_QP, W_RES, W_SENSE = 0, 41, 51, 59  # int64 word offsets
I_EXITFLAG, I_ITER = 2 * W_RES + 8, 2 * W_RES + 9  # int32 offsets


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


@njit
def _fill_wrench(E, px, py, alpha):
    """E (6 x 3 alpha) := the wrench rows of the points (px, py) (module docstring; rows 0-2 of ones, 3-5 of the points).

    E f = [sum f_x, sum f_y, sum f_z, sum x_j f_zj, sum y_j f_zj, sum (x_j f_yj - y_j f_xj)].
    """
    for r in range(6):
        for a in range(3 * alpha):
            E[r, a] = 0.0
    for j in range(alpha):
        E[0, 3 * j] = E[1, 3 * j + 1] = E[2, 3 * j + 2] = 1.0
        E[3, 3 * j + 2] = px[j]
        E[4, 3 * j + 2] = py[j]
        E[5, 3 * j] = -py[j]
        E[5, 3 * j + 1] = px[j]


def wrench_rows(points_c: np.ndarray) -> np.ndarray:
    """The 6 x 3 alpha matrix E of the equality rows (module docstring), points relative to any origin."""
    p = np.ascontiguousarray(points_c, dtype=float)
    E = np.zeros((6, 3 * len(p)))
    _fill_wrench(E, np.ascontiguousarray(p[:, 0]), np.ascontiguousarray(p[:, 1]), len(p))
    return E


@njit
def _clip(f, alpha, fz_min, mu_in):
    """f (alpha x 3, N) moved into the constraint set in place: n_j >= fz_min, f_t scaled into the circle of mu_in n_j.

    The circle of radius mu cos(pi/K) n_j is the one inscribed in the pyramid, so the result lies in the pyramid."""
    for j in range(alpha):
        f[j, 2] = min(f[j, 2], -fz_min)
        limit = mu_in * (-f[j, 2])
        t = math.sqrt(f[j, 0] * f[j, 0] + f[j, 1] * f[j, 1])
        if t > limit:
            s = limit / max(t, 1e-300)
            f[j, 0] *= s
            f[j, 1] *= s


def clip_to_constraints(f_S: np.ndarray, cfg: QpCfg) -> np.ndarray:
    """Forces moved into the constraint set: n_j >= fz_min, tangential force scaled into the pyramid (level 4)."""
    f = np.array(f_S, dtype=float)
    _clip(f, len(f), float(cfg.fz_min), float(cfg.mu * np.cos(np.pi / cfg.cone_faces)))
    return f


@njit
def cop_reachable(px, py, k, qx, qy):
    """True when the point (qx, qy) lies in the convex hull of the k points (px, py), no hull built.

    q is in the hull exactly when no half-plane bounded by a line through q holds every point,
    i.e. when the directions from q to the points leave no angular gap wider than pi.
    """
    xmin, xmax, ymin, ymax = px[0], px[0], py[0], py[0]
    for j in range(1, k):
        xmin, xmax = min(xmin, px[j]), max(xmax, px[j])
        ymin, ymax = min(ymin, py[j]), max(ymax, py[j])
    if qx < xmin - 1e-9 or qx > xmax + 1e-9 or qy < ymin - 1e-9 or qy > ymax + 1e-9:
        return False  # outside the bounding box (by more than the angle test's tolerance): the cheap exit
    a = np.empty(k)
    for j in range(k):
        dx, dy = px[j] - qx, py[j] - qy
        if abs(dx) + abs(dy) < 1e-12:
            return True
        v = math.atan2(dy, dx)
        i = j
        while i > 0 and a[i - 1] > v:  # insertion sort (k <= 8; numba's np.sort costs seconds of compile)
            a[i] = a[i - 1]
            i -= 1
        a[i] = v
    widest = a[0] + 2 * math.pi - a[k - 1]
    for j in range(k - 1):
        widest = max(widest, a[j + 1] - a[j])
    return widest <= math.pi + 1e-12


def _cop_reachable(p, q) -> bool:
    """``cop_reachable`` of the points p (alpha x 2, or (x, y) pairs) and the point q (2)."""
    p = np.asarray(p, dtype=float)
    return bool(cop_reachable(np.ascontiguousarray(p[:, 0]), np.ascontiguousarray(p[:, 1]), len(p), float(q[0]),
                              float(q[1])))


@njit
def _layout(alpha, faces):
    """A model's sizes and the offsets of its arrays in its float row (``_Models.fb``) for alpha points, K faces.

    Returns (n, m_max, H, c, A, upper, lower, x, lam, row length): n = 3 alpha variables, m_max = n simple bounds +
    alpha K pyramid rows + 6 wrench rows (level 0's count; a level with fewer hard rows uses the first ones).
    """
    n = 3 * alpha
    m_max = n + alpha * faces + 6
    o_c = n * n
    o_A = o_c + n
    o_up = o_A + (alpha * faces + 6) * n
    o_lo = o_up + m_max
    o_x = o_lo + m_max
    o_lam = o_x + n
    return n, m_max, 0, o_c, o_A, o_up, o_lo, o_x, o_lam, o_lam + m_max


@njit
def _hard(level, r):
    """Whether wrench row r (0-5) is a hard (equality) row at a fallback level (HARD_ROWS_BY_LEVEL)."""
    return level == 0 or (level == 1 and r < 3) or (level == 2 and r == 2)


@njit
def _now():
    ts = np.zeros(2, dtype=np.int64)
    _clock_gettime(CLOCK_MONOTONIC, ts.ctypes.data)
    return ts[0] + 1e-9 * ts[1]


@njit
def project(f, pts, alpha, shortcut, sh, fb, ib32, ctl):
    """The QP of the module docstring on f (alpha x 3, N, the paper's forces on input, the QP's on output), in place.

    ``pts`` (alpha x 3, m): the points; ``sh``, ``fb``, ``ib32``, ``ctl``: the point count's ``_Models`` (the
    parameters and wrench rows, each level's float data, its daqp structs, the C addresses and warm flags). Returns
    (level, daqp's exit flag, daqp iterations, daqp update + solve wall time [s], read from CLOCK_MONOTONIC).

    With ``shortcut`` a feasible f is the optimum (zero cost) and is returned as it is. Otherwise the points are taken
    about their centroid, the wrench targets e = E f_ref computed, and the first level that can hold found by exact
    tests: the vertical GAF row needs n_z >= alpha fz_min; the horizontal GAF rows need f_P,xy inside the K-gon of
    n_z (the Minkowski sum of the points' pyramids); the CoP rows need the CoP of the forces above fz_min,
    q = (n_z CoP - fz_min sum p_j) / (n_z - alpha fz_min), inside the points' hull. From that level on, each level's
    cost H = I + E_s' W E_s, c = -f_ref - E_s' W e_s (its soft rows s), its hard rows and targets are written into its
    model's arrays and daqp updated (a warm model: the data that changed; a cold one: everything, the senses too, so
    it starts from the template active set) and solved; the first optimal answer is returned. None: level 4, f clipped.
    """
    fz_min, mu_in, w_force, w_moment = sh[0], sh[1], sh[2], sh[3]
    K = int(sh[4])
    n, m_max, o_H, o_c, o_A, o_up, o_lo, o_x, o_lam, _ = _layout(alpha, K)
    o_faces = 5
    o_E = o_faces + 2 * K
    o_e = o_E + 6 * n
    if shortcut:
        ok = True
        for j in range(alpha):
            if not f[j, 2] <= -fz_min:
                ok = False
            for k in range(K):
                if sh[o_faces + 2 * k] * f[j, 0] + sh[o_faces + 2 * k + 1] * f[j, 1] + mu_in * f[j, 2] > 0.0:
                    ok = False
        if ok:
            return 0, 1, 0, 0.0
    E, e = sh[o_E:o_E + 6 * n], sh[o_e:o_e + 6]  # E row-major, 6 x n (flat indexing: no reshape to compile)
    sx = sy = 0.0
    for j in range(alpha):
        sx += pts[j, 0]
        sy += pts[j, 1]
    sx, sy = sx / alpha, sy / alpha
    for j in range(alpha):  # the point-dependent entries of E (``_fill_wrench``), about the centroid
        x, y = pts[j, 0] - sx, pts[j, 1] - sy
        E[3 * n + 3 * j + 2] = E[5 * n + 3 * j + 1] = x
        E[4 * n + 3 * j + 2] = y
        E[5 * n + 3 * j] = -y
    for r in range(6):
        s = 0.0
        for a in range(n):
            s += E[r * n + a] * f[a // 3, a % 3]
        e[r] = s
    ex, ey, n_z, mx, my = e[0], e[1], -e[2], e[3], e[4]  # n_z: the total normal force, N
    n_min = alpha * fz_min
    vertical_ok = n_z >= n_min
    gaf_ok = False
    if vertical_ok:
        widest = -np.inf
        for k in range(K):
            widest = max(widest, sh[o_faces + 2 * k] * ex + sh[o_faces + 2 * k + 1] * ey)
        gaf_ok = widest <= mu_in * n_z
    spare = n_z - n_min
    cop_ok = gaf_ok and spare > 0 and cop_reachable(E[3 * n + 2:4 * n:3], E[4 * n + 2:5 * n:3], alpha, -mx / spare,
                                                    -my / spare)
    first = 0 if cop_ok else 1 if gaf_ok else 2 if vertical_ok else 3
    iterations, solver_s = 0, 0.0
    n_base = n + alpha * K  # simple bounds and pyramid rows, before the hard rows
    for level in range(first, N_LEVELS):
        row = fb[level]
        H, c = row[o_H:o_H + n * n], row[o_c:o_c + n]  # H row-major, n x n
        soft = level > 0
        for a in range(n):
            c[a] = -f[a // 3, a % 3]
        if soft:  # H = I + E_s' W E_s, c = -f_ref - E_s' W e_s
            for a in range(n):
                for b in range(n):
                    acc = 0.0
                    for r in range(6):
                        if not _hard(level, r):
                            acc += E[r * n + a] * (w_force if r < 3 else w_moment) * E[r * n + b]
                    H[a * n + b] = acc + (1.0 if a == b else 0.0)
                acc = 0.0
                for r in range(6):
                    if not _hard(level, r):
                        acc += E[r * n + a] * ((w_force if r < 3 else w_moment) * e[r])
                c[a] -= acc
        i = 0
        for r in range(6):  # the hard rows (level 0's point rows change; the GAF rows are written once) and targets
            if _hard(level, r):
                if level == 0:
                    for a in range(n):
                        row[o_A + (alpha * K + i) * n + a] = E[r * n + a]
                row[o_up + n_base + i] = row[o_lo + n_base + i] = e[r]
                i += 1
        warm = ctl[level, 3] == 1
        if warm:
            mask = UPDATE_V | UPDATE_D | (UPDATE_RINV if soft else 0) | (UPDATE_M if level == 0 else 0)
        else:
            mask = UPDATE_RINV | UPDATE_M | UPDATE_V | UPDATE_D | UPDATE_SENSE
        t0 = _now()
        _daqp_update_ldp(mask, ctl[level, 0], ctl[level, 1])
        _daqp_solve(ctl[level, 2], ctl[level, 0])
        solver_s += _now() - t0
        exitflag, its = ib32[level, I_EXITFLAG], ib32[level, I_ITER]
        iterations += its
        ctl[level, 3] = 1 if exitflag == 1 else 0
        if exitflag == 1:
            for a in range(n):
                f[a // 3, a % 3] = row[o_x + a]
            return level, 1, iterations, solver_s
    _clip(f, alpha, fz_min, mu_in)
    return N_LEVELS, 0, iterations, solver_s


def _free_models(lib, ib, works) -> None:
    """Free the C allocations of the workspaces at ``works`` (addresses into ``ib``, kept alive until then)."""
    for w in works:
        lib.free_daqp_workspace(w)
        lib.free_daqp_ldp(w)


class _Models:
    """The four daqp models (levels 0-3) of one point count: C workspaces, problem data, buffers (``project``'s).

    ``sh``: fz_min, mu cos(pi/K), w_force, w_moment, K, the K face directions (cos, sin), the wrench rows E (6 x n),
    the targets e (6). ``fb[level]``: H, c, A, upper, lower, x, lam (``_layout``). ``ib[level]``: the DAQPWorkspace,
    DAQPProblem and DAQPResult, the senses (``W_*``). ``ctl[level]``: the addresses of those three and the warm flag
    (1: the last solve was optimal, the next starts from its active set). The C structs point into these arrays,
    which live as long as this object; the workspaces' own allocations are freed with it.
    """

    def __init__(self, alpha: int, cfg: QpCfg):
        K = cfg.cone_faces
        n, m_max, o_H, o_c, o_A, o_up, o_lo, o_x, o_lam, row_f = _layout(alpha, K)
        G = _cone_rows(alpha, K, cfg.mu)
        self.alpha = alpha
        self.sh = np.zeros(5 + 2 * K + 6 * n + 6)
        mu_in = cfg.mu * np.cos(np.pi / K)
        self.sh[:5] = cfg.fz_min, mu_in, cfg.w_force, cfg.w_moment, K
        self.sh[5:5 + 2 * K] = G[:K, :2].ravel()
        E = self.sh[5 + 2 * K:5 + 2 * K + 6 * n].reshape(6, n)
        _fill_wrench(E, np.zeros(alpha), np.zeros(alpha), alpha)
        self.fb = np.zeros((N_LEVELS, row_f))
        self.ib = np.zeros((N_LEVELS, W_SENSE + (m_max + 1) // 2), dtype=np.int64)
        self.ib32 = self.ib.view(np.int32)
        self.ctl = np.zeros((N_LEVELS, 4), dtype=np.int64)
        base_f, base_i = self.fb.ctypes.data, self.ib.ctypes.data
        for level, hard in enumerate(HARD_ROWS_BY_LEVEL):
            row, irow, irow32 = self.fb[level], self.ib[level], self.ib32[level]
            m_A = len(G) + len(hard)
            m = n + m_A
            row[o_H:o_H + n * n] = np.eye(n).ravel()
            A = row[o_A:o_A + m_A * n].reshape(m_A, n)
            A[:len(G)] = G
            A[len(G):] = E[list(hard)] if all(r < 3 for r in hard) else 0.0  # the GAF rows are constant
            up, lo = row[o_up:o_up + m], row[o_lo:o_lo + m]
            up[:n], lo[:n] = INF, -INF
            up[2:n:3] = -cfg.fz_min
            up[n:], lo[n:n + len(G)], lo[n + len(G):] = 0.0, -INF, 0.0
            sense = irow32[2 * W_SENSE:2 * W_SENSE + m]
            sense[:] = SOFT
            sense[n + len(G):] = HARD
            fa, ia = base_f + 8 * level * self.fb.shape[1], base_i + 8 * level * self.ib.shape[1]
            qp32 = irow32[2 * W_QP:2 * W_QP + 20]
            qp32[0], qp32[1], qp32[2] = n, m, n  # n, m, ms (the simple bounds)
            irow[W_QP + 2:W_QP + 9] = [fa + 8 * o_H, fa + 8 * o_c, fa + 8 * o_A, fa + 8 * o_up, fa + 8 * o_lo,
                                       ia + 8 * W_SENSE, 0]
            irow[W_RES], irow[W_RES + 1] = fa + 8 * o_x, fa + 8 * o_lam
            self.ctl[level, :3] = ia + 8 * W_WORK, ia + 8 * W_QP, ia + 8 * W_RES
            _LIB.allocate_daqp_settings(int(self.ctl[level, 0]))
            setup_time = ctypes.c_double(0.0)
            flag = _LIB.setup_daqp_main(int(self.ctl[level, 1]), int(self.ctl[level, 0]),
                                        ctypes.byref(setup_time), 0)
            if flag < 0:
                raise RuntimeError(f"daqp's setup of the level-{level} QP for {alpha} points failed (exit flag {flag})")
        weakref.finalize(self, _free_models, _LIB, self.ib, [int(w) for w in self.ctl[:, 0]])

    def cold(self) -> None:
        """Every model's next solve starts from its template active set (the senses), as a new model's does."""
        self.ctl[:, 3] = 0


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
    """The daqp models of one controller, kept between its ticks (four per point count: levels 0-3).

    Each (alpha, level) model is set up once (``_Models``) and updated in place after that: no
    allocation per tick, and every solve starts from the active set of the last solve of that
    model (daqp's warm start), which cuts the iterations from about 4 to about 1 (docs/qp.md). A
    model whose solve failed starts its next solve cold. One workspace belongs to one run: a
    module-level cache would make a trace depend on the runs before it in the process.
    """

    def __init__(self):
        self._sets: dict[int, _Models] = {}  # alpha -> its four models
        self._key = None  # the QpCfg values the models were built for

    def models(self, alpha: int, cfg: QpCfg) -> _Models:
        """The point count's ``_Models`` (built on first use; a workspace serves one QpCfg, a new one rebuilds)."""
        key = _cfg_key(cfg)
        if key != self._key:
            self._sets.clear()
            self._key = key
        md = self._sets.get(alpha)
        if md is None:
            md = self._sets[alpha] = _Models(alpha, cfg)
        return md

    def prepare(self, alphas, cfg: QpCfg) -> None:
        """Set up every (alpha, level) model before the run, so that no tick pays daqp's setup.

        A model's first setup allocates its workspace and costs about 100 us more than an update;
        taken on the tick where a sole lifts off or a level is first used, it was the slowest
        solving tick of the stand_push runs (docs/qp.md). The whole step is then run on problems
        of each level (``_warm_up_problems``), since its first calls are slower than later ones.
        Each prepared model still starts its first real solve cold (from the level's template
        active set), as an unprepared one does.
        """
        for alpha in alphas:
            self.models(alpha, cfg)
            for _ in range(WARM_UP_CALLS):
                for f_ref, points in _warm_up_problems(alpha, cfg):
                    project_contact_forces(f_ref, points, cfg, shortcut=False, workspace=self)
        for md in self._sets.values():
            md.cold()


def project_in_place(f_S: np.ndarray, points: np.ndarray, alpha: int, cfg: QpCfg, workspace: QpWorkspace,
                     shortcut: bool = True) -> QpResult:
    """``project_contact_forces`` of f_S[:alpha] at points[:alpha], the answer written into f_S[:alpha].

    f_S and points: C-contiguous float arrays of at least alpha rows of 3 (the compiled loop's buffers).
    """
    cpu_clock = time.thread_time if cfg.log_timing else _no_clock  # a system call (5 us here): only when logged
    t0, c0 = time.perf_counter(), cpu_clock()
    md = workspace.models(alpha, cfg)
    level, exitflag, iterations, solver_s = project(f_S, points, alpha, shortcut, md.sh, md.fb, md.ib32,
                                                    md.ctl)
    return QpResult(f_S[:alpha].copy(), level, exitflag, iterations, solver_s, time.perf_counter() - t0,
                    cpu_clock() - c0)


def project_contact_forces(f_ref: np.ndarray, points: np.ndarray, cfg: QpCfg, shortcut: bool = True,
                           workspace: QpWorkspace | None = None) -> QpResult:
    """The feasible contact forces (alpha x 3, N) nearest the paper's, with the same wrench (module docstring).

    ``f_ref`` (alpha x 3, N, force on the ground) are the paper's forces: eqs. 10-11 plus the yaw
    forces of eq. 21 if any; ``points`` (alpha x 3, m) the contact points, same (world) frame. The
    targets of the equality rows are the wrench of f_ref: its sum (the GAF), its CoP (the ZMP) and
    its yaw moment. With ``shortcut`` a feasible f_ref is returned without calling the solver (it
    is the optimum, cost zero); ``shortcut=False`` always solves (the tests compare both).
    ``workspace``: the run's QpWorkspace (warm-started models); None solves cold (``_COLD``).
    The step is one compiled call (``project``), daqp's C functions included (docs/qp.md, "Solve time per tick").
    """
    f = np.array(f_ref, dtype=float, order="C")
    points = np.ascontiguousarray(points, dtype=float)
    if workspace is None:
        workspace = _COLD
        workspace.models(len(points), cfg).cold()
    return project_in_place(f, points, len(points), cfg, workspace, shortcut)


_COLD = QpWorkspace()
"""The workspace of the calls without one: every model is marked cold before each such call, so that it starts from
its level's template active set and gives a new workspace's answer, bit for bit (tests/test_qp_compiled.py), without
setting up four daqp models per call. No run uses it (each controller has its own)."""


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
