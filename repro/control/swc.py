"""Symmetric walking control, SWC (eq. 22, Sec. IV), and the exchange of the supporting leg.

Eq. 22 constrains the swing sole's centre r_Q (from the CoM) to mirror the ZMP r_P (from the
CoM): x_Q = -x_P, y_Q = -y_P, and its height above the ground to a clearance zbar_Q(d_xy),
d_xy = |r_Q - r_P|_xy, that falls linearly to zero as d_xy reaches the switching stride dbar:
zbar_Q = h_max (1 - d_xy / dbar) for d_xy < dbar, 0 beyond ("we are using a very simple linear
function"). In world coordinates the swing target is r_Q = 2 r_C - r_P horizontally.

Differs from the paper (readings of what it leaves open, each a config switch):
- ``mirror: zmp`` (printed) mirrors the truncated desired ZMP of the previous control tick (the
  current one depends on the swing forces through eq. 15); ``mirror: sole`` mirrors the stance
  sole's centre instead.
- "Touchdown" is a contact of the swing sole after it has left the ground during the current
  step (a lift-off seen since the last exchange): right after an exchange the new swing foot
  (the old stance foot, still on the ground) is at d_xy ~ dbar, and a plain "in contact and
  d_xy >= dbar" would exchange the support straight back. A step also lasts at least
  ``min_swing_time`` (s), so that a sole grazing the ground does not count as a touchdown.
"""
from __future__ import annotations

import math
import numpy as np

from repro.control.rotations import body_point, body_point_velocity, body_points_into
from repro.control.support import hull_into, project
from repro.jit import njit, py_max, py_min


@njit
def clearance(d_xy: float, stride: float, height: float) -> float:
    """zbar_Q (m): the linear ground clearance of eq. 22's third row, zero once d_xy >= ``stride``.

    The swing sole's target height above the ground is zbar_Q: z_Q = z_ground + zbar_Q (world).

    Differs from the paper: eq. 22's third row prints z_P - z_Q - zbar_Q = 0, which with heights
    relative to the CoM (negative) puts the swing sole zbar_Q *below* the ZMP, into the ground
    (shared/paper/NOTES.md). The clearance the text describes lifts the sole above the ground.

    ``stride`` here is where the clearance reaches zero: the switching stride as printed, or a
    fraction of it (``WalkingScenario.landing``) so that a lagging swing sole lands in time.
    """
    return height * py_max(0.0, 1.0 - d_xy / stride)


@njit
def mirror_kernel(cx, cy, vx, vy, px, py, stride, height, on_sole, qx, qy, wx, wy, on_heading, hx, hy):
    """Eq. 22 on floats: the swing-sole centre target (x, y, z, m), its velocity (m/s) and d_xy (m), ``mirror_target``'s.

    (cx, cy), (vx, vy) the CoM and its velocity, (px, py) r_P; ``on_sole``: d_xy on the actual swing-sole centre
    (qx, qy) moving at (wx, wy), else on the target; ``on_heading``: only the component along (hx, hy) counts.
    """
    if on_sole:
        rx, ry, ux, uy = qx - px, qy - py, wx, wy
    else:
        rx, ry, ux, uy = 2.0 * (cx - px), 2.0 * (cy - py), 2.0 * vx, 2.0 * vy
    if on_heading:
        s, u = rx * hx + ry * hy, ux * hx + uy * hy
        rx, ry, ux, uy = hx * s, hy * s, hx * u, hy * u
    d = math.sqrt(rx * rx + ry * ry)
    dd = (rx * ux + ry * uy) / d if d > 1e-9 else 0.0
    dz = -height / stride * dd if d < stride else 0.0
    return 2.0 * cx - px, 2.0 * cy - py, clearance(d, stride, height), 2.0 * vx, 2.0 * vy, dz, d


def mirror_target(r_C, v_C, r_P, stride: float, height: float, r_Q=None, v_Q=None, heading=None):
    """Swing-sole centre target (world, m), its velocity (m/s) and d_xy (m), eq. 22.

    x_Q = -x_P, y_Q = -y_P relative to the CoM: r_Q,des = 2 r_C - r_P horizontally, its velocity
    2 v_C (the ZMP taken as momentarily fixed). d_xy = |r_Q - r_P|_xy is measured on the actual
    swing-sole centre ``r_Q`` (velocity ``v_Q``) when given, as eq. 22 defines it on the state;
    without it, on the target (then d_xy = 2 |r_C - r_P|). With ``heading`` (a horizontal unit
    vector) only the component of r_Q - r_P along it counts (the stride in the heading plane of
    Fig. 5). The clearance follows d_xy.

    Inputs are any sequences of at least 2 (r_P, heading) or 3 entries; the target and its
    velocity are returned as 3-tuples of floats (``mirror_kernel``, which the walking tick calls): the
    operations are numpy's elementwise ones and 2-term dot products, in the same order, so the values
    are the same bits as the array formulation's (tests/test_swc.py).
    """
    on_sole, on_heading = r_Q is not None, heading is not None
    q = (float(r_Q[0]), float(r_Q[1]), float(v_Q[0]), float(v_Q[1])) if on_sole else (0.0, 0.0, 0.0, 0.0)
    h = (float(heading[0]), float(heading[1])) if on_heading else (0.0, 0.0)
    tx, ty, tz, ux, uy, uz, d = mirror_kernel(float(r_C[0]), float(r_C[1]), float(v_C[0]), float(v_C[1]), float(r_P[0]),
                                              float(r_P[1]), float(stride), float(height), on_sole, *q, on_heading, *h)
    return (tx, ty, tz), (ux, uy, uz), d


