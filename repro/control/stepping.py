"""A stepping layer for SWC walking (issue 20): step timing and placement from the CoM state.

Beyond the paper (every part a departure, switched on by ``scenario.stepping``, docs/walking.md):

- **Placement from the divergent component of motion** (DCM, capture point) xi = c + c' / omega,
  omega = sqrt(g / z_C). With f_xu = f_yu = 0 the ZMP is the CoM's ground projection truncated to
  the stance sole (the printed balancing), so the CoM coasts while it is over the sole and
  diverges from the sole's edge once past it. ``predict`` integrates that truncated linear
  inverted pendulum (LIPM) over the rest of the step. The landing point is the one for which the
  *next* step, of the nominal duration, ends with the DCM offset from its sole centre that this
  step ends with (sagittally: the neutral rule, whatever speed a push gives is kept, the LIPM
  analogue of SWC's neutral orbits), laterally the steady alternating offset plus a fraction
  (1 - ``lateral_gain``) of this step's deviation from it (with ``outward_deadbeat`` a deviation
  towards the swing side is removed whole: the next step may not land inside the width band to
  take it). On the unpushed steady gait this is the symmetric (mirror) step of eq. 22; with
  ``speed`` set the sagittal offset is that of the steady gait at the reference speed, blended in
  by ``speed_gain``.
- **Step timing**: a step lasts ``step_time`` unless the landing point would lie beyond the leg's
  reach ``max_step`` from the stance sole; then it ends sooner (down to ``min_step_time``).
- **Swing path**: a quintic per horizontal axis from the swing sole's state at lift-off (measured
  position and velocity) to the landing point at rest at the landing time, re-planned every tick
  from its own current state when the landing point or time moves; the height follows the
  step's phase, not d_xy. Eq. 14's PD tracks it; the target is kept within
  ``max_swing_force`` / (the PD's stiffness) of the sole, which bounds the swing force and so the
  reaction eq. 15 puts on the stance leg.
- **Double support**: at touchdown both soles carry the GAF; the old one is released once the
  new one carries ``release_load`` of the measured vertical load (corner springs), or after
  ``max_double_support``.
- **balance: dcm** (the balancing layer changed too; off by default): the horizontal GAF is
  M omega^2 (r_C - p) (through ``controller.com.feedforward``) with the ZMP p of a DCM tracking
  law, p = centre + (1 + k / omega) (xi - xi_ref), clipped to the stance sole shrunk by
  ``zmp_inset``; xi_ref = centre + b_start e^{omega (t - t_td)} is the LIPM with its ZMP at the sole
  centre from the start offset b_start planned for the step (``dcm_gain`` k: the error decays as
  e^{-k t}). The placement predicts the DCM at touchdown under that law (``predict_dcm``) and puts
  the new sole where the next step starts with the offset b0 of the same rules (neutral, or the
  steady gait at the kept speed; the lateral steady offset); ``bias_gain`` learns the start offset's
  error at each touchdown (``learn_start``), which the placement adds.
- **swing_bound: pd_xy**: ``max_swing_force`` bounds eq. 14's whole horizontal force (stiffness and
  damping), the vertical left alone (``bound_pd_xy``).

The tick (``Stepper.update``) is one compiled call when it can be (``stepping_tick``: the soles' points, the touchdown
test and a whole single-support tick with balance: dcm and the quintic path, on the plan's numbers in one PLAN
record); Python does the first step, double support, the touchdown, the printed placement and the linear path. Every
compiled form does the operations of the numpy formulation in the same order: the sole products summed as OpenBLAS's
dgemm and dgemv sum them (``rotations.body_points_into``, ``body_point``), LAPACK's dgesv and glibc's pow and exp
called, so the traces are the same bytes as the Python tick's (tests/test_stepping.py, "bit_for_bit").
"""
from __future__ import annotations

import ctypes
import ctypes.util
import math
from pathlib import Path

import llvmlite.binding
import numpy as np
from numba import types

from repro.control.rotations import body_point, body_point_velocity, body_points_into
from repro.control.support import hull_into, project, shrink_into
from repro.jit import njit, py_max, py_min

G = 9.81  # m/s^2
GRID = np.linspace(-1.6, 0.8, 97)  # m, candidate landing points about the predicted DCM (2.5 cm apart)


def _openblas() -> str:
    """The path of numpy's OpenBLAS (its wheel's ``numpy.libs/libscipy_openblas64_*``), the library whose dgesv
    ``np.linalg.solve`` calls."""
    root = Path(np.__file__).resolve().parent
    for where in (root.parent / "numpy.libs", root / ".dylibs"):
        found = sorted(where.glob("libscipy_openblas64_*"))
        if found:
            return str(found[0])
    raise ImportError(f"repro.control.stepping: no libscipy_openblas64_ beside numpy {np.__version__} ({root}); "
                      "the quintic solves with numpy's own LAPACK")


llvmlite.binding.load_library_permanently(_openblas())  # already loaded by numpy.linalg: the same library
# LAPACK's dgesv, ILP64 (numpy's umath_linalg calls it so): n, nrhs, A, lda, ipiv, B, ldb, info, all by pointer
_dgesv = types.ExternalFunction("scipy_dgesv_64_", types.void(types.intp, types.intp, types.intp, types.intp,
                                                              types.intp, types.intp, types.intp, types.intp))


def _libm() -> str:
    """glibc's libm, whose ``pow`` Python's ``**`` on floats calls; ImportError unless its ``powf64`` is that same
    function (one address)."""
    name = ctypes.util.find_library("m")
    lib = ctypes.CDLL(name) if name else None
    address = (lambda f: ctypes.cast(f, ctypes.c_void_p).value)
    if lib is None or not hasattr(lib, "powf64") or address(lib.powf64) != address(lib.pow):
        raise ImportError(f"repro.control.stepping: no powf64 that is pow in the C library's libm ({name}); the compiled "
                          "tick takes its powers from glibc's pow under that name")
    return name


llvmlite.binding.load_library_permanently(_libm())
# glibc's pow under its _Float64 name (the same function as pow@@GLIBC_2.29, which Python's ``**`` calls): LLVM does not
# know the name, so it leaves pow(x, 2.0) a call; as ``math.pow`` it would become x x, 1 ulp off glibc's pow for about
# 1 x in 1000
_pow = types.ExternalFunction("powf64", types.float64(types.float64, types.float64))


@njit
def sole_points_into(T, local, out, centre):
    """A sole's points in the world frame (m) from its body's transform T (4 x 4, DART's column-major array) and the
    points in the body frame ``local`` (k x 3, the centre first): out (k x 3) = local T_R^T + T_p, and the centre
    alone, centre (3,) = local[0] T_R^T + T_p; ValueError unless T is column-major.

    ``Robot.points_world``'s numpy products, bit for bit: ``body_points_into`` for the k rows (OpenBLAS's dgemm),
    ``body_point`` for the one-row product (its dgemv, which rounds differently from the first of the k rows).
    """
    if T.strides[0] != 8 or T.strides[1] != 32:
        raise ValueError("sole_points_into: the transform is not a column-major 4 x 4 array of float64")
    body_points_into(T, local, local.shape[0], out)
    centre[0], centre[1], centre[2] = body_point(T, local[0])


@njit
def quintic_c345(p0, v0, a0, p1, T, T2, T3, T4, T5):
    """The quintic's coefficients of t^3, t^4, t^5 (3 x n) from (p0, v0, a0) to (p1, 0, 0) in T s (tuples of n);
    T2 .. T5 the powers of T (Python's ``T ** k``, C's pow: compiled, pow(T, 2.0) would become T T, which differs
    from glibc's pow in a last bit for 15 of 20,000 random T).

    The end conditions (position, velocity, acceleration at T equal p1, 0, 0) are a 3 x 3 system
    A c = rhs, solved by LAPACK's dgesv: the routine, the library and the column-major copies of A and rhs
    that ``np.linalg.solve`` hands it, so the same bits (tests/test_stepping.py). The quintic's A has determinant
    2 T^9 > 0 (a singular A would give LAPACK's output, not an error).
    """
    n = len(p0)
    a = np.empty(9)  # column-major
    a[0], a[3], a[6] = T3, T4, T5
    a[1], a[4], a[7] = 3.0 * T2, 4.0 * T3, 5.0 * T4
    a[2], a[5], a[8] = 6.0 * T, 12.0 * T2, 20.0 * T3
    b = np.empty(3 * n)  # column-major, one column per axis
    for i in range(n):
        b[3 * i] = p1[i] - p0[i] - v0[i] * T - 0.5 * a0[i] * T * T
        b[3 * i + 1] = -v0[i] - a0[i] * T
        b[3 * i + 2] = -a0[i]
    iv = np.empty(8, dtype=np.int64)  # n, nrhs, lda, ldb, info, then ipiv (3)
    iv[0], iv[1], iv[2], iv[3], iv[4] = 3, n, 3, 3, 0
    base = iv.ctypes.data
    _dgesv(base, base + 8, a.ctypes.data, base + 16, base + 40, b.ctypes.data, base + 24, base + 32)
    out = np.empty((3, n))
    for i in range(n):
        for r in range(3):
            out[r, i] = b[3 * i + r]
    return out


def quintic(p0, v0, a0, p1, T: float) -> list:
    """Coefficients (6 rows of n floats, lowest order first) of the quintic from (p0, v0, a0) to (p1, 0, 0) in T s
    (``quintic_c345`` for the top three)."""
    p0, v0, a0, p1 = (tuple(float(x) for x in y) for y in (p0, v0, a0, p1))
    T = float(T)
    c345 = quintic_c345(p0, v0, a0, p1, T, T ** 2, T ** 3, T ** 4, T ** 5)
    return [list(p0), list(v0), [0.5 * x for x in a0], *c345.tolist()]


