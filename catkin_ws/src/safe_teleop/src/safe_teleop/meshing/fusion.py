"""Several views of one object -> one world-frame obstacle.

Each view ``i`` gives (``pipeline_complete``) its visible hull ``F_i`` (the fast path's
obstacle: it contains every point the view saw) and its completion ``C_i`` (``F_i`` plus all
that may hide behind it, up to the free space that view saw or the depth prior). The object
lies inside every ``C_i``, so inside their intersection: the free space seen from one view
carves what another view had to leave unknown. The fused obstacle is the convex hull of that
intersection and of every ``F_i``: it contains every point any view saw, and it is never
smaller than any single view's fast-path hull. When the completions do not overlap at all
(the object moved between the views, or a prior was wrong) the intersection is empty and the
obstacle is the hull of all ``C_i`` (``stats["fusion"] == "union"``). World frame, metres.
"""

import dataclasses
import time
from typing import Any, Dict, List, Optional, Sequence

import numpy as np
from scipy.spatial import ConvexHull, HalfspaceIntersection, QhullError

from safe_teleop.meshing import hull
from safe_teleop.meshing.params import MesherParams
from safe_teleop.meshing.result import MeshResult, mesh_volume


@dataclasses.dataclass
class ViewHulls:
    """One view of an object: camera_world (3,) its camera position; visible (V, 3) the
    vertices of its visible (fast-path) hull; completed (W, 3) the vertices of its
    completion, or None when the view has none (a fast / paper hull, a fallback box, a
    restored obstacle: it only adds what it must contain); support: the support plane it
    found (or None); range_m: the object's median range in that view (m)."""

    camera_world: np.ndarray
    visible: np.ndarray
    completed: Optional[np.ndarray]
    support: Optional[Any] = None
    range_m: float = 0.0
    points: Optional[np.ndarray] = None  # the view's kept object points (hull candidates)


def _interior_point(eq: np.ndarray, guesses: Sequence[np.ndarray]) -> Optional[np.ndarray]:
    """A point strictly inside n . x + d <= 0 for every row of ``eq`` (the deepest of the
    guesses, else the Chebyshev centre by linear programming); None when there is none."""
    best, depth = None, 0.0
    for g in guesses:
        d = -float((eq[:, :3] @ g + eq[:, 3]).max())
        if d > depth:
            best, depth = g, d
    if best is not None and depth > 1e-4:
        return best
    from scipy.optimize import linprog

    norms = np.linalg.norm(eq[:, :3], axis=1)
    A = np.hstack([eq[:, :3], norms[:, None]])
    res = linprog(c=[0.0, 0.0, 0.0, -1.0], A_ub=A, b_ub=-eq[:, 3],
                  bounds=[(None, None)] * 3 + [(0.0, 1.0)], method="highs")
    if not res.success or res.x[3] <= 1e-5:
        return None
    return np.asarray(res.x[:3])


def fuse(views: List[ViewHulls], params: Optional[MesherParams] = None,
         keep_fast_hulls: bool = True) -> MeshResult:
    """The fused obstacle of ``views`` (see the module docstring); ``stats`` has fusion
    ("single", "intersection" or "union"), views, volume_m3, seconds and the volume of the
    union of the views' visible hulls (visible_union_volume_m3).

    keep_fast_hulls=False (a measurement, not the obstacle the node holds): the carved
    intersection joins the views' kept points instead of their fast hulls (no 1.05 scale, rim
    margin or table extension of each view's visible part): what the carving alone gives."""
    params = params or MesherParams()
    t0 = time.perf_counter()
    if not views:
        raise ValueError("fuse: no view")
    stats: Dict[str, Any] = {"pipeline": "fused", "views": len(views), "fallback": False,
                             "fallback_reason": "", "keep_fast_hulls": keep_fast_hulls}
    visible_hulls = np.vstack([v.visible for v in views])
    visible = visible_hulls if keep_fast_hulls else np.vstack(
        [v.points if v.points is not None else v.visible for v in views])
    completions = [v.completed for v in views if v.completed is not None]
    if len(completions) <= 1:
        V, T = hull.convex_hull(np.vstack(completions + [visible]))
        stats["fusion"] = "single" if completions else "visible"
    else:
        eq = np.vstack([ConvexHull(c).equations for c in completions])
        guesses = [visible_hulls.mean(axis=0)] + [v.visible.mean(axis=0) for v in views]
        inner = _interior_point(eq, guesses)
        pts = None
        if inner is not None:
            try:
                pts = HalfspaceIntersection(eq, inner).intersections
                stats["fusion"] = "intersection"
            except QhullError:
                pts = None
        if pts is None or not np.isfinite(pts).all():
            pts = np.vstack(completions)
            stats["fusion"] = "union"
        V, T = hull.convex_hull(np.vstack([pts, visible]))
    V, T = hull.limit_triangles(V, T, params.max_triangles)
    Vv, Tv = hull.convex_hull(visible_hulls)
    stats.update({"vertices": int(len(V)), "triangles": int(len(T)),
                  "volume_m3": mesh_volume(V, T),
                  "visible_union_volume_m3": mesh_volume(Vv, Tv),
                  "seconds": time.perf_counter() - t0})
    return MeshResult(vertices_world=V, triangles=T, stats=stats)


def region(views: List[ViewHulls]) -> np.ndarray:
    """Vertices of everything the views hold: completions, else visible hulls (m)."""
    return np.vstack([v.completed if v.completed is not None else v.visible for v in views])


def overlap(held: np.ndarray, visible: np.ndarray, margin_m: float) -> float:
    """Share of the ``visible`` hull's vertices inside the convex hull of ``held`` (its
    vertices) grown by ``margin_m``: is a new view of the same, unmoved object?"""
    if len(held) < 4 or len(visible) == 0:
        return 0.0
    eq = ConvexHull(held).equations
    return float(((visible @ eq[:, :3].T + eq[:, 3]).max(axis=1) <= margin_m).mean())