@njit
def heading_kernel(vx, vy, fx, fy, min_speed):
    """Unit horizontal direction (x, y) of the CoM velocity (vx, vy), or (fx, fy) below ``min_speed`` (m/s)."""
    n = math.sqrt(vx * vx + vy * vy)
    return (vx / n, vy / n) if n > min_speed else (fx, fy)


def heading_of(v_C, fallback=(1.0, 0.0), min_speed: float = 0.05) -> tuple[float, float]:
    """Unit horizontal direction (x, y) of the CoM velocity (the walking heading), or ``fallback`` (``heading_kernel``)."""
    return heading_kernel(float(v_C[0]), float(v_C[1]), float(fallback[0]), float(fallback[1]), float(min_speed))


@njit
def step_width_kernel(y, y_st, swing_side, w_min, w_max):
    """The swing target's y (m) with its lateral offset from the stance sole's y_st kept in [w_min, w_max]."""
    return y_st + swing_side * py_min(py_max(swing_side * (y - y_st), w_min), w_max)


def limit_step_width(target, stance_centre, swing_side: float, w_min: float, w_max: float) -> tuple[float, float, float]:
    """The swing target (3-tuple) with its lateral offset from the stance sole kept in [w_min, w_max] (m).

    Differs from the paper: eq. 22 places the swing sole by symmetry alone, which leaves the
    step width neutral: lagging steps land a little wide, the spread accumulates and, since d_xy
    counts the lateral distance too, d_xy >= dbar from the lateral spread alone stops the gait
    (measured: feet 0.1 m apart drifted to 0.155 m in 2 s). ``swing_side`` is +1 when the swing
    sole is to the left (+y) of the stance sole, -1 to the right (``step_width_kernel``).
    """
    y = step_width_kernel(float(target[1]), float(stance_centre[1]), float(swing_side), float(w_min), float(w_max))
    return float(target[0]), y, float(target[2])


@njit
def exchange_rule(airborne, d_xy, stride, since, min_swing_time, swing_in_contact):
    """The exchange of the support (eq. 22's switching, module docstring): (exchange now, airborne after).

    ``airborne``: the swing sole has left the ground since the last exchange, ``since`` (s) ago; an exchange
    is its touchdown once d_xy >= ``stride`` (m) and the step has lasted ``min_swing_time`` (s).
    """
    if not swing_in_contact:
        return False, True
    if airborne and d_xy >= stride and since >= min_swing_time:
        return True, False
    return False, airborne


# ``swc_tick``'s parameters: the ``WalkingScenario`` fields it reads (``Walking.start`` fills the one record), and the
# exchange's state, which it updates (stance 0 left / 1 right, as repro.model.robot.SIDES)
SWC_PAR = np.dtype([(name, "f8") for name in ("stride", "stride_per_speed", "landing", "clearance", "lead_time",
                                               "lead_fade", "touchdown_height", "lateral_gain", "com_height",
                                               "width_min", "width_max", "min_swing_time")]
                   + [(name, "?") for name in ("mirror_sole", "on_target", "on_heading", "land_on_stride", "step_width")])
SWC_STATE = np.dtype([("stance", "i8"), ("airborne", "?"), ("touchdowns", "i8"), ("last_exchange", "f8")])


@njit
def _stance_zmp(T, corners, centre, mirror_sole, zx, zy, pts, xy, scratch, hull):
    """r_P (x, y) for the mirror: (zx, zy) projected onto the stance sole at T (its corners' hull), or the sole's centre."""
    if mirror_sole:
        c = body_point(T, centre)
        return c[0], c[1]
    n = corners.shape[0]
    body_points_into(T, corners, n, pts)
    for i in range(n):
        xy[i, 0], xy[i, 1] = pts[i, 0], pts[i, 1]
    k = hull_into(xy, n, scratch, hull)
    return project(zx, zy, hull, k)


@njit
def _target(cfg, stride, cx, cy, vx, vy, px, py, T, V, centre):
    """Eq. 22's target of the swing sole at T (centre ``centre`` in its frame, spatial velocity V) for the CoM
    (cx, cy) moving at (vx, vy) and r_P (px, py): ``mirror_kernel`` on the sole (or the target); ``cfg`` a SWC_PAR."""
    on_heading = cfg.on_heading
    hx, hy = heading_kernel(vx, vy, 1.0, 0.0, 0.05) if on_heading else (0.0, 0.0)
    reach = cfg.landing * stride  # d_xy where the clearance reaches zero
    if cfg.on_target:
        return mirror_kernel(cx, cy, vx, vy, px, py, reach, cfg.clearance, False, 0.0, 0.0, 0.0, 0.0, on_heading, hx, hy)
    q = body_point(T, centre)
    w = body_point_velocity(T, V, q)
    return mirror_kernel(cx, cy, vx, vy, px, py, reach, cfg.clearance, True, q[0], q[1], w[0], w[1], on_heading, hx, hy)