@njit
def quintic_eval_axis(c0, c1, c2, c3, c4, c5, t0, t1, t2, t3, t4, t5):
    """One axis of ``quintic_eval``: position, velocity, acceleration of sum_k c_k t^k at t, t0 .. t5 the powers
    of t (Python's ``t ** k``, as for ``quintic_c345``).

    Each sum from k = 0 up, ((0 + term_0) + term_1) + ...: the operations of the sums over numpy rows, in the
    same order."""
    p = 0.0 + c0 * t0 + c1 * t1 + c2 * t2 + c3 * t3 + c4 * t4 + c5 * t5
    v = 0.0 + 1.0 * c1 * t0 + 2.0 * c2 * t1 + 3.0 * c3 * t2 + 4.0 * c4 * t3 + 5.0 * c5 * t4
    a = 0.0 + 2.0 * c2 * t0 + 6.0 * c3 * t1 + 12.0 * c4 * t2 + 20.0 * c5 * t3
    return p, v, a


def quintic_eval(c, t: float) -> tuple[list, list, list]:
    """Position, velocity, acceleration (lists of n floats) of quintic coefficients ``c`` (6 rows of n) at time t
    (``quintic_eval_axis`` per axis)."""
    rows = c.tolist() if isinstance(c, np.ndarray) else c
    t = float(t)
    powers = (t ** 0, t ** 1, t ** 2, t ** 3, t ** 4, t ** 5)
    p, v, a = [], [], []
    for col in zip(*rows):
        x, dx, ddx = quintic_eval_axis(*(float(y) for y in col), *powers)
        p.append(x)
        v.append(dx)
        a.append(ddx)
    return p, v, a


@njit
def minjerk(u):
    """10 u^3 - 15 u^4 + 6 u^5 on [0, 1] (clamped) and its first two derivatives; the powers glibc's pow (``_pow``), as
    Python's ``**``."""
    u = py_min(py_max(u, 0.0), 1.0)
    return (10.0 * _pow(u, 3.0) - 15.0 * _pow(u, 4.0) + 6.0 * _pow(u, 5.0),
            30.0 * u * u - 60.0 * _pow(u, 3.0) + 30.0 * _pow(u, 4.0),
            60.0 * u - 180.0 * u * u + 120.0 * _pow(u, 3.0))


@njit
def lift_height(s, height, sink, rise=0.35, fall=0.55):
    """Swing-sole height above the ground (m) at step phase s in [0, 1], and its first two phase derivatives.

    Minimum-jerk rise to ``height`` over s in [0, rise], held, minimum-jerk descent over
    [fall, 1] to ``sink`` below the ground (the sole is pressed down to land). Height, velocity
    and acceleration are continuous and zero at both ends of each piece.
    """
    if s < rise:
        m, dm, ddm = minjerk(s / rise)
        return height * m, height * dm / rise, height * ddm / _pow(rise, 2.0)
    if s < fall:
        return height, 0.0, 0.0
    m, dm, ddm = minjerk((s - fall) / (1.0 - fall))
    span = height + sink
    return height - span * m, -span * dm / (1.0 - fall), -span * ddm / _pow(1.0 - fall, 2.0)


def predict(c, v, lo, hi, omega: float, T: float, n: int = 20):
    """CoM position and velocity (per axis) after T s of the truncated LIPM over the sole [lo, hi].

    The ZMP is the CoM projection clipped to [lo, hi] (the printed balancing with f_xu = 0):
    c'' = omega^2 (c - clip(c, lo, hi)). Semi-implicit Euler in n steps; arrays broadcast.
    """
    c = np.array(c, dtype=float)
    v = np.array(v, dtype=float)
    if T <= 0:
        return c, v
    h = T / n
    w2 = omega * omega
    for _ in range(n):
        v = v + h * w2 * (c - np.clip(c, lo, hi))
        c = c + h * v
    return c, v


@njit
def xi_ref_axis(p, b, e):
    """One axis of the step's reference DCM, xi_ref = p + b_start e (``Stepper.xi_ref``; e = e^{omega (t - t_ref)})."""
    return p + b * e


@njit
def law_zmp_axis(x, r, p, g):
    """One axis of the DCM tracking law's ZMP before clipping, p + g (xi - xi_ref) (``Stepper.zmp_law``)."""
    return p + g * (x - r)


@njit
def predict_dcm_kernel(x0, x1, s0, s1, lo0, lo1, hi0, hi1, t, tau, n, b0, b1, g, omega, t_ref):
    """The DCM (x, y) tau s from t under the DCM tracking law, its ZMP clipped to [lo, hi] per axis (Euler, n steps).

    Each step k: xi_ref = s + b_start e^{omega ((t + k h) - t_ref)} (``xi_ref_axis``), the law's ZMP
    z = s + g (xi - xi_ref) (``law_zmp_axis``, g = 1 + k / omega) clipped as np.clip does (max with lo, then
    min with hi; a NaN stays NaN), then xi + h omega (xi - z). Numpy's element-wise operations on the 2-vectors in
    the same order, and C's exp (numpy's exp loop, repro/__init__.py), so the same bits as the array law
    (tests/test_stepping.py).
    """
    if tau <= 0:
        return x0, x1
    h = tau / n
    ho = h * omega
    for k in range(n):
        ek = math.exp(omega * ((t + k * h) - t_ref))
        z0, z1 = law_zmp_axis(x0, xi_ref_axis(s0, b0, ek), s0, g), law_zmp_axis(x1, xi_ref_axis(s1, b1, ek), s1, g)
        if z0 < lo0:
            z0 = lo0
        if z0 > hi0:
            z0 = hi0
        if z1 < lo1:
            z1 = lo1
        if z1 > hi1:
            z1 = hi1
        x0, x1 = x0 + ho * (x0 - z0), x1 + ho * (x1 - z1)
    return x0, x1


# The numbers of the stepping layer's state that the compiled tick (``single_support_tick``) reads and writes: one
# record per Stepper (world frame, m, s, m/s)
PLAN = np.dtype([
    ("t0", "f8"),  # s, start of the phase
    ("t_land", "f8"),  # s, planned landing time of the current swing
    ("landing", "f8", 2),  # m, planned landing point (sole centre)
    ("planned", "?"),  # the swing path's quintic is set (``coeffs``, from t_plan)
    ("coeffs", "f8", (6, 2)),  # the quintic of the horizontal swing path (``quintic``: rows t^0 .. t^5, columns x y)
    ("t_plan", "f8"),  # s
    ("offset", "f8", 2),  # m, DCM offset predicted at this step's end
    ("started", "?"),  # the first step has started (``start_state`` set)
    ("start_p", "f8", 2),  # m, swing sole centre at lift-off
    ("start_v", "f8", 2),  # m/s, its velocity
    ("want", "f8", 2),  # m, DCM offset the planned step is to end with
    ("bias", "f8", 2),  # m, learnt DCM-offset error of the LIPM prediction
    ("v_given", "f8"),  # m/s, the forward speed the gait keeps (speed_memory)
    ("b0", "f8", 2),  # m, balance: dcm, DCM offset the next step is to start with
    ("b_start", "f8", 2),  # m, balance: dcm, this step's planned start offset
    ("t_ref", "f8"),  # s, balance: dcm, when this step's DCM reference starts (its touchdown)
    ("zmp_ref", "f8", 2),  # m, balance: dcm, this tick's desired ZMP (world x, y)
], align=True)


def _number(name: str) -> property:
    """A PLAN field of one float as an attribute of ``StepPlan`` (a Python float)."""
    return property(lambda self: float(self.record[name][0]),
                    lambda self, x: self.record[name].__setitem__(0, x), doc=f"PLAN's {name}")


def _pair(name: str) -> property:
    """A PLAN field of two floats as an attribute of ``StepPlan`` (a copy, np.ndarray (2,); set from any pair)."""
    return property(lambda self: self.record[name][0].copy(),
                    lambda self, x: self.record[name].__setitem__(0, x), doc=f"PLAN's {name}")


class StepPlan:
    """The stepping layer's state (world frame, m, s): the phase, the sides, the counts and the touchdown's memory as
    attributes; the numbers the compiled tick reads and writes in ``record`` (one PLAN record), each also an
    attribute of its name."""

    t0, t_land, t_plan, v_given, t_ref = (_number(n) for n in ("t0", "t_land", "t_plan", "v_given", "t_ref"))
    offset, want, bias, b0, b_start = (_pair(n) for n in ("offset", "want", "bias", "b0", "b_start"))

    def __init__(self, phase: str, stance: str, t0: float):
        self.record = np.zeros(1, dtype=PLAN)
        for name in ("t_land", "landing", "offset", "want", "v_given", "b0", "zmp_ref"):
            self.record[name] = np.nan
        self.phase = phase  # "single" or "double"
        self.stance = stance
        self.t0 = t0
        self.old = ""  # in double support: the sole being released
        self.touchdowns = 0
        self.want_next = np.full(2, np.nan)  # m, the DCM offset the planned step is to end with, latched at touchdown
        self.td_state = None  # (t, CoM x) at the last touchdown
        self.v_step = math.nan  # m/s, the last step's mean forward speed (``Stepper.note_step``)
        self.v_target = math.nan  # m/s, the speed the placement aims at, before the speed loop's correction (``kept_speed``)
        self.v_corr = 0.0  # m/s, the speed loop's correction (``speed_integral``)

    @property
    def landing(self) -> tuple:
        """m, planned landing point (sole centre), a pair of floats."""
        return tuple(self.record["landing"][0].tolist())

    @landing.setter
    def landing(self, p) -> None:
        self.record["landing"][0] = p

    @property
    def coeffs(self) -> list | None:
        """The quintic of the horizontal swing path (``quintic``: 6 rows of x y, lowest order first), None before it is
        planned."""
        return self.record["coeffs"][0].tolist() if self.record["planned"][0] else None

    @coeffs.setter
    def coeffs(self, c) -> None:
        self.record["planned"][0] = c is not None
        if c is not None:
            self.record["coeffs"][0] = c

    @property
    def start_state(self) -> tuple | None:
        """The swing sole centre's position and velocity (x y pairs of floats, m, m/s) at lift-off; None before the first
        step."""
        r = self.record[0]
        return (tuple(r["start_p"].tolist()), tuple(r["start_v"].tolist())) if r["started"] else None

    @start_state.setter
    def start_state(self, state) -> None:
        self.record["started"][0] = state is not None
        if state is not None:
            self.record["start_p"][0], self.record["start_v"][0] = state


