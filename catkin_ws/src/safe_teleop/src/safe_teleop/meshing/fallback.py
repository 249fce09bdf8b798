"""The safe fallback obstacle: an inflated oriented bounding box of the points.

Used when the points span no usable hull (too few, coplanar, collinear, thinner than
min_thickness_m) or a pipeline fails: 8 vertices, 12 outward triangles, never NaN.
"""

from typing import Tuple

import numpy as np

# unit cube corners (x, y, z in {-1, 1}) and 12 outward CCW triangles
_CORNERS = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float)
_TRIANGLES = np.array([
    [0, 1, 3], [0, 3, 2],   # x = -1
    [4, 6, 7], [4, 7, 5],   # x = +1
    [0, 4, 5], [0, 5, 1],   # y = -1
    [2, 3, 7], [2, 7, 6],   # y = +1
    [0, 2, 6], [0, 6, 4],   # z = -1
    [1, 5, 7], [1, 7, 3],   # z = +1
], dtype=np.int32)


def principal_axes(points: np.ndarray) -> np.ndarray:
    """(3, 3) rotation whose columns are the principal axes of the points (right-handed)."""
    if len(points) < 3:
        return np.eye(3)
    centered = points - points.mean(axis=0)
    cov = centered.T @ centered
    if not np.isfinite(cov).all() or np.abs(cov).max() == 0:
        return np.eye(3)
    _, vecs = np.linalg.eigh(cov)
    axes = vecs[:, ::-1]
    if np.linalg.det(axes) < 0:
        axes[:, 2] = -axes[:, 2]
    return axes


def upright_axes(points: np.ndarray) -> np.ndarray:
    """(3, 3) rotation with z = world z and x, y the sides of the minimum-area rectangle
    around the points' (x, y) (rotating calipers over their 2-D hull)."""
    xy = points[:, :2]
    angles = [0.0]
    if len(points) >= 3:
        try:
            from scipy.spatial import ConvexHull, QhullError

            try:
                ring = xy[ConvexHull(xy).vertices]
                edges = np.roll(ring, -1, axis=0) - ring
                angles = list(np.arctan2(edges[:, 1], edges[:, 0]))
            except QhullError:
                pass
        except ImportError:
            pass
    best, best_area = 0.0, np.inf
    for a in angles:
        c, s = np.cos(a), np.sin(a)
        u = xy @ np.array([[c, -s], [s, c]])
        area = np.prod(u.max(axis=0) - u.min(axis=0))
        if area < best_area:
            best, best_area = a, area
    c, s = np.cos(best), np.sin(best)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _box(points: np.ndarray, axes: np.ndarray, margin_m: float, min_extent_m: float):
    local = points @ axes
    lo, hi = local.min(axis=0), local.max(axis=0)
    center_local = 0.5 * (lo + hi)
    half = np.maximum(0.5 * (hi - lo) + margin_m, 0.5 * min_extent_m)
    return (center_local + _CORNERS * half) @ axes.T, float(np.prod(2.0 * half))


def oriented_box(points: np.ndarray, margin_m: float, min_extent_m: float
                 ) -> Tuple[np.ndarray, np.ndarray]:
    """(8, 3) vertices and (12, 3) outward triangles of a bounding box of the points (world
    frame, m), grown by margin_m on every side and to at least min_extent_m along every edge:
    the smaller of the principal-axes box and the upright (world z) minimum-footprint box."""
    points = np.asarray(points, dtype=float)
    candidates = [_box(points, principal_axes(points), margin_m, min_extent_m),
                  _box(points, upright_axes(points), margin_m, min_extent_m)]
    vertices, _ = min(candidates, key=lambda c: c[1])
    return vertices, _TRIANGLES.copy()
