"""The fast pipeline: leakage filters on voxels, then the exact hull of the kept points.

Since the obstacle is a convex hull either way, the paper's Poisson reconstruction and
decimation only reshape the surface inside it; this path skips them. The hull is exact over
all original points of the kept voxels (points inside an inner polytope are left out before Qhull,
see ``hull.vertex_candidates``), so it is at least as conservative as
the hull of any reconstruction that stays inside the points' hull.
"""

from typing import Any, Dict, Optional, Tuple

import numpy as np

from safe_teleop.meshing import hull
from safe_teleop.meshing.filters import FilterResult, filter_leakage, require_object
from safe_teleop.meshing.obstacle import box_fallback, conservative_hull, median_range
from safe_teleop.meshing.params import MesherParams
from safe_teleop.meshing.result import MeshResult, StageClock


def filtered_candidates(points_world: np.ndarray, params: MesherParams, stats: Dict[str, Any],
                        camera_world: Optional[np.ndarray]
                        ) -> Tuple[FilterResult, np.ndarray, np.ndarray]:
    """The leakage filters, then the hull vertex candidates of the kept points (every
    pipeline that starts from the visible hull shares this step).

    Returns (the filter result, the kept (K, 3) world points, the (C, 3) candidates, m);
    ``stats`` gets the stages ``filters`` and ``hull_candidates`` (s, wall and CPU:
    ``result.StageClock``) and the counts. Raises
    BadInput (``require_object``) when too little of an object is left."""
    counts = stats.setdefault("counts", {})
    clock = StageClock(stats)
    filt = filter_leakage(points_world, params, camera_world)
    counts.update(filt.counts)
    clock.lap("filters")
    require_object(filt, params)
    # np.compress: the rows of a boolean mask, several times faster than indexing with it
    kept = np.compress(filt.keep, points_world, axis=0)
    candidates = np.compress(hull.vertex_candidates(kept), kept, axis=0)
    counts["hull_candidates"] = int(len(candidates))
    clock.lap("hull_candidates")
    return filt, kept, candidates


def run(points_world: np.ndarray, params: MesherParams, stats: Dict[str, Any],
        camera_world: Optional[np.ndarray] = None) -> MeshResult:
    """Mesh finite world-frame (N, 3) points; ``stats`` gets stages, counts, fallback.
    camera_world: the camera position in the world frame (m), for the component filter."""
    filt, kept, points = filtered_candidates(points_world, params, stats, camera_world)
    clock = StageClock(stats)
    if len(points) < 4:
        V, T = box_fallback(kept, params, "%d object points" % len(points),
                            stats)
    else:
        V, T = conservative_hull(points, params, filt.support, stats,
                                 range_m=median_range(kept, camera_world))
    clock.lap("hull")
    return MeshResult(vertices_world=V, triangles=T, stats=stats)