def bound_target(target, sole, max_force: float, kp_total: float):
    """The swing target moved towards the sole ``sole`` (m) so that eq. 14's stiffness term is at most ``max_force`` (N)."""
    err = np.asarray(target) - sole
    lim = max_force / kp_total
    n = float(np.linalg.norm(err))
    return np.asarray(target) if n <= lim else sole + err * (lim / n)


@njit
def pd_xy_bound(t0, t1, u0, u1, s0, s1, w0, w1, max_force, kp_total, kd_total):
    """The horizontal target (t0, t1) and its velocity (u0, u1) with both errors from the sole centre (s0, s1) and its
    velocity (w0, w1) scaled so that eq. 14's horizontal force K_P e + K_D e' is at most ``max_force`` (N)
    (``bound_pd_xy``): |f| as np.linalg.norm's sqrt(f_x f_x + f_y f_y)."""
    e0, e1, de0, de1 = t0 - s0, t1 - s1, u0 - w0, u1 - w1
    f0, f1 = kp_total * e0 + kd_total * de0, kp_total * e1 + kd_total * de1
    n = math.sqrt(f0 * f0 + f1 * f1)
    if n > max_force:
        k = max_force / n
        t0, t1, u0, u1 = s0 + k * e0, s1 + k * e1, w0 + k * de0, w1 + k * de1
    return t0, t1, u0, u1


def bound_pd_xy(target, vel, sole, sole_vel, max_force: float, kp_total: float, kd_total: float):
    """The swing target's horizontal position and velocity errors scaled so that eq. 14's horizontal force is at most ``max_force`` (N).

    The force of eq. 14 summed over the sole's points, K_P (r_des - r) + K_D (r_des' - r'), from the
    sole centre's measured position ``sole`` and velocity ``sole_vel`` (m, m/s); both errors are scaled
    by the same factor, so the force keeps its direction. The vertical is left alone.

    ``pd_xy_bound`` on the horizontal (tuples in, tuples out; arrays are taken too): numpy's element-wise operations
    on the 2-vectors in the same order, the same bits (tests/test_stepping.py).
    """
    t0, t1, t2 = (float(x) for x in target)
    u0, u1, u2 = (float(x) for x in vel)
    t0, t1, u0, u1 = pd_xy_bound(t0, t1, u0, u1, float(sole[0]), float(sole[1]), float(sole_vel[0]), float(sole_vel[1]),
                                 float(max_force), float(kp_total), float(kd_total))
    return (t0, t1, t2), (u0, u1, u2)


@njit
def clamp_landing(q0, q1, s0, s1, swing_side, w_lo, w_hi, max_step):
    """The landing point (q0, q1) within the step-width band [w_lo, w_hi] (lateral, from the stance centre (s0, s1),
    on the swing side's sign) and the reach ``max_step`` (m), and its distance from the stance centre before the reach:
    np.clip of the lateral offset, |q - stance| as np.linalg.norm's sqrt(x x + y y) (``Stepper.clamp``)."""
    off = swing_side * (q1 - s1)
    q1 = s1 + swing_side * (w_lo if off < w_lo else w_hi if off > w_hi else off)
    r0, r1 = q0 - s0, q1 - s1
    n = math.sqrt(r0 * r0 + r1 * r1)
    if n > max_step:
        k = max_step / n
        q0, q1 = s0 + r0 * k, s1 + r1 * k
    return q0, q1, n


@njit
def steady_start_xy(speed, s, step_time, width, E):
    """The steady LIPM gait's DCM offset (m, x y) from the stance sole centre at a step's start, its ZMP at the centre
    (``Stepper.steady_start``): speed T / (e^{omega T} - 1) sagittally, -s w / (e^{omega T} + 1) laterally (s = 1 on a
    left stance, -1 on a right one; E = e^{omega T})."""
    return speed * step_time / (E - 1.0), -s * width / (E + 1.0)


# The stepping layer's constants that the compiled tick reads (``Stepper.__init__``): SteppingCfg's, the walking
# scenario's clearance, the DCM law's, eq. 14's summed gains
TICK = np.dtype([(name, "f8") for name in (
    "step_time", "min_step_time", "max_step", "w_lo", "w_hi", "lateral_gain", "speed_gain", "freeze_phase", "lift_time",
    "unfreeze_distance", "replan_horizon", "sink", "swing_mass", "max_swing_force", "zmp_inset", "width", "clearance",
    "omega", "E", "zmp_gain", "kp_total", "kd_total", "touchdown_height", "touchdown_phase", "landing_hold",
    "landing_hold_time", "inner_margin")]
                + [("dcm", "?"), ("quintic", "?"), ("pd_xy", "?"), ("outward_deadbeat", "?")], align=True)


@njit
def place_dcm_kernel(plan, par, xi0, xi1, st0, st1, lo0, lo1, hi0, hi1, t, tau, v_keep, s):
    """``Stepper.place_dcm`` on floats: the landing point, the DCM offset bT at touchdown from the stance centre
    (st0, st1) and the next step's start offset b0 (pairs, m); the plan's ``want`` set to b0 e^{omega T}.

    ``plan`` a one-record PLAN array (its b_start, t_ref, bias), ``par`` a one-record TICK array; (xi0, xi1) the DCM
    now, [lo, hi] the ZMP's box, tau the time to touchdown, v_keep the kept speed (NaN: none), s = 1 on a left stance,
    -1 on a right one. Numpy's element-wise operations on the 2-vectors in the same order, the same bits
    (tests/test_stepping.py).
    """
    pl, cfg = plan[0], par[0]
    E = cfg.E
    xiT = predict_dcm_kernel(xi0, xi1, st0, st1, lo0, lo1, hi0, hi1, t, tau, 20, pl.b_start[0], pl.b_start[1],
                             cfg.zmp_gain, cfg.omega, pl.t_ref)
    bT = (xiT[0] - st0, xiT[1] - st1)
    b00 = bT[0] / E
    if math.isfinite(v_keep) and cfg.speed_gain > 0:
        b00 = b00 + cfg.speed_gain * (steady_start_xy(v_keep, -s, cfg.step_time, cfg.width, E)[0] - b00)
    dev = bT[1] - steady_start_xy(0.0, s, cfg.step_time, cfg.width, E)[1] * E
    # outward_deadbeat (a departure): a deviation towards the swing side (s dev < 0) is removed whole, since the next
    # step, on the stance side, may not cross inside the width band to take the rest
    g = 1.0 if cfg.outward_deadbeat and s * dev < 0.0 else cfg.lateral_gain
    b0 = (b00, steady_start_xy(0.0, -s, cfg.step_time, cfg.width, E)[1] + (1.0 - g) * (dev / E))
    pl.want[0], pl.want[1] = b0[0] * E, b0[1] * E
    bias = pl.bias
    return (xiT[0] - b0[0] + bias[0], xiT[1] - b0[1] + bias[1]), bT, b0


@njit
def dcm_zmp_kernel(plan, par, x0, x1, s0, s1, corners, t, pts, hull, scratch):
    """``Stepper.dcm_zmp`` on floats: the DCM law's ZMP (x, y, m) for the DCM (x0, x1) on the stance centre (s0, s1) at
    t, projected into the hull of ``corners`` (k x 3, world, m) shrunk by ``zmp_inset``.

    Per axis ``law_zmp_axis`` of ``xi_ref_axis`` with e^{omega (t - t_ref)} (C's exp, numpy's exp loop under the kernel
    pin of repro/__init__.py), then ``hull_into``, ``shrink_into`` and ``project`` on the buffers ``pts`` (k x 2, the
    corners' x y), ``hull`` (2 k x 2) and ``scratch`` (k x 2): the calls of ``convex_hull``, ``shrink_polygon`` and
    ``project_to_polygon``, the same bits.
    """
    pl, cfg = plan[0], par[0]
    g, e = cfg.zmp_gain, math.exp(cfg.omega * (t - pl.t_ref))
    z0 = law_zmp_axis(x0, xi_ref_axis(s0, pl.b_start[0], e), s0, g)
    z1 = law_zmp_axis(x1, xi_ref_axis(s1, pl.b_start[1], e), s1, g)
    n = corners.shape[0]
    for j in range(n):
        pts[j, 0], pts[j, 1] = corners[j, 0], corners[j, 1]
    k = hull_into(pts, n, scratch, hull)
    if cfg.zmp_inset > 0:
        shrink_into(hull, k, cfg.zmp_inset)
    return project(z0, z1, hull, k)


@njit
def linspace_at(start, stop, i, num):
    """The i-th of np.linspace(start, stop, num): i (stop - start) / (num - 1) + start, stop itself last (numpy's
    arithmetic: the step, or for a zero step i / (num - 1) times the difference)."""
    if i == num - 1:
        return stop
    delta = stop - start
    step = delta / (num - 1)
    if step == 0:
        return (i / (num - 1)) * delta + start
    return i * step + start


