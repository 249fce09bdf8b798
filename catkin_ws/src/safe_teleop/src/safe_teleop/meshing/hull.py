"""Convex hulls that contain every input point: scaling, outward offset, triangle budget.

All functions are pure numpy/scipy (Qhull). Triangles are returned counter-clockwise seen
from outside. Units are those of the input (metres, world frame in this package).
"""

import math
from typing import Optional, Tuple

import numpy as np
from scipy.spatial import ConvexHull, HalfspaceIntersection, QhullError

__all__ = ["HullError", "convex_hull", "hull_equations", "contains", "scale_about",
           "offset_outward", "limit_triangles", "min_width", "vertex_candidates"]


class HullError(ValueError):
    """The points span no volume (fewer than 4, coplanar or collinear): no 3-D hull."""


def convex_hull(points: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """Hull of (N, 3) points: (V, 3) vertices and (T, 3) outward CCW triangles.

    Raises HullError when the points do not span a volume.
    """
    if len(points) < 4:
        raise HullError("%d points: a 3-D hull needs at least 4" % len(points))
    try:
        hull = ConvexHull(points)
    except QhullError as exc:
        raise HullError("no 3-D hull (points coplanar or collinear): %s"
                        % str(exc).strip().splitlines()[0]) from None
    used = np.unique(hull.simplices)
    remap = np.full(len(points), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    V = points[used].astype(np.float64)
    T = remap[hull.simplices]
    # orient every triangle along its facet's outward normal
    n = np.cross(V[T[:, 1]] - V[T[:, 0]], V[T[:, 2]] - V[T[:, 0]])
    flip = np.einsum("ij,ij->i", n, hull.equations[:, :3]) < 0
    T[flip] = T[flip][:, ::-1]
    return V, T.astype(np.int32)


def hull_equations(vertices: np.ndarray) -> np.ndarray:
    """(F, 4) outward facet planes [n, d] with n . x + d <= 0 inside."""
    return ConvexHull(vertices).equations


def contains(vertices: np.ndarray, points: np.ndarray, tol_m: float = 1e-9) -> np.ndarray:
    """(N,) bool: points inside (or within tol_m of) the convex hull of ``vertices``."""
    eq = hull_equations(vertices)
    inside = np.ones(len(points), dtype=bool)
    for start in range(0, len(points), 65536):
        chunk = points[start:start + 65536]
        inside[start:start + 65536] = (chunk @ eq[:, :3].T + eq[:, 3]).max(axis=1) <= tol_m
    return inside


def scale_about(vertices: np.ndarray, center: np.ndarray, scale: float) -> np.ndarray:
    """Uniform scale about ``center`` (a point inside keeps the hull containing the input)."""
    return center + scale * (vertices - center)


def _intersect(halfspaces: np.ndarray, interior: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    hs = HalfspaceIntersection(halfspaces, interior)
    return convex_hull(hs.intersections)


_CORNERS = np.array([[x, y, z] for x in (-1.0, 1.0) for y in (-1.0, 1.0)
                     for z in (-1.0, 1.0)])


def offset_outward(vertices: np.ndarray, margin_m: float,
                   triangles: Optional[np.ndarray] = None) -> Tuple[np.ndarray, np.ndarray]:
    """A convex mesh containing every point within margin_m of the hull of ``vertices``:
    the hull of the vertices moved to the 8 corners of a cube of half-edge margin_m (the
    Minkowski sum with that cube, which contains the ball). Faces move out by between 1 and
    sqrt(3) times margin_m; one Qhull call on at most 8 V points.

    ``triangles`` (T, 3), when given, must be the outward triangles of the hull whose
    vertices are ``vertices`` (``convex_hull``'s output): then only the moved copies that
    can be vertices of the sum go to Qhull (``_minkowski_corners``), the same hull from
    fewer points."""
    if triangles is None or len(triangles) < 4:
        keep = np.ones((len(vertices), 8), dtype=bool)
    else:
        keep = _minkowski_corners(vertices, triangles)
    grown = (vertices[:, None, :] + margin_m * _CORNERS[None, :, :])[keep]
    return convex_hull(grown)


def vertex_normal_extremes(vertices: np.ndarray, triangles: np.ndarray,
                           up: Optional[np.ndarray] = None) -> Tuple[np.ndarray, np.ndarray]:
    """Per vertex, the largest and the smallest value over the unit outward normals of the
    triangles it is on: their components ((V, 3) each), or with ``up`` their projections on
    ``up`` ((V,) each). A (near) degenerate triangle counts as a zero normal (it rules
    nothing out); a vertex on no triangle gets -inf / +inf."""
    a, b, c = (vertices[triangles[:, i]] for i in range(3))
    n = np.cross(b - a, c - a)
    norm = np.linalg.norm(n, axis=1)
    flat = norm <= 1e-9 * norm.max()
    if up is None:
        values = n / np.where(flat, 1.0, norm)[:, None]
    else:
        values = (n @ up) / np.where(flat, 1.0, norm)
    values[flat] = 0.0
    hi = np.full((len(vertices),) + values.shape[1:], -np.inf)
    lo = np.full((len(vertices),) + values.shape[1:], np.inf)
    for i in range(3):
        np.maximum.at(hi, triangles[:, i], values)
        np.minimum.at(lo, triangles[:, i], values)
    return hi, lo


def _minkowski_corners(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """(V, 8) bool: the corners c of the cube (``_CORNERS``) for which v + m c may be a
    vertex of (hull of V) + (cube of half-edge m), for every vertex v.

    v + m c is a vertex only for a direction d that v maximizes over V and c over the cube:
    d lies in the cone spanned by the outward normals of v's triangles and has the signs
    of c. Along an axis k where c_k = +1 this needs some normal with n_k > 0 (a sum of
    normals whose k-th components are all <= 0 has d_k <= 0: a tie with the other corner,
    no vertex), and alike for -1. A corner is kept unless such an axis rules it out, with
    a slack of 1e-6 on the unit normals' components (a kept corner that is no vertex only
    costs Qhull a point)."""
    hi, lo = vertex_normal_extremes(vertices, triangles)
    plus = hi > -1e-6  # (V, 3): the axis may be +1 in a direction of v's cone
    minus = lo < 1e-6
    lone = ~np.isfinite(hi[:, 0])  # on no triangle: nothing known, keep every corner
    plus[lone] = True
    minus[lone] = True
    allowed = np.where(_CORNERS[None, :, :] > 0, plus[:, None, :], minus[:, None, :])
    return allowed.all(axis=2)


def _fibonacci_directions(k: int) -> np.ndarray:
    i = np.arange(k) + 0.5
    z = 1.0 - 2.0 * i / k
    r = np.sqrt(np.maximum(0.0, 1.0 - z * z))
    phi = i * math.pi * (3.0 - math.sqrt(5.0))
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


def limit_triangles(vertices: np.ndarray, triangles: np.ndarray, max_triangles: int
                    ) -> Tuple[np.ndarray, np.ndarray]:
    """A containing convex mesh with at most ``max_triangles`` triangles.

    If the hull is already within budget it is returned unchanged; otherwise it is replaced
    by a discrete-orientation polytope: the intersection of the supporting half-spaces of
    the hull in K evenly spread directions (plus the 6 axis directions), which contains
    the hull and has at most about 4 K triangles.
    """
    if len(triangles) <= max_triangles:
        return vertices, triangles
    center = vertices.mean(axis=0)
    k = max(8, (max_triangles + 12) // 4)
    while True:
        dirs = np.vstack([_fibonacci_directions(k), np.eye(3), -np.eye(3)])
        support = (vertices @ dirs.T).max(axis=0)
        V, T = _intersect(np.hstack([dirs, -support[:, None]]), center)
        if len(T) <= max_triangles or k <= 8:
            return V, T
        k = int(k * 0.8)


def min_width(vertices: np.ndarray) -> float:
    """Smallest extent of the points along their principal axes (m); 0 for < 2 points."""
    if len(vertices) < 2:
        return 0.0
    centered = vertices - vertices.mean(axis=0)
    _, _, vt = np.linalg.svd(centered, full_matrices=False)
    if vt.shape[0] < 3:
        return 0.0
    proj = centered @ vt[2]
    return float(proj.max() - proj.min())


def vertex_candidates(points: np.ndarray, cell_of_point: Optional[np.ndarray] = None,
                      cell_centers: Optional[np.ndarray] = None,
                      cell_size_m: float = 0.0) -> np.ndarray:
    """(N,) bool: the points that may be vertices of the hull of ``points``.

    The extreme points along 26 directions (cube faces, edges, corners) span an inner
    polytope inside the hull; a point more than 10 micrometres inside it is no hull vertex.
    Handing only the others to Qhull gives the same hull, several times faster on dense
    surface clouds. With the voxel cells of the points (``cell_of_point`` (N,) index into
    ``cell_centers`` (M, 3), edge ``cell_size_m``), whole cells lying inside the inner
    polytope are dropped first, without looking at their points. (float32 arithmetic; the
    10 um slack covers its rounding.)
    """
    n = len(points)
    if n < 2000:
        return np.ones(n, dtype=bool)
    ref = points[0].copy()
    # (3, N) layout: every product and reduction below runs along the long axis; one
    # column at a time, straight into float32 (the same values as casting the difference)
    local_t = np.empty((3, n), dtype=np.float32)
    for k in range(3):
        np.subtract(points[:, k], ref[k], out=local_t[k], casting="same_kind")
    proj = _DIRS_13 @ local_t
    extremes = np.unique(np.concatenate([proj.argmax(axis=1), proj.argmin(axis=1)]))
    try:
        eq = ConvexHull(local_t[:, extremes].T.astype(np.float64)).equations.astype(np.float32)
    except QhullError:
        return np.ones(n, dtype=bool)
    normals, offsets = np.ascontiguousarray(eq[:, :3]), eq[:, 3:4]
    todo = None
    if cell_of_point is not None and cell_centers is not None:
        # a cell is inside when its whole cube is: n . c + d + h |n|_1 < 0 for every face
        slack = 0.5 * cell_size_m * np.abs(normals).sum(axis=1, keepdims=True)
        centers_t = np.ascontiguousarray((cell_centers - ref).T, dtype=np.float32)
        cell_out = ((normals @ centers_t) + offsets + slack).max(axis=0) > -1e-5
        todo = np.flatnonzero(cell_out[cell_of_point])
    out = np.zeros(n, dtype=bool)
    if todo is None:
        for start in range(0, n, 8192):  # chunks that stay in cache
            signed = normals @ local_t[:, start:start + 8192]  # (F, chunk)
            signed += offsets
            out[start:start + 8192] = signed.max(axis=0) > -1e-5
    else:
        sub = np.ascontiguousarray(local_t[:, todo])
        for start in range(0, len(todo), 8192):
            signed = normals @ sub[:, start:start + 8192]
            signed += offsets
            out[todo[start:start + 8192]] = signed.max(axis=0) > -1e-5
    out[extremes] = True
    if int(np.count_nonzero(out)) > _REFINE_ABOVE:
        survivors = np.flatnonzero(out)
        out[survivors] = _refine(local_t[:, survivors])
    return out


def _refine(local_t: np.ndarray) -> np.ndarray:
    """(M,) bool over the (3, M) float32 points that passed the 26-direction test: the ones
    outside (or within 10 um of) the polytope spanned by their extremes along 64 more evenly
    spread directions. A round object's noisy shell leaves most points outside the first,
    coarse polytope (the sphere of the evaluation set: 56 000 of 95 000); this one is closer
    to the hull and leaves about a third of them, which saves Qhull more than the test costs."""
    m = local_t.shape[1]
    extremes = np.unique((_DIRS_64 @ local_t).argmax(axis=1))  # (64, M): argmax along M
    try:
        eq = ConvexHull(local_t[:, extremes].T.astype(np.float64)).equations.astype(np.float32)
    except QhullError:
        return np.ones(m, dtype=bool)
    normals, offsets = np.ascontiguousarray(eq[:, :3]), eq[:, 3:4]
    out = np.zeros(m, dtype=bool)
    for start in range(0, m, 2048):  # (F, chunk) blocks that stay in cache
        signed = normals @ local_t[:, start:start + 2048]
        signed += offsets
        out[start:start + 2048] = signed.max(axis=0) > -1e-5  # outside or within 10 um
    out[extremes] = True
    return out


#: a second, finer polytope test when more than this many points pass the first one
_REFINE_ABOVE = 12000

# 13 directions (cube faces, edges, corners up to sign): argmax and argmin give all 26
_DIRS_13 = np.array([[i, j, k] for i in (-1, 0, 1) for j in (-1, 0, 1) for k in (-1, 0, 1)
                     if (i, j, k) > (0, 0, 0)], dtype=np.float32)

# 64 directions spread evenly over the sphere (Fibonacci lattice) for ``_refine``
_DIRS_64 = _fibonacci_directions(64).astype(np.float32)
