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
from dataclasses import dataclass


def clearance(d_xy: float, stride: float, height: float) -> float:
    """zbar_Q (m): the linear ground clearance of eq. 22's third row, zero once d_xy >= ``stride``.

    The swing sole's target height above the ground is zbar_Q: z_Q = z_ground + zbar_Q (world).

    Differs from the paper: eq. 22's third row prints z_P - z_Q - zbar_Q = 0, which with heights
    relative to the CoM (negative) puts the swing sole zbar_Q *below* the ZMP, into the ground
    (shared/paper/NOTES.md). The clearance the text describes lifts the sole above the ground.

    ``stride`` here is where the clearance reaches zero: the switching stride as printed, or a
    fraction of it (``WalkingScenario.landing``) so that a lagging swing sole lands in time.
    """
    return height * max(0.0, 1.0 - d_xy / stride)


def mirror_target(r_C, v_C, r_P, stride: float, height: float, r_Q=None, v_Q=None, heading=None):
    """Swing-sole centre target (world, m), its velocity (m/s) and d_xy (m), eq. 22.

    x_Q = -x_P, y_Q = -y_P relative to the CoM: r_Q,des = 2 r_C - r_P horizontally, its velocity
    2 v_C (the ZMP taken as momentarily fixed). d_xy = |r_Q - r_P|_xy is measured on the actual
    swing-sole centre ``r_Q`` (velocity ``v_Q``) when given, as eq. 22 defines it on the state;
    without it, on the target (then d_xy = 2 |r_C - r_P|). With ``heading`` (a horizontal unit
    vector) only the component of r_Q - r_P along it counts (the stride in the heading plane of
    Fig. 5). The clearance follows d_xy.

    Inputs are any sequences of at least 2 (r_P, heading) or 3 entries; the target and its
    velocity are returned as 3-tuples of floats. Python floats, not numpy 3-vectors: a control
    tick's cost (docs/performance.md); the operations are numpy's elementwise ones and 2-term dot
    products, in the same order, so the values are the same bits as the array formulation's.
    """
    cx, cy, vx, vy = float(r_C[0]), float(r_C[1]), float(v_C[0]), float(v_C[1])
    px, py = float(r_P[0]), float(r_P[1])
    if r_Q is None:
        rx, ry, wx, wy = 2.0 * (cx - px), 2.0 * (cy - py), 2.0 * vx, 2.0 * vy
    else:
        rx, ry, wx, wy = float(r_Q[0]) - px, float(r_Q[1]) - py, float(v_Q[0]), float(v_Q[1])
    if heading is not None:
        hx, hy = float(heading[0]), float(heading[1])
        s, u = rx * hx + ry * hy, wx * hx + wy * hy
        rx, ry, wx, wy = hx * s, hy * s, hx * u, hy * u
    d = math.sqrt(rx * rx + ry * ry)
    target = (2 * cx - px, 2 * cy - py, clearance(d, stride, height))
    dd = (rx * wx + ry * wy) / d if d > 1e-9 else 0.0
    dz = -height / stride * dd if d < stride else 0.0
    return target, (2 * vx, 2 * vy, dz), d


def heading_of(v_C, fallback=(1.0, 0.0), min_speed: float = 0.05) -> tuple[float, float]:
    """Unit horizontal direction (x, y) of the CoM velocity (the walking heading), or ``fallback``."""
    vx, vy = float(v_C[0]), float(v_C[1])
    n = math.sqrt(vx * vx + vy * vy)
    return (vx / n, vy / n) if n > min_speed else (float(fallback[0]), float(fallback[1]))


def limit_step_width(target, stance_centre, swing_side: float, w_min: float, w_max: float) -> tuple[float, float, float]:
    """The swing target (3-tuple) with its lateral offset from the stance sole kept in [w_min, w_max] (m).

    Differs from the paper: eq. 22 places the swing sole by symmetry alone, which leaves the
    step width neutral: lagging steps land a little wide, the spread accumulates and, since d_xy
    counts the lateral distance too, d_xy >= dbar from the lateral spread alone stops the gait
    (measured: feet 0.1 m apart drifted to 0.155 m in 2 s). ``swing_side`` is +1 when the swing
    sole is to the left (+y) of the stance sole, -1 to the right.
    """
    y_st = float(stance_centre[1])
    off = swing_side * (float(target[1]) - y_st)
    return float(target[0]), y_st + swing_side * min(max(off, w_min), w_max), float(target[2])


@dataclass
class SupportExchange:
    """Which foot supports; exchanges at the swing sole's touchdown once d_xy >= stride (eq. 22)."""

    stance: str
    stride: float
    min_swing_time: float = 0.0  # s
    airborne: bool = False  # the swing sole has left the ground since the last exchange
    touchdowns: int = 0
    last_exchange: float = 0.0  # s

    @property
    def swing(self) -> str:
        return "right" if self.stance == "left" else "left"

    def update(self, t: float, d_xy: float, swing_in_contact: bool) -> bool:
        """Advance with this tick's time (s), d_xy (m) and swing contact; True on an exchange."""
        if not swing_in_contact:
            self.airborne = True
        elif self.airborne and d_xy >= self.stride and t - self.last_exchange >= self.min_swing_time:
            self.stance = self.swing
            self.airborne = False
            self.touchdowns += 1
            self.last_exchange = t
            return True
        return False