@njit
def quintic_into(c, p0, p1, v0, v1, a0, a1, q0, q1, T):
    """``quintic`` of 2 axes into c (6 x 2): from (p, v, a) to (q, 0, 0) in T s, the powers glibc's pow (``_pow``, as
    Python's ``**``)."""
    c345 = quintic_c345((p0, p1), (v0, v1), (a0, a1), (q0, q1), T, _pow(T, 2.0), _pow(T, 3.0), _pow(T, 4.0),
                        _pow(T, 5.0))
    c[0, 0], c[0, 1], c[1, 0], c[1, 1], c[2, 0], c[2, 1] = p0, p1, v0, v1, 0.5 * a0, 0.5 * a1
    for r in range(3):
        c[3 + r, 0], c[3 + r, 1] = c345[r, 0], c345[r, 1]


@njit
def quintic_at(c, i, t):
    """``quintic_eval`` of axis i of c (6 x 2) at t: position, velocity, acceleration (the powers glibc's pow)."""
    return quintic_eval_axis(c[0, i], c[1, i], c[2, i], c[3, i], c[4, i], c[5, i], _pow(t, 0.0), _pow(t, 1.0),
                             _pow(t, 2.0), _pow(t, 3.0), _pow(t, 4.0), _pow(t, 5.0))


@njit
def unfrozen(f0, f1, q0, q1, distance):
    """True when the placement's landing point this tick (q0, q1) lies farther than ``distance`` (m, > 0; 0: never)
    from the frozen one (f0, f1): a push late in the step has moved the DCM, and a landing point frozen before it can
    end out of the swing leg's reach from the CoM the push drives away, so the step is re-planned (departure:
    ``unfreeze_distance``)."""
    if distance <= 0.0:
        return False
    d0, d1 = q0 - f0, q1 - f1
    return math.sqrt(d0 * d0 + d1 * d1) > distance


@njit
def single_support_tick(plan, par, t, c0, c1, v0, v1, v_keep, side, stance, swing, placed, pts, hull, scratch, out):
    """A single-support tick of the stepping layer (``Stepper.update_single``), compiled: the plan updated in place,
    the swing target and its velocity (m, m/s, world) into out[0:3], out[3:6].

    ``plan`` a one-record PLAN array, ``par`` a one-record TICK array; (c0, c1) and (v0, v1) the CoM's horizontal
    position and velocity, v_keep the kept speed (NaN: none), ``side`` the swing side (1 left, -1 right), ``stance``
    the stance sole's centre and corners (5 x 3, world, ``sole_points_into``), ``swing`` the swing sole centre's
    horizontal position and velocity (x, y, x', y'; read when ``pd_xy``), ``placed`` the printed balancing's landing point, landing time and
    offset (p0, p1, t_land, b0, b1: that placement stays in Python, ``Stepper.place``); ``pts``, ``hull``, ``scratch``
    ``dcm_zmp_kernel``'s buffers. Returns 1 when the swing path is the quintic (out set), 0 for ``path: linear``
    (the plan updated, the path left to Python).

    In order: the stance sole's box (Python's min and max over the corners), the timing and placement (the DCM's, on
    the nominal time to landing, then on the np.linspace of earlier ones while the landing point is beyond the reach),
    a step only ever ending sooner, the width band and reach (``clamp_landing``), the freeze late in the step (unless
    this tick's landing point has moved beyond ``unfreeze_distance`` from it, ``unfrozen``), the DCM law's ZMP
    (``dcm_zmp_kernel``), the swing path (the quintic re-planned from its own state, ``quintic_into``, ``quintic_at``),
    the lift (``lift_height``), the swing mass's feed-forward, and the PD bound (``pd_xy_bound``): the operations of
    the Python tick in the same order, the same bits (every walking trace byte-identical).
    """
    pl, cfg = plan[0], par[0]
    lo0, lo1 = stance[1, 0], stance[1, 1]
    hi0, hi1 = lo0, lo1
    for j in range(2, stance.shape[0]):
        x, y = stance[j, 0], stance[j, 1]
        if x < lo0:
            lo0 = x
        if y < lo1:
            lo1 = y
        if x > hi0:
            hi0 = x
        if y > hi1:
            hi1 = y
    st0, st1 = 0.5 * (lo0 + hi0), 0.5 * (lo1 + hi1)
    # timing: the nominal landing time, or sooner when the step would exceed the reach
    t_min = pl.t0 + cfg.min_step_time
    tau_nom = py_max(pl.t0 + cfg.step_time - t, 0.0)
    xi0, xi1 = c0 + v0 / cfg.omega, c1 + v1 / cfg.omega
    inset = cfg.zmp_inset
    lz0, lz1, hz0, hz1 = lo0 + inset, lo1 + inset, hi0 - inset, hi1 - inset  # balance: dcm, the ZMP's box
    t_land = pl.t0 + cfg.step_time
    if cfg.dcm:
        p, b, b0 = place_dcm_kernel(plan, par, xi0, xi1, st0, st1, lz0, lz1, hz0, hz1, t, tau_nom, v_keep, -side)
        dx, dy = p[0] - st0, p[1] - st1
        if (math.sqrt(dx * dx + dy * dy) > cfg.max_step or inner(side, dy, cfg.w_lo, cfg.inner_margin)) \
                and t_land > t_min:
            end = py_max(t_min - t, 0.0)
            for i in range(1, 6):
                tau = linspace_at(tau_nom, end, i, 6)
                p, b, b0 = place_dcm_kernel(plan, par, xi0, xi1, st0, st1, lz0, lz1, hz0, hz1, t, tau, v_keep, -side)
                t_land = t + tau
                dx, dy = p[0] - st0, p[1] - st1
                if math.sqrt(dx * dx + dy * dy) <= cfg.max_step and not inner(side, dy, cfg.w_lo, cfg.inner_margin):
                    break
    else:
        p, b, b0, t_land = (placed[0], placed[1]), (placed[3], placed[4]), (math.nan, math.nan), placed[2]
    if math.isfinite(pl.t_land):
        t_land = py_min(t_land, pl.t_land)  # a step only ever ends sooner
    t_land = py_max(t_land, t_min)
    q0, q1, _ = clamp_landing(p[0], p[1], st0, st1, side, cfg.w_lo, cfg.w_hi, cfg.max_step)
    phase = (t - pl.t0) / py_max(pl.t_land - pl.t0, 1e-3)
    if phase >= cfg.freeze_phase and math.isfinite(pl.landing[0]) and math.isfinite(pl.landing[1]) \
            and not unfrozen(pl.landing[0], pl.landing[1], q0, q1, cfg.unfreeze_distance):
        q0, q1, t_land = pl.landing[0], pl.landing[1], pl.t_land  # late in the step the landing point and time stay put
        b0 = (pl.b0[0], pl.b0[1])
    pl.landing[0], pl.landing[1], pl.t_land = q0, q1, t_land
    pl.offset[0], pl.offset[1] = b
    if cfg.dcm:
        pl.b0[0], pl.b0[1] = b0
        pl.zmp_ref[0], pl.zmp_ref[1] = dcm_zmp_kernel(plan, par, xi0, xi1, st0, st1, stance[1:], t, pts, hull, scratch)
    if not cfg.quintic:
        return 0
    # the swing path: quintic from the current planned state (at lift-off: the measured one)
    if pl.planned:
        dt = t - pl.t_plan
        x0, dx0, ddx0 = quintic_at(pl.coeffs, 0, dt)
        x1, dx1, ddx1 = quintic_at(pl.coeffs, 1, dt)
    else:
        x0, x1, dx0, dx1, ddx0, ddx1 = pl.start_p[0], pl.start_p[1], pl.start_v[0], pl.start_v[1], 0.0, 0.0
    tau = t_land - t
    if t - pl.t0 < cfg.lift_time:  # lift first: the sole stays where it left the ground
        x0, x1, dx0, dx1, ddx0, ddx1 = pl.start_p[0], pl.start_p[1], 0.0, 0.0, 0.0, 0.0
    elif tau > cfg.replan_horizon:
        quintic_into(pl.coeffs, x0, x1, dx0, dx1, ddx0, ddx1, q0, q1, tau)
        pl.planned, pl.t_plan = True, t
    else:  # the last moments: hold the landing point
        x0, x1, dx0, dx1, ddx0, ddx1 = q0, q1, 0.0, 0.0, 0.0, 0.0
        quintic_into(pl.coeffs, q0, q1, 0.0, 0.0, 0.0, 0.0, q0, q1, 1.0)
        pl.planned, pl.t_plan = True, t
    T = py_max(t_land - pl.t0, 1e-3)
    s = (t - pl.t0) / T
    if held_up(cfg.landing_hold, cfg.landing_hold_time, s, t - t_land, x0 - swing[0], x1 - swing[1]):
        s = 0.55  # the sole held at its clearance while it lags its path (``landing_hold``)
    z, dz, ddz = lift_height(s, cfg.clearance, cfg.sink, 0.35, 0.55)
    # feed-forward m a of the planned path, as a shift of eq. 14's target (the PD force then
    # gains exactly m a: -K_P (r - r_des - m a / K_P) = -K_P (r - r_des) + m a)
    m, kp = cfg.swing_mass, cfg.kp_total
    tg0, tg1, tg2 = x0 + m * ddx0 / kp, x1 + m * ddx1 / kp, z + m * (ddz / (T * T)) / kp
    vl0, vl1, vl2 = dx0, dx1, dz / T
    if cfg.max_swing_force > 0 and cfg.pd_xy:
        tg0, tg1, vl0, vl1 = pd_xy_bound(tg0, tg1, vl0, vl1, swing[0], swing[1], swing[2], swing[3],
                                         cfg.max_swing_force, cfg.kp_total, cfg.kd_total)
    out[0], out[1], out[2], out[3], out[4], out[5] = tg0, tg1, tg2, vl0, vl1, vl2
    return 1