@njit
def swc_tick(c, v, T_left, T_right, V_left, V_right, corners, centres, zmp, has_zmp, swing_contact, t, par, state,
             pts, xy, scratch, hull):
    """One control tick of symmetric walking (eq. 22 and the exchange; ``repro.scenarios.walking.Walking.references``):
    (the swing-sole centre's target x, y, z (m), its velocity (m/s), d_xy (m), the stance (0 left, 1 right), the
    touchdowns so far).

    c, v: the CoM and its velocity (m, m/s); T_*, V_*: the soles' world transforms (DART's, column-major 4 x 4) and
    spatial velocities [w; v_o]; corners (2 x 4 x 3) and centres (2 x 3) the soles' points in their frames; zmp
    (x, y) the last tick's truncated balance ZMP when ``has_zmp``; ``swing_contact`` the swing sole's sensed
    contact; ``par`` a one-record SWC_PAR array, ``state`` a one-record SWC_STATE array (the exchange, updated);
    ``pts``, ``xy``, ``scratch``, ``hull`` the hull's buffers.

    The operations of the Python floats formulation it replaced, in the same order (the sole points as numpy's
    products: ``body_points_into``, ``body_point``), so the same bits.
    """
    cfg, st = par[0], state[0]
    cx, cy, vx, vy = c[0], c[1], v[0], v[1]
    # footnote 5: the switching stride may vary with the walking speed (0: fixed, as in Fig. 11)
    stride = py_max(cfg.stride, cfg.stride_per_speed * math.sqrt(vx * vx + vy * vy))
    stance = st.stance
    T_st = T_left if stance == 0 else T_right
    zx, zy = (zmp[0], zmp[1]) if has_zmp else (cx, cy)  # after an exchange: onto the new sole
    px, py = _stance_zmp(T_st, corners[stance], centres[stance], cfg.mirror_sole, zx, zy, pts, xy, scratch, hull)
    lead = cfg.lead_time
    if lead:
        # departure: mirror through the CoM predicted lead_time ahead, to offset the swing sole's lag at
        # landing; faded in over lead_fade x stride of the CoM's way past the stance sole, so that the swing
        # target does not jump at lift-off
        hx, hy = heading_kernel(vx, vy, 1.0, 0.0, 0.05)
        fade = cfg.lead_fade * stride
        w = 1.0 if fade <= 0 else py_min(py_max(((cx - px) * hx + (cy - py) * hy) / fade, 0.0), 1.0)
        s = w * lead
        cx, cy = cx + s * vx, cy + s * vy
    swing = 1 - stance
    T_sw, V_sw = (T_left, V_left) if swing == 0 else (T_right, V_right)
    tx, ty, tz, ux, uy, uz, d = _target(cfg, stride, cx, cy, vx, vy, px, py, T_sw, V_sw, centres[swing])
    # the lowest corner of the swing sole; min over the corners as Python's (a NaN state makes every corner NaN)
    n = corners.shape[1]
    body_points_into(T_sw, corners[swing], n, pts)
    low = pts[0, 2]
    for i in range(1, n):
        low = py_min(low, pts[i, 2])
    down = swing_contact or low < cfg.touchdown_height
    exchanged, st.airborne = exchange_rule(st.airborne, d, stride, t - st.last_exchange, cfg.min_swing_time, down)
    if exchanged:
        stance, swing = swing, stance
        st.stance, st.touchdowns, st.last_exchange = stance, st.touchdowns + 1, t
        T_st, T_sw, V_sw = T_sw, T_st, (V_left if swing == 0 else V_right)
        px, py = _stance_zmp(T_st, corners[stance], centres[stance], cfg.mirror_sole, cx, cy, pts, xy, scratch, hull)
        tx, ty, tz, ux, uy, uz, d = _target(cfg, stride, cx, cy, vx, vy, px, py, T_sw, V_sw, centres[swing])
    gain = cfg.lateral_gain
    if gain:
        # departure: lateral capture-point feedback, the swing target moves by k v_y / omega
        ty += gain * vy / math.sqrt(9.81 / cfg.com_height)
    if cfg.land_on_stride:
        # departure: the target stays within dbar of r_P (horizontal distance), so past the stride the sole comes
        # to rest and lands without impact; this also bounds the lateral placement (with stride_axes: heading,
        # d_xy itself ignores the lateral distance)
        rx, ry = tx - px, ty - py
        r = math.sqrt(rx * rx + ry * ry)
        if r > stride:
            k = stride / r
            tx, ty = px + rx * k, py + ry * k
            ux, uy = 0.0, 0.0
    if cfg.step_width:
        y_st = body_point(T_st, centres[stance])[1]
        ty = step_width_kernel(ty, y_st, 1.0 if swing == 0 else -1.0, cfg.width_min, cfg.width_max)
    return tx, ty, tz, ux, uy, uz, d, stance, st.touchdowns
