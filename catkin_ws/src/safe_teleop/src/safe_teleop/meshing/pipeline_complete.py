"""The pipeline "complete": the fast path's hull plus what may hide behind it (one view).

The leakage filters and the visible hull are those of the fast path (``pipeline_fast``: scaled
1.05, grown by the rim margin); then every ray through the object's visible points is
continued behind it up to the first evidence of free space (``completion``: the support plane,
or the depth prior); those far ends, extended down to the support plane when the object rests
on it, join the fast hull's vertices in one convex hull. The result contains the fast path's
own hull, so the obstacle is never smaller than the fast path's.
"""

from typing import Any, Dict, Optional

import numpy as np

from safe_teleop.meshing import completion, hull
from safe_teleop.meshing.fusion import ViewHulls
from safe_teleop.meshing.obstacle import (
    box_fallback,
    conservative_hull,
    extend_to_support,
    median_range,
)
from safe_teleop.meshing.params import MesherParams
from safe_teleop.meshing.pipeline_fast import filtered_candidates
from safe_teleop.meshing.result import MeshResult, StageClock, mesh_volume


def run(points_world: np.ndarray, params: MesherParams, stats: Dict[str, Any],
        camera_world: np.ndarray, T_world_camera: Optional[np.ndarray] = None,
        scene_camera: Optional[np.ndarray] = None) -> MeshResult:
    """Mesh finite world-frame (N, 3) points seen from ``camera_world`` (m, world frame).
    ``stats`` gets stages, counts, fallback and ``completion`` (the prior's figures,
    fast_volume_m3). With ``scene_camera`` ((M, 3) finite camera-frame points of the whole
    view, ``occlusion.scene_points``) and ``T_world_camera``, the rays of the scene cells that
    may hide a part of the object behind an occluder join the back points
    (``occlusion.extension_points``; counts["occlusion_points"])."""
    filt, kept, cand = filtered_candidates(points_world, params, stats, camera_world)
    counts = stats["counts"]
    clock = StageClock(stats)
    if len(cand) < 4:
        V, T = box_fallback(kept, params, "%d object points" % len(cand), stats)
        return MeshResult(vertices_world=V, triangles=T, stats=stats)
    range_m = median_range(kept, camera_world)
    fast_info: Dict[str, Any] = {}
    V_fast, T_fast = conservative_hull(cand, params, filt.support, fast_info, range_m=range_m)
    clock.lap("visible_hull")
    if fast_info.get("fallback"):  # planar / degenerate: the fast path's box, as it would be
        stats.update(fast_info)
        return MeshResult(vertices_world=V_fast, triangles=T_fast, stats=stats)
    info: Dict[str, Any] = {"fast_volume_m3": None}
    back = completion.completion_points(kept, V_fast, camera_world, filt.support, params, info)
    counts["back_points"] = int(len(back))
    clock.lap("back_points")
    if scene_camera is not None and T_world_camera is not None:
        from safe_teleop.meshing.occlusion import extension_points

        ext = extension_points(kept, T_world_camera, scene_camera, filt.support, params, info)
        counts["occlusion_points"] = int(len(ext))
        if len(ext):
            back = np.vstack([back, ext])
        clock.lap("occlusion")
    # the visible part keeps the fast path's scale and margin; the occluded part is the
    # prior's (not scaled again), extended down to the support plane like the fast hull
    back, _ = extend_to_support(back, filt.support, params)
    both = np.vstack([V_fast, back])
    V, T = hull.convex_hull(both[hull.vertex_candidates(both)])
    V, T = hull.limit_triangles(V, T, params.max_triangles)
    stats["extended_to_support"] = bool(fast_info.get("extended_to_support", False))
    stats["margin_m"] = fast_info.get("margin_m", 0.0)
    clock.lap("completed_hull")
    info["fast_volume_m3"] = mesh_volume(V_fast, T_fast)
    stats["completion"] = info
    view = ViewHulls(camera_world=np.asarray(camera_world, float).copy(), visible=V_fast,
                     completed=V, support=filt.support, range_m=range_m, points=cand)
    return MeshResult(vertices_world=V, triangles=T, stats=stats, view=view)