@njit
def inner(side, dy, w_lo, margin):
    """``inner_margin`` (a departure; negative: off): whether the placement's landing point, dy (m) to the side of the
    stance sole centre, lies more than ``margin`` inside the step-width band's lower bound w_lo on the swing side
    (``side``: 1 left, -1 right): the DCM asks the swing sole to cross towards or past the stance sole, which the band
    does not allow. Such a step then ends as soon as the DCM allows it not to cross, at min_step_time at the latest, so
    that the other sole steps out sooner (a push towards the stance side: docs/walking.md, "A quick inner step")."""
    return margin >= 0.0 and side * dy < w_lo - margin


@njit
def held_up(hold, hold_time, s, late, e0, e1):
    """``landing_hold`` (a departure; 0: off): whether the swing sole stays at its clearance instead of descending at
    phase s (past 0.55, where ``lift_height`` lowers it): while its centre lags its path's point of this tick by more
    than ``hold`` (m; (e0, e1) = path - sole, horizontal; NaN: not read, no hold), at most ``hold_time`` s past the
    planned landing (``late``, s). A swing that its force bound holds back after a push then lands near the planned
    point a little later instead of touching down short of it (docs/walking.md, "Holding the lagging swing sole up")."""
    return hold > 0.0 and s > 0.55 and late <= hold_time and math.sqrt(e0 * e0 + e1 * e1) > hold


@njit
def touchdown(plan, par, t, sole, sensed):
    """The swing sole's touchdown: in contact (``sensed``) or its lowest corner (Python's min over ``sole``'s corners,
    the world points of ``sole_points_into``, the centre first) below ``touchdown_height``, at least min_step_time into
    the step and at ``touchdown_phase`` of the planned one (a scuff before does not count); ``plan`` a one-record PLAN
    array, ``par`` a one-record TICK array."""
    pl, cfg = plan[0], par[0]
    low = sole[1, 2]
    for j in range(2, sole.shape[0]):
        if sole[j, 2] < low:
            low = sole[j, 2]
    down = sensed or low < cfg.touchdown_height
    t0, t_land = pl.t0, pl.t_land
    phase = (t - t0) / py_max(t_land - t0, 1e-3) if math.isfinite(t_land) else 0.0
    return down and t - t0 >= cfg.min_step_time and phase >= cfg.touchdown_phase


@njit
def stepping_tick(plan, par, t, com, com_vel, T_left, T_right, local, world, centres, twist, v_keep, sensed, left_stance,
                  fast, placed, pts, hull, scratch, out):
    """A control tick of the stepping layer as far as compiled code takes it (``Stepper.update``): the soles' points
    (``sole_points_into`` on each sole's transform T_left, T_right; ``local``, ``world`` 2 x k x 3, left first,
    ``centres`` 2 x 3), then, when ``fast`` (single support, balance: dcm, the quintic path) and the swing sole has
    not touched down, ``single_support_tick``. Returns 1 when the tick is done (the swing target and its velocity in
    out), 2 when Python is to go on (the first step, double support, a touchdown, or not ``fast``).

    ``com``, ``com_vel`` the CoM and its velocity (3,), ``twist`` the swing sole body's spatial velocity (6,:
    angular, linear; read when ``pd_xy``), ``sensed`` the swing sole's contact, ``left_stance`` the stance side.
    Touchdown: ``touchdown``, which ``Stepper.update`` calls too when Python goes on. The swing sole centre's velocity is
    ``body_point_velocity``'s v_o + w x (p - o), as ``Robot.velocities_at``'s.
    """
    pl, cfg = plan[0], par[0]
    sole_points_into(T_left, local[0], world[0], centres[0])
    sole_points_into(T_right, local[1], world[1], centres[1])
    if not (fast and pl.started):
        return 2
    st, sw = (0, 1) if left_stance else (1, 0)
    if touchdown(plan, par, t, world[sw], sensed):
        return 2
    swing = np.empty(4)
    if cfg.max_swing_force > 0 and cfg.pd_xy:
        p = world[sw, 0]
        u = body_point_velocity(T_right if left_stance else T_left, twist, p)
        swing[0], swing[1], swing[2], swing[3] = p[0], p[1], u[0], u[1]
    single_support_tick(plan, par, t, com[0], com[1], com_vel[0], com_vel[1], v_keep, -1.0 if left_stance else 1.0,
                        world[st], swing, placed, pts, hull, scratch, out)
    return 1


class TrunkCom:
    """``com_estimate: trunk`` (a departure): the CoM state the layer reads, with the legs' motion within a step left out.

    The trunk is every body outside the legs (a leg: a sole's body and its ancestors below the root; on model I the
    pelvis, the torso links and the HAT, 46.6 of 75 kg). The estimate is the trunk's CoM plus the CoM's offset from it
    (position and velocity, horizontal) low-passed with time constant ``tau``: the offset's mean stays, its
    step-frequency part (the swing leg running ahead of the body at up to 2-8 m/s while the stance leg lags) goes. Why:
    the DCM law and the placement treat the CoM as the LIPM's point mass, so the CoM's surge while the swing leg
    accelerates reads as a DCM error, which the law answers by moving the ZMP forward (toward the toe) and back, while
    eq. 15 has the ground supply the swing's force anyway. The height and its rate stay the CoM's."""

    def __init__(self, robot, tau: float):
        leg = set()
        for foot in robot.feet.values():
            b = foot.body
            while b.getParentBodyNode() is not None:
                leg.add(b.getName())
                b = b.getParentBodyNode()
        self.bodies = [b for b in robot.skel.getBodyNodes() if b.getName() not in leg]
        self.masses = [float(b.getMass()) for b in self.bodies]
        self.mass = sum(self.masses)
        self.tau = float(tau)
        self.offset = None  # m, m/s: the low-passed (x, y, x', y') of the CoM less the trunk's CoM
        self.t = None

    def trunk(self) -> tuple[np.ndarray, np.ndarray]:
        """The trunk's CoM and its velocity (3 each, world; m, m/s)."""
        c, v = np.zeros(3), np.zeros(3)
        for m, b in zip(self.masses, self.bodies):
            c += m * np.asarray(b.getCOM())
            v += m * np.asarray(b.getCOMLinearVelocity())
        return c / self.mass, v / self.mass

    def update(self, t: float, com, com_vel) -> tuple[np.ndarray, np.ndarray]:
        """The estimate at t (s) from this tick's CoM and its velocity: (position, velocity), 3 each."""
        ct, vt = self.trunk()
        o = np.array([com[0] - ct[0], com[1] - ct[1], com_vel[0] - vt[0], com_vel[1] - vt[1]])
        if self.offset is None:
            self.offset = o
        else:
            self.offset += (o - self.offset) * min(1.0, (t - self.t) / self.tau)
        self.t = t
        # the legs' part of the CoM's motion within the step, the CoM less the trunk's CoM and the low-passed offset
        legs = o - self.offset
        c, v = np.array(com, dtype=float), np.array(com_vel, dtype=float)
        c[:2], v[:2] = c[:2] - legs[:2], v[:2] - legs[2:]
        return c, v


def other(side: str) -> str:
    return "right" if side == "left" else "left"


