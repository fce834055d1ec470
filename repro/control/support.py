"""Support polygon: convex hull of the contact points, its shrinking, and projection onto it (the ZMP truncation
of footnote 2, ``repro.control.gaf``).

The kernels (``hull_into``, ``shrink_into``, ``inside``, ``project``) work on a hull held in the first k rows
of a buffer; ``convex_hull``, ``shrink_polygon``, ``inside_polygon`` and ``project_to_polygon`` are their
array forms for the rest of repro (metrics, walking, plots).
"""
from __future__ import annotations

import math

import numpy as np

from repro.jit import njit


@njit
def _turn(hull, k, px, py):
    """The cross product (m^2) of hull[k-1] - hull[k-2] and p - hull[k-2]: > 0 when the three turn left."""
    return ((hull[k - 1, 0] - hull[k - 2, 0]) * (py - hull[k - 2, 1])
            - (hull[k - 1, 1] - hull[k - 2, 1]) * (px - hull[k - 2, 0]))


@njit
def hull_into(points, alpha, pts, hull):
    """Counter-clockwise convex hull of points[:alpha] (x, y, m) into hull; returns its vertex count.

    Andrew's monotone chain over the distinct points sorted by (x, y) (exact duplicates dropped);
    collinear points are not vertices. pts (alpha x 2) is scratch for the sorted points; hull needs
    2 alpha rows. Two distinct points or fewer: those points.
    """
    m = 0
    for j in range(alpha):  # insertion sort, exact duplicates dropped
        x, y = points[j, 0], points[j, 1]
        dup = False
        for i in range(m):
            dup = dup or (pts[i, 0] == x and pts[i, 1] == y)
        if dup:
            continue
        i = m
        while i > 0 and (x < pts[i - 1, 0] or (x == pts[i - 1, 0] and y < pts[i - 1, 1])):
            pts[i, 0], pts[i, 1] = pts[i - 1, 0], pts[i - 1, 1]
            i -= 1
        pts[i, 0], pts[i, 1] = x, y
        m += 1
    if m <= 2:
        for i in range(m):  # a loop, not hull[:m] = pts[:m]: numba's slice copy compiles its shape-error message
            hull[i, 0], hull[i, 1] = pts[i, 0], pts[i, 1]
        return m
    k = 0  # the lower half, then the upper half continuing in place: lower[:-1] + upper[:-1]
    for i in range(m):
        while k >= 2 and _turn(hull, k, pts[i, 0], pts[i, 1]) <= 0:
            k -= 1
        hull[k, 0], hull[k, 1] = pts[i, 0], pts[i, 1]
        k += 1
    lower = k
    for i in range(m - 2, -1, -1):
        while k > lower and _turn(hull, k, pts[i, 0], pts[i, 1]) <= 0:
            k -= 1
        hull[k, 0], hull[k, 1] = pts[i, 0], pts[i, 1]
        k += 1
    return k - 1


@njit
def shrink_into(hull, k, margin):
    """The polygon hull[:k] scaled in place towards its vertex mean c so that its edges move in by about
    ``margin`` (m): s = max(0, 1 - margin / min_i |h_i - c|). No change for margin <= 0 or k < 3."""
    if margin <= 0 or k < 3:
        return
    cx, cy = 0.0, 0.0
    for i in range(k):
        cx += hull[i, 0]
        cy += hull[i, 1]
    cx, cy = cx / k, cy / k
    r = math.inf
    for i in range(k):
        r = min(r, math.sqrt((hull[i, 0] - cx) ** 2 + (hull[i, 1] - cy) ** 2))
    s = max(0.0, 1.0 - margin / max(r, 1e-9))
    for i in range(k):
        hull[i, 0], hull[i, 1] = cx + (hull[i, 0] - cx) * s, cy + (hull[i, 1] - cy) * s


@njit
def inside(px, py, hull, k, tol):
    """True when (px, py) lies in the counter-clockwise convex polygon hull[:k] (within ``tol`` m of each edge);
    False for k < 3."""
    ok = k >= 3
    for i in range(k):
        b = (i + 1) % k
        ex, ey = hull[b, 0] - hull[i, 0], hull[b, 1] - hull[i, 1]
        bound = 0.0 if tol == 0.0 else -tol * math.sqrt(ex * ex + ey * ey)
        ok = ok and (ex * (py - hull[i, 1]) - ey * (px - hull[i, 0])) >= bound
    return ok


@njit
def project(px, py, hull, k):
    """The nearest point (x, y, m) of the counter-clockwise convex polygon hull[:k] to (px, py): the point itself
    when inside, else the nearest point of its edges (the first of equal ones)."""
    if inside(px, py, hull, k, 0.0):
        return px, py
    best, zx, zy = math.inf, math.nan, math.nan
    for i in range(k):
        b = (i + 1) % k
        ax, ay = hull[i, 0], hull[i, 1]
        abx, aby = hull[b, 0] - ax, hull[b, 1] - ay
        t = min(max(((px - ax) * abx + (py - ay) * aby) / max(abx * abx + aby * aby, 1e-300), 0.0), 1.0)
        cx, cy = ax + t * abx, ay + t * aby
        d = (cx - px) ** 2 + (cy - py) ** 2
        if d < best:
            best, zx, zy = d, cx, cy
    return zx, zy


def _xy(points) -> np.ndarray:
    """The x, y columns of points (n x 2 or n x 3, m), contiguous; (0, 2) when there are none."""
    p = np.asarray(points, dtype=float)
    return np.ascontiguousarray(p[:, :2]) if p.size else np.zeros((0, 2))


def convex_hull(points: np.ndarray) -> np.ndarray:
    """Counter-clockwise convex hull (k x 2) of planar points (n x 2, or n x 3 with z ignored), ``hull_into``."""
    p = _xy(points)
    hull = np.zeros((2 * len(p), 2))
    k = hull_into(p, len(p), np.zeros((len(p), 2)), hull)
    return hull[:k].copy()


def inside_polygon(point: np.ndarray, hull: np.ndarray, tol: float = 0.0) -> bool:
    """True when a point lies in the counter-clockwise convex polygon (within tol, m), ``inside``."""
    h = _xy(hull)
    return bool(inside(float(point[0]), float(point[1]), h, len(h), float(tol)))


def project_to_polygon(point: np.ndarray, hull: np.ndarray) -> np.ndarray:
    """Nearest point of a counter-clockwise convex polygon to ``point`` (x, y); itself if inside, ``project``."""
    h = _xy(hull)
    return np.array(project(float(point[0]), float(point[1]), h, len(h)))


def shrink_polygon(hull: np.ndarray, margin: float) -> np.ndarray:
    """The polygon scaled towards its centroid so that its edges move in by about ``margin`` (m), ``shrink_into``."""
    h = _xy(hull).copy()
    shrink_into(h, len(h), float(margin))
    return h
