"""Support polygon: convex hull of the contact points and projection onto it (ZMP truncation)."""
from __future__ import annotations

import numpy as np


def convex_hull(points: np.ndarray) -> np.ndarray:
    """Counter-clockwise convex hull (k x 2) of planar points (n x 2), Andrew's monotone chain."""
    pts = sorted({(float(x), float(y)) for x, y in np.asarray(points)[:, :2]})
    if len(pts) <= 2:
        return np.array(pts)

    def half(seq):
        out: list = []
        for p in seq:
            while len(out) >= 2 and (out[-1][0] - out[-2][0]) * (p[1] - out[-2][1]) - (out[-1][1] - out[-2][1]) * (p[0] - out[-2][0]) <= 0:
                out.pop()
            out.append(p)
        return out

    lower, upper = half(pts), half(reversed(pts))
    return np.array(lower[:-1] + upper[:-1])


def inside_polygon(point: np.ndarray, hull: np.ndarray, tol: float = 0.0) -> bool:
    """True when a point lies in the counter-clockwise convex polygon (within tol, m)."""
    if len(hull) < 3:
        return False
    e = np.roll(hull, -1, axis=0) - hull
    d = point[:2] - hull
    cross = e[:, 0] * d[:, 1] - e[:, 1] * d[:, 0]
    return bool(np.all(cross >= -tol * np.linalg.norm(e, axis=1)))


def project_to_polygon(point: np.ndarray, hull: np.ndarray) -> np.ndarray:
    """Nearest point of a counter-clockwise convex polygon to ``point`` (x, y); itself if inside."""
    p = np.asarray(point, dtype=float)[:2]
    if len(hull) >= 3 and inside_polygon(p, hull):
        return p.copy()
    a = hull
    b = np.roll(hull, -1, axis=0)
    ab = b - a
    t = np.clip(((p - a) * ab).sum(axis=1) / np.maximum((ab * ab).sum(axis=1), 1e-300), 0.0, 1.0)
    cand = a + t[:, None] * ab
    return cand[np.argmin(((cand - p) ** 2).sum(axis=1))]


def shrink_polygon(hull: np.ndarray, margin: float) -> np.ndarray:
    """The polygon scaled towards its centroid so that its edges move in by about ``margin`` (m)."""
    if margin <= 0 or len(hull) < 3:
        return hull
    c = hull.mean(axis=0)
    r = np.min(np.linalg.norm(hull - c, axis=1))
    s = max(0.0, 1.0 - margin / max(r, 1e-9))
    return c + (hull - c) * s