class Stepper:
    """The stepping layer (module docstring); ``cfg`` is a ``SteppingCfg``, ``sc`` the walking scenario config."""

    def __init__(self, cfg, sc, contact_cfg, kp_swing: float, n_points: int, kd_swing: float = 0.0):
        self.cfg, self.sc = cfg, sc
        self.omega = float(np.sqrt(G / sc.com_height))
        self.k_contact, self.c_contact = float(contact_cfg.stiffness), float(contact_cfg.damping)
        self.kp_total = kp_swing * n_points  # N/m: eq. 14's stiffness summed over the swing sole's points
        self.kd_total = kd_swing * n_points  # N s/m: its damping, the same
        self.plan = StepPlan("single", sc.first_stance, 0.0)
        self.load = {"left": 0.0, "right": 0.0}  # N, the soles' vertical loads at the last double-support tick
        self.half_width = 0.05  # m, half the sole width, set from the sole on the first tick
        self.half_length = 0.075  # m, half the sole length, the same
        self.zmp_ref = np.full(2, np.nan)  # m, balance: dcm, this tick's desired ZMP (world x, y)
        self._E = float(np.exp(self.omega * cfg.step_time))  # e^{omega T} of the nominal step
        self.com = np.full(3, np.nan)  # m, the CoM of this tick (``update``)
        self.transforms: dict = {}  # per side, the sole body's world transform (4 x 4) of this tick
        self._world: dict = {}  # per side, this tick's sole centre and corners (5 x 3, world, m: sole_points_into)
        self.centres: dict = {}  # per side, this tick's sole centre as Robot.points_world's one-point product (3,)
        self.rows: dict = {}  # per side, the same as lists of [x, y, z] (on the ticks Python goes on: ``update``)
        self._local = None  # the soles' points in their body frames (``_stack_points``)
        self._fast = cfg.balance == "dcm" and cfg.path == "quintic"  # single support compiled whole (``stepping_tick``)
        self._pd_xy = bool(cfg.max_swing_force) and cfg.swing_bound == "pd_xy"
        self._no_twist = np.zeros(6)
        self.par = np.zeros(1, dtype=TICK)  # the compiled tick's constants
        par = self.par[0]
        for name in ("step_time", "min_step_time", "max_step", "lateral_gain", "speed_gain", "freeze_phase", "lift_time",
                     "unfreeze_distance", "replan_horizon", "sink", "swing_mass", "zmp_inset", "width"):
            par[name] = getattr(cfg, name)
        par["w_lo"], par["w_hi"] = cfg.step_width
        par["max_swing_force"] = cfg.max_swing_force or 0.0  # 0: unbounded
        par["clearance"], par["omega"], par["E"], par["zmp_gain"] = sc.clearance, self.omega, self._E, self.zmp_gain()
        par["kp_total"], par["kd_total"] = self.kp_total, self.kd_total
        par["dcm"], par["quintic"], par["pd_xy"] = cfg.balance == "dcm", cfg.path == "quintic", cfg.swing_bound == "pd_xy"
        par["outward_deadbeat"] = cfg.outward_deadbeat
        par["touchdown_height"], par["touchdown_phase"] = cfg.touchdown_height, cfg.touchdown_phase
        par["landing_hold"], par["landing_hold_time"] = cfg.landing_hold, cfg.landing_hold_time
        par["inner_margin"] = -1.0 if cfg.inner_margin is None else cfg.inner_margin  # negative: off
        self._placed = np.full(5, np.nan)  # the printed balancing's landing point, time and offset (``_place_printed``)
        self._swing = np.full(4, np.nan)  # the swing sole centre's x, y and their velocities (``pd_xy``)
        self._out = np.zeros(6)  # the compiled tick's swing target and its velocity
        self._zmp_view = self.plan.record["zmp_ref"][0]  # the plan's desired ZMP (a view)
        self._buffers: dict = {}  # dcm_zmp_kernel's, per corner count
        self.trunk = None  # com_estimate: trunk, the estimate (``TrunkCom``, made on the first tick)

    # --- measurements -------------------------------------------------------------------------------
    def _stack_points(self, feet) -> None:
        """The soles' centre and corners (body frame), left then right, stacked once (``local``, 2 x 5 x 3), and this
        tick's world points' buffers (``_world``, ``centres``: views of them, kept for the run)."""
        self._local = np.ascontiguousarray([np.vstack([feet[s].centre_local[None], feet[s].corners_local])
                                            for s in ("left", "right")], dtype=float)
        self._world_pts, self._centre_pts = np.zeros(self._local.shape), np.zeros((2, 3))
        for i, side in enumerate(("left", "right")):
            self._world[side], self.centres[side] = self._world_pts[i], self._centre_pts[i]

    def sole_velocities(self, robot, side: str, k: int = 5) -> list:
        """World velocities (lists of 3 floats, m/s) of the first k of a sole's centre and corners at this tick
        (``Robot.velocities_at`` on the points and transform ``update`` read)."""
        return robot.velocities_at(robot.feet[side].body, self._world[side][:k], self.transforms[side])

    def vertical_load(self, corners, corner_vel) -> float:
        """Measured vertical ground force on a sole (N): the corner springs' k d - c d' over penetrating corners.

        ``corners`` and ``corner_vel`` rows of (x, y, z) (m, m/s). On Python floats: numpy's np.where, np.clip
        (a NaN stays NaN) and its sum of the four, which adds them in order (no pairwise sum below 8 terms),
        the same bits (tests/test_stepping.py).
        """
        k, c = self.k_contact, self.c_contact
        total = 0.0
        for p, v in zip(corners, corner_vel):
            d = -float(p[2])
            f = k * d - c * float(v[2]) if d > 0 else 0.0
            total += 0.0 if f < 0.0 else f
        return total

    # --- placement ----------------------------------------------------------------------------------
    def nominal_lateral(self, stance: str) -> float:
        """Steady alternating DCM offset from the stance sole centre at step end (m, y), of the truncated LIPM.

        The steady lateral gait of sole spacing w: stance centre at +w/2, the CoM crosses the
        midline at touchdown with lateral speed u towards the stance sole and comes back to it
        with -u after step_time; u by bisection. The offset at the end is -u / omega - w / 2
        (left stance; mirrored for the right).
        """
        if not hasattr(self, "_b_lat"):
            w, T, half = self.cfg.width, self.cfg.step_time, self.half_width
            lo, hi = 0.0, 3.0
            for _ in range(40):
                u = 0.5 * (lo + hi)
                y, _ = predict(0.0, u, w / 2 - half, w / 2 + half, self.omega, T, n=200)
                lo, hi = (u, hi) if y < 0 else (lo, u)  # back over the midline too soon: u too small
            self._b_lat = -0.5 * (lo + hi) / self.omega - w / 2
        s = 1.0 if stance == "left" else -1.0
        return s * self._b_lat

    def steady_offset(self, speed: float) -> float:
        """DCM offset from the sole centre at step end (m, x) of the steady truncated-LIPM gait at ``speed`` (m/s).

        The steady step: the CoM passes the sole centre at mid-step, symmetric in time; found by
        bisection on the touchdown distance behind the centre so that the step's mean speed is ``speed``.
        """
        T, hx = self.cfg.step_time, self.half_length
        key = round(float(speed), 4)
        cache = self.__dict__.setdefault("_steady", {})
        if key not in cache:
            sgn, sp = (1.0 if speed >= 0 else -1.0), abs(speed)
            # the steady step: CoM d behind the centre at touchdown with speed u, d ahead at the end with u
            lo, hi = 0.0, 3.0
            for _ in range(40):  # u such that the mean speed 2 d / T = sp for the symmetric orbit through d
                u = 0.5 * (lo + hi)
                d = 0.5 * sp * T
                cT, vT = predict(np.array([-d]), np.array([u]), -hx, hx, self.omega, T, n=200)
                lo, hi = (u, hi) if cT[0] < d else (lo, u)
            u = 0.5 * (lo + hi)
            cache[key] = sgn * (0.5 * sp * T + u / self.omega)
        return cache[key]

    def end_offset_of(self, c, v, foot_xy, half):
        """DCM offset from the sole centre after a nominal step on a sole at foot_xy (per axis, arrays broadcast)."""
        cT, vT = predict(c, v, foot_xy - half, foot_xy + half, self.omega, self.cfg.step_time)
        return cT + vT / self.omega - foot_xy

    def place(self, c, v, stance_xy, half, tau: float, speed_ref):
        """Landing point (2,) for a touchdown tau s from now, the step length from the stance centre and the offset."""
        cT, vT = predict(c, v, stance_xy - half, stance_xy + half, self.omega, tau)
        xiT = cT + vT / self.omega
        b = xiT - stance_xy  # DCM offset from the stance centre at touchdown
        cfg = self.cfg
        stance = self.plan.stance
        want = np.empty(2)
        want[0] = b[0]
        v_keep = self.kept_speed(speed_ref)
        if v_keep is not None and np.isfinite(v_keep) and cfg.speed_gain > 0:
            b_ref = self.steady_offset(v_keep)
            want[0] = b[0] + cfg.speed_gain * (b_ref - b[0])
        dev = b[1] - self.nominal_lateral(stance)
        want[1] = self.nominal_lateral(other(stance)) + (1 - cfg.lateral_gain) * dev
        self.plan.want = want.copy()
        want = want - self.plan.bias  # the step ends with want + bias, so aim at want - bias
        # the landing point whose next nominal step ends with offset ``want``: the end offset is
        # monotone (decreasing) in the foot position; evaluated on a grid per axis in one pass of
        # the truncated LIPM, then interpolated linearly
        grid = xiT[:, None] + GRID[None, :]
        off = self.end_offset_of(cT[:, None], vT[:, None], grid, half[:, None])
        p = np.array([np.interp(-want[k], -off[k], grid[k]) for k in range(2)])
        return p, b

    def learn(self, b_now) -> None:
        """At a touchdown: the learnt bias moves by bias_gain x (the DCM offset the step ends with - the planned one).

        ``b_now`` (m, 2) the DCM offset from the stance sole centre now. One step's error counts at
        most max_bias_step (a push is not a model error), the bias at most max_bias. Then the
        offset planned for the step now starting is latched for the next touchdown.
        """
        cfg, pl = self.cfg, self.plan
        if cfg.bias_gain > 0 and np.all(np.isfinite(pl.want_next)):
            err = np.clip(np.asarray(b_now) - pl.want_next, -cfg.max_bias_step, cfg.max_bias_step)
            pl.bias = np.clip(pl.bias + cfg.bias_gain * err, -cfg.max_bias, cfg.max_bias)
        pl.want_next = pl.want.copy()

    # --- balance: dcm (the ZMP held inside the sole by a DCM tracking law) ------------------------------
    def steady_start(self, speed: float, stance: str) -> np.ndarray:
        """DCM offset (m, x y) from the stance sole centre at the start of a step of the steady LIPM gait, ZMP at the centre.

        Sagittally, steps of L = speed x step_time: b0 (e^{omega T} - 1) = L. Laterally, soles
        ``width`` apart alternating: b0 (e^{omega T} + 1) = -w (towards the other sole).
        """
        s = 1.0 if stance == "left" else -1.0
        return steady_start_xy(float(speed), s, float(self.cfg.step_time), float(self.cfg.width), self._E)

    def ref_growth(self, t):
        """e^{omega (t - t_ref)}: the growth of the step's reference DCM offset since its touchdown (a float; an array
        for an array of t, element by element: numpy's exp loop gives each the scalar's bits, tests/test_stepping.py)."""
        g = np.exp(self.omega * (t - self.plan.t_ref))
        return float(g) if np.ndim(g) == 0 else g

    _ref = staticmethod(xi_ref_axis)
    _zmp = staticmethod(law_zmp_axis)

    def xi_ref(self, stance_xy, t: float):
        """The step's reference DCM (m, 2) at t: xi_ref = p + b_start e^{omega (t - t_ref)}, the LIPM with its ZMP at the sole centre p
        from the offset b_start planned for this step (latched at its touchdown). Per axis ``_ref``, which the tick uses."""
        (p0, p1), (b0, b1), e = (np.asarray(stance_xy, dtype=float).tolist(), np.asarray(self.plan.b_start, dtype=float).tolist(),
                                 self.ref_growth(t))
        return np.array([self._ref(p0, b0, e), self._ref(p1, b1, e)])

    def zmp_gain(self) -> float:
        """1 + k / omega, the DCM tracking law's gain on the DCM error (``zmp_law``)."""
        return (1.0 + self.cfg.dcm_gain / self.omega)

    def zmp_law(self, xi, xi_ref, stance_xy):
        """The DCM tracking law's ZMP before clipping: p + (1 + k / omega) (xi - xi_ref); with xi' = omega (xi - ZMP)
        the error decays at rate k while the ZMP stays inside the sole. Per axis ``_zmp``, which the tick uses."""
        g = self.zmp_gain()
        (x0, x1), (r0, r1), (p0, p1) = (np.asarray(a, dtype=float).tolist() for a in (xi, xi_ref, stance_xy))
        return np.array([self._zmp(x0, r0, p0, g), self._zmp(x1, r1, p1, g)])

    def predict_dcm(self, xi, stance_xy, lo, hi, t: float, tau: float, n: int = 20):
        """The DCM (m, 2) tau s from t under the tracking law with its ZMP clipped to [lo, hi] per axis (Euler, n steps).

        Each Euler step is ``xi_ref``, ``zmp_law``, the clip and xi + h omega (xi - z), written on Python floats:
        numpy's element-wise operations on these 2-vectors in the same order, so the same bits
        (tests/test_stepping.py), at a tenth of the cost (it runs every tick).
        """
        lo, hi = (np.broadcast_to(np.asarray(x, dtype=float), (2,)).tolist() for x in (lo, hi))
        return np.array(self._predict_dcm(*np.asarray(xi, dtype=float).tolist(), *np.asarray(stance_xy, dtype=float).tolist(),
                                          *lo, *hi, t, tau, n))

    def _predict_dcm(self, x0, x1, s0, s1, lo0, lo1, hi0, hi1, t, tau, n: int = 20) -> tuple[float, float]:
        """``predict_dcm`` on floats: (x, y) of the DCM from (x0, x1), the stance centre (s0, s1), the clip box
        (``predict_dcm_kernel`` with this step's b_start and t_ref)."""
        b0, b1 = np.asarray(self.plan.b_start, dtype=float).tolist()
        return predict_dcm_kernel(float(x0), float(x1), float(s0), float(s1), float(lo0), float(lo1), float(hi0),
                                  float(hi1), float(t), float(tau), int(n), b0, b1, self.zmp_gain(), self.omega,
                                  float(self.plan.t_ref))

    def place_dcm(self, xi, stance_xy, lo, hi, t: float, tau: float, speed_ref):
        """Landing point (2,), the DCM offset at touchdown from the stance centre, and the next step's start offset (balance: dcm).

        The DCM at touchdown is predicted under the tracking law (``predict_dcm``, the ZMP clipped to the
        sole). The new sole goes where the next step starts with offset b0: sagittally the neutral rule
        (the next nominal step ends with the offset this one ends with: b0 = b_T e^{-omega T}), pulled
        by ``speed_gain`` towards the steady gait at the kept speed; laterally the steady alternating
        offset plus (1 - ``lateral_gain``) of this step's deviation from it. ``_place_dcm`` on floats.
        """
        lo, hi = (np.broadcast_to(np.asarray(x, dtype=float), (2,)).tolist() for x in (lo, hi))
        p, bT, b0 = self._place_dcm(np.asarray(xi, dtype=float).tolist(), np.asarray(stance_xy, dtype=float).tolist(),
                                    lo, hi, t, tau, speed_ref)
        return np.array(p), np.array(bT), np.array(b0)

    def _place_dcm(self, xi, st, lo, hi, t: float, tau: float, speed_ref):
        """``place_dcm`` on Python floats (pairs in, pairs out): ``place_dcm_kernel`` on this plan."""
        v_keep = self.kept_speed(speed_ref)
        return place_dcm_kernel(self.plan.record, self.par, float(xi[0]), float(xi[1]), float(st[0]), float(st[1]),
                                float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]), float(t), float(tau),
                                np.nan if v_keep is None else float(v_keep), 1.0 if self.plan.stance == "left" else -1.0)

    def kept_speed(self, speed_ref):
        """The forward speed (m/s) the placement keeps: the speed reference, else the speed memory's (None: neither).

        With ``speed_rate`` (departure) it is held within speed_rate x step_time of the last step's mean forward speed
        (``note_step``), so that after a push the placement asks the gait to re-accelerate at most that fast instead of
        reaching the reference's steady offset in one step. With ``max_kept_speed`` (departure) the speed memory's
        speed is held within +-max_kept_speed: after a push the placement asks for a speed the gait walks, not the
        push's. With ``speed_integral`` (departure) the speed loop's
        correction (``note_step``) is added to that target (``plan.v_target``).
        """
        pl, cfg = self.plan, self.cfg
        v = speed_ref if speed_ref is not None else (pl.v_given if cfg.speed_memory > 0 else None)
        if speed_ref is None and v is not None and cfg.max_kept_speed is not None:
            v = min(max(v, -cfg.max_kept_speed), cfg.max_kept_speed)
        if v is not None and cfg.speed_rate is not None and math.isfinite(pl.v_step):
            dv = cfg.speed_rate * cfg.step_time
            v = min(max(v, pl.v_step - dv), pl.v_step + dv)
        pl.v_target = math.nan if v is None else v
        if v is not None and cfg.speed_integral > 0:
            v = v + pl.v_corr
        return v

    def note_step(self, t: float, com_x: float) -> None:
        """At a touchdown (t s, CoM x m): the step's mean forward speed ``v_step`` (m/s, the CoM's advance since the last
        touchdown over its time), the speed loop's correction (``v_corr`` += speed_integral x (v_target - v_step), the
        error bounded by max_speed_error, the correction by max_speed_correction), the speed memory's update towards
        it, and this touchdown's state."""
        pl = self.plan
        if pl.td_state is not None and t > pl.td_state[0]:
            pl.v_step = (com_x - pl.td_state[1]) / (t - pl.td_state[0])
            cfg = self.cfg
            if cfg.speed_integral > 0 and math.isfinite(pl.v_target):
                e = min(max(pl.v_target - pl.v_step, -cfg.max_speed_error), cfg.max_speed_error)
                u = pl.v_corr + cfg.speed_integral * e
                pl.v_corr = min(max(u, -cfg.max_speed_correction), cfg.max_speed_correction)
            if cfg.speed_memory > 0:
                pl.v_given += cfg.speed_memory * (pl.v_step - pl.v_given)
        pl.td_state = (t, com_x)

    def learn_start(self, b_td) -> None:
        """balance: dcm, at a touchdown: the learnt bias moves by bias_gain x (the DCM offset from the new sole - the planned b0).

        One step's error counts at most max_bias_step, the bias at most max_bias (m, per axis); the
        placement then puts the sole the bias further along (``place_dcm``), so a systematic landing
        error (the DCM growing slower than the LIPM's, an early touchdown) is learnt away.
        """
        cfg, pl = self.cfg, self.plan
        if cfg.bias_gain > 0:
            err = np.clip(np.asarray(b_td) - pl.b0, -cfg.max_bias_step, cfg.max_bias_step)
            pl.bias = np.clip(cfg.bias_gain * err + pl.bias, -cfg.max_bias, cfg.max_bias)

    def dcm_zmp(self, xi, stance_xy, corners, t: float):
        """The desired ZMP (m, 2) of the DCM tracking law at t, within the stance sole shrunk by ``zmp_inset``.

        ``zmp_law`` of ``xi_ref`` per axis (``_zmp``, ``_ref``), as in ``_predict_dcm``.
        """
        return self._dcm_zmp(np.asarray(xi, dtype=float).tolist(), np.asarray(stance_xy, dtype=float).tolist(), corners, t)

    def _dcm_zmp(self, xi, st, corners, t: float):
        """``dcm_zmp`` of the pairs ``xi`` and ``st`` (floats): ``dcm_zmp_kernel`` on this plan."""
        corners = np.ascontiguousarray(corners, dtype=float)
        pts, hull, scratch = self._hull_buffers(len(corners))
        return np.array(dcm_zmp_kernel(self.plan.record, self.par, float(xi[0]), float(xi[1]), float(st[0]), float(st[1]),
                                       corners, float(t), pts, hull, scratch))

    def _hull_buffers(self, n: int) -> tuple:
        """``dcm_zmp_kernel``'s buffers for n corners, kept for the run."""
        b = self._buffers.get(n)
        if b is None:
            b = self._buffers[n] = (np.zeros((n, 2)), np.zeros((2 * n, 2)), np.zeros((n, 2)))
        return b

    @staticmethod
    def sole_centre_xy(corners):
        """The centre (x, y) of a sole's corners (4 x 3, m)."""
        return 0.5 * (corners[:, :2].max(axis=0) + corners[:, :2].min(axis=0))

    def clamp(self, p, stance_xy, swing_side: float):
        """The landing point (2,) within the leg's reach and the step-width band (m), and its distance from the stance
        centre before the reach (``_clamp``)."""
        q0, q1, n = self._clamp(float(p[0]), float(p[1]), float(stance_xy[0]), float(stance_xy[1]), swing_side)
        return np.array([q0, q1]), n

    def _clamp(self, q0: float, q1: float, s0: float, s1: float, swing_side: float) -> tuple[float, float, float]:
        """``clamp`` on Python floats: ``clamp_landing``, the same bits as the array form (tests/test_stepping.py)."""
        w_lo, w_hi = self.cfg.step_width
        return clamp_landing(float(q0), float(q1), float(s0), float(s1), float(swing_side), float(w_lo), float(w_hi),
                             float(self.cfg.max_step))

    # --- the tick -----------------------------------------------------------------------------------
    def update(self, t: float, robot, sensed, speed_ref):
        """Advance one control tick: (support tuple, swing side or None, swing target (3,), its velocity (3,)).

        One read of each sole's transform (kept in ``transforms``), of the CoM and its velocity, and with ``pd_xy`` of
        the swing sole's spatial velocity; ``stepping_tick`` computes the soles' points and, on a single-support tick
        without a touchdown (balance: dcm, the quintic path), the whole tick. On the same points Python does the rest:
        the first step, double support, the touchdown, the printed placement and the linear path (``update_single``).
        """
        cfg, pl = self.cfg, self.plan
        self.com = robot.com()
        com_vel = robot.com_velocity()
        if cfg.com_estimate == "trunk":  # departure: the legs' motion within a step left out (``TrunkCom``)
            if self.trunk is None:
                self.trunk = TrunkCom(robot, cfg.trunk_offset_time)
            self.com, com_vel = self.trunk.update(t, self.com, com_vel)
        swing = other(pl.stance)
        feet = robot.feet
        if self._local is None:
            self._stack_points(feet)
        T_l = self.transforms["left"] = robot.world_transform(feet["left"].body)
        T_r = self.transforms["right"] = robot.world_transform(feet["right"].body)
        fast = self._fast and pl.phase == "single"
        twist = robot.spatial_velocity(feet[swing].body) if fast and self._pd_xy else self._no_twist
        v_keep = self.kept_speed(speed_ref)
        if stepping_tick(pl.record, self.par, t, self.com, com_vel, T_l, T_r, self._local, self._world_pts, self._centre_pts,
                         twist, np.nan if v_keep is None else float(v_keep), bool(sensed and sensed.get(swing)),
                         pl.stance == "left", fast, self._placed, *self._hull_buffers(4), self._out) == 1:
            self.zmp_ref = self._zmp_view
            o = self._out.tolist()
            target, vel = (o[0], o[1], o[2]), (o[3], o[4], o[5])
            if cfg.max_swing_force and not self._pd_xy:
                target = bound_target(np.array(target), self._world[swing][0], cfg.max_swing_force, self.kp_total)
            return (pl.stance,), swing, target, vel
        self.rows = {s: self._world[s].tolist() for s in ("left", "right")}
        c, v = self.com[:2], com_vel[:2]
        soles = {s: (self._world[s][0], self._world[s][1:]) for s in ("left", "right")}
        if not pl.record["started"][0]:  # the first step, from the initial state
            f = robot.feet["left"]
            self.half_width = 0.5 * float(np.ptp(f.corners_local[:, 1]))
            self.half_length = 0.5 * float(np.ptp(f.corners_local[:, 0]))
            pl.v_given, pl.td_state = float(v[0]), (t, float(c[0]))
            pl.b_start, pl.t_ref = c + v / self.omega - self.sole_centre_xy(soles[pl.stance][1]), t
            self._start_step(t, soles)
        if pl.phase == "double":
            self.load = {s: self.vertical_load(self.rows[s][1:], self.sole_velocities(robot, s)[1:]) for s in soles}
            total = self.load["left"] + self.load["right"]
            carried = self.load[pl.stance] / total if total > 1e-6 else 0.0
            if (not cfg.double_support or carried >= cfg.release_load
                    or t - pl.t0 >= cfg.max_double_support):
                self._start_step(t, soles)
            else:
                if cfg.balance == "dcm":  # the new sole's tracking law while the old one unloads
                    self.zmp_ref = self.dcm_zmp(c + v / self.omega, self.sole_centre_xy(soles[pl.stance][1]),
                                                soles[pl.stance][1], t)
                return (pl.old, pl.stance), None, None, None
        if touchdown(pl.record, self.par, t, self._world[swing], bool(sensed and sensed.get(swing))):
            corners = soles[pl.stance][1]
            st_xy = 0.5 * (corners[:, :2].max(axis=0) + corners[:, :2].min(axis=0))  # the stance sole's centre
            pl.touchdowns += 1
            self.learn(c + v / self.omega - st_xy)
            self.note_step(t, float(c[0]))
            pl.old, pl.stance, pl.phase, pl.t0 = pl.stance, swing, "double", t
            if cfg.balance == "dcm":  # the new step's DCM reference: the offset planned for it, from now
                new_st = self.sole_centre_xy(soles[swing][1])
                b_td = c + v / self.omega - new_st
                if np.all(np.isfinite(pl.b0)):
                    pl.b_start = pl.b0.copy()
                    self.learn_start(b_td)
                else:
                    pl.b_start = b_td
                pl.t_ref = t
            if cfg.double_support:
                if cfg.balance == "dcm":  # the new sole's tracking law while the old one unloads
                    self.zmp_ref = self.dcm_zmp(c + v / self.omega, self.sole_centre_xy(soles[pl.stance][1]),
                                                soles[pl.stance][1], t)
                return (pl.old, pl.stance), None, None, None
            self._start_step(t, soles)
            return self.update_single(t, robot, soles, c, v, speed_ref)
        return self.update_single(t, robot, soles, c, v, speed_ref)

    def _start_step(self, t: float, soles) -> None:
        pl = self.plan
        pl.phase, pl.t0, pl.t_land = "single", t, t + self.cfg.step_time
        sw = soles[other(pl.stance)]
        pl.coeffs, pl.t_plan = None, t
        pl.start_state = (tuple(sw[0][:2].tolist()), (0.0, 0.0))

    def update_single(self, t, robot, soles, c, v, speed_ref):
        """A single-support tick: (support tuple, swing side, swing target (3,), its velocity (3,)), tuples of floats.

        ``single_support_tick`` on this plan (the placement, timing, width band and reach, the freeze, the DCM law's
        ZMP, the quintic path, the lift, the PD bound), on the soles' points ``update`` read; in Python around it the
        printed balancing's placement (``_place_printed``), the linear path and the stiffness bound (numpy's norm of a
        3-vector, OpenBLAS's dot product).
        """
        cfg, pl = self.cfg, self.plan
        swing = other(pl.stance)
        side = 1.0 if swing == "left" else -1.0
        (c0, c1), (v0, v1) = c.tolist(), v.tolist()
        dcm = cfg.balance == "dcm"
        if not dcm:
            self._place_printed(t, c, v, speed_ref, side)
        pd_xy = cfg.max_swing_force and cfg.swing_bound == "pd_xy" and cfg.path == "quintic"
        if pd_xy:  # the swing sole centre and its velocity (``Robot.velocities_at`` on this tick's transform)
            w = self.sole_velocities(robot, swing, 1)[0]
            r = self.rows[swing][0]
            self._swing[:] = r[0], r[1], w[0], w[1]
        v_keep = self.kept_speed(speed_ref)
        quintic = single_support_tick(pl.record, self.par, t, c0, c1, v0, v1, np.nan if v_keep is None else float(v_keep),
                                      side, self._world[pl.stance], self._swing, self._placed, *self._hull_buffers(4),
                                      self._out)
        if dcm:
            self.zmp_ref = self._zmp_view
        if quintic:
            o = self._out.tolist()
            target, vel = (o[0], o[1], o[2]), (o[3], o[4], o[5])
            if cfg.max_swing_force and not pd_xy:
                target = bound_target(np.array(target), soles[swing][0], cfg.max_swing_force, self.kp_total)
            return (pl.stance,), swing, target, vel
        # SWC's shape: the target moves at constant speed from the lift-off point to the landing
        # point, reached at ``landing_phase`` of the step, and a triangular clearance
        p, t_land = np.array(pl.landing), pl.t_land
        T = max(t_land - pl.t0, 1e-3)
        s = (t - pl.t0) / T
        sl = cfg.landing_phase
        p0 = np.array(pl.start_state[0])
        sig = min(1.0, s / sl)
        xy = p0 + (p - p0) * sig
        vxy = (p - p0) / (sl * T) if s < sl else np.zeros(2)
        h = self.sc.clearance
        if s < 0.5 * sl:
            z, dz = h * s / (0.5 * sl), h / (0.5 * sl * T)
        elif s < sl:
            z, dz = h * (sl - s) / (0.5 * sl), -h / (0.5 * sl * T)
        else:
            z, dz = -cfg.sink, 0.0
        target, vel = np.array([xy[0], xy[1], z]), np.array([vxy[0], vxy[1], dz])
        if cfg.max_swing_force:
            target = bound_target(target, soles[swing][0], cfg.max_swing_force, self.kp_total)
        return (pl.stance,), swing, target, vel

    def _place_printed(self, t: float, c, v, speed_ref, side: float) -> None:
        """The printed balancing's landing point, landing time and DCM offset (``place``, in Python: numpy's np.interp
        on the LIPM's grid) into ``_placed``: on the nominal time to landing, then on earlier ones while the landing
        point is beyond the reach."""
        cfg, pl = self.cfg, self.plan
        corners = self.rows[pl.stance][1:]
        xs, ys = [r[0] for r in corners], [r[1] for r in corners]
        lo, hi = (min(xs), min(ys)), (max(xs), max(ys))
        st_xy, half = (0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])), (0.5 * (hi[0] - lo[0]), 0.5 * (hi[1] - lo[1]))
        t0 = pl.t0
        t_min = t0 + cfg.min_step_time
        tau_nom = max(t0 + cfg.step_time - t, 0.0)

        def place(tau):
            p_, b_ = self.place(c, v, np.array(st_xy), np.array(half), tau, speed_ref)
            return p_.tolist(), b_

        def reach(p_):  # |p - st_xy|, np.linalg.norm's sqrt(x x + y y)
            dx, dy = p_[0] - st_xy[0], p_[1] - st_xy[1]
            return math.sqrt(dx * dx + dy * dy)

        p, b = place(tau_nom)
        t_land = t0 + cfg.step_time
        if reach(p) > cfg.max_step and t_land > t_min:
            for tau in np.linspace(tau_nom, max(t_min - t, 0.0), 6)[1:].tolist():
                p, b = place(tau)
                t_land = t + tau
                if reach(p) <= cfg.max_step:
                    break
        self._placed[:] = p[0], p[1], t_land, b[0], b[1]
