"""``mesh_object``: one segmented object cloud -> a conservative convex obstacle (world frame)."""

import time
from typing import Optional

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.meshing import pipeline_complete, pipeline_fast, pipeline_paper
from safe_teleop.meshing.blas import single_threaded
from safe_teleop.meshing.obstacle import box_fallback
from safe_teleop.meshing.params import PIPELINES, MesherParams
from safe_teleop.meshing.result import MeshResult, StageClock, mesh_volume
from safe_teleop.meshing.validation import check_transform, finite_points, to_world
from safe_teleop.meshing.voxels import column_bounds

DEFAULT_PIPELINE = "fast"


def mesh_object(points_camera: np.ndarray, T_world_camera: np.ndarray,
                params: Optional[MesherParams] = None,
                pipeline: str = DEFAULT_PIPELINE,
                scene_camera: Optional[np.ndarray] = None) -> MeshResult:
    """Turn the points of one object into a closed convex mesh that contains them.

    points_camera: (N, 3) points in the camera frame (m); NaN/inf rows are dropped.
    T_world_camera: (4, 4) rigid transform taking camera-frame points to the world frame.
    params: MesherParams (defaults: the paper's values + the leakage filters).
    stats["seconds"] is wall time, stats["cpu_seconds"] the process CPU time (all threads).
    pipeline: "fast" (filters + exact hull), "paper" (filters + Poisson pipeline) or
    "complete" (the fast hull plus the occluded space behind it along the camera rays: the
    whole object from one view; T_world_camera must be the real camera pose, since the rays
    start at its origin).
    scene_camera: optional, the whole depth image of the same view as camera-frame points,
    organized (H, W, 3) or flat (M, 3), NaN where nothing was measured. With "complete", the
    part of the object that may hide behind a nearer pixel (an occluder) or beyond the image
    is added too (``occlusion``); the other pipelines ignore it.

    Returns a MeshResult in the world frame. Fewer than params.min_points finite points, a
    planar or collinear set, or a failing reconstruction (any exception inside a pipeline
    other than BadInput) give the inflated oriented box
    (stats["fallback"] is True, stats["fallback_reason"] says why). Raises BadInput for an
    unusable input: wrong shape or dtype, empty, no finite point, a bad transform, a cloud
    wider than max_extent_m, or nothing but isolated points (noise).
    """
    with single_threaded():
        return _mesh_object(points_camera, T_world_camera, params, pipeline, scene_camera)


def _mesh_object(points_camera: np.ndarray, T_world_camera: np.ndarray,
                 params: Optional[MesherParams], pipeline: str,
                 scene_camera: Optional[np.ndarray] = None) -> MeshResult:
    t_start = time.perf_counter()
    cpu_start = time.process_time()
    if pipeline not in PIPELINES:
        raise BadInput("unknown pipeline %r; choose one of %s" % (pipeline, ", ".join(PIPELINES)))
    params = (params or MesherParams()).validate()
    T = check_transform(T_world_camera)
    P_cam, n_dropped = finite_points(points_camera, params.max_points)
    stats = {"pipeline": pipeline, "fallback": False, "fallback_reason": "",
             "stages": {}, "counts": {"input": int(len(P_cam) + n_dropped),
                                      "non_finite_dropped": n_dropped, "finite": len(P_cam)}}
    clock = StageClock(stats)
    P_world = to_world(P_cam, T)
    low, high = column_bounds(P_world)
    extent = float((high - low).max())
    if extent > params.max_extent_m:
        raise BadInput("cloud spans %.1f m, more than max_extent_m=%.1f: not one object"
                       % (extent, params.max_extent_m))
    clock.lap("to_world")
    spread = _second_extent(P_world)
    if len(P_world) < params.min_points:
        V, Tri = box_fallback(P_world, params, "only %d finite points (< min_points=%d)"
                              % (len(P_world), params.min_points), stats)
        result = MeshResult(vertices_world=V, triangles=Tri, stats=stats)
    elif spread < params.min_thickness_m:
        V, Tri = box_fallback(P_world, params, "points collinear or coincident (second "
                              "principal extent %.4f m)" % spread, stats)
        result = MeshResult(vertices_world=V, triangles=Tri, stats=stats)
    else:
        try:
            if pipeline == "fast":
                result = pipeline_fast.run(P_world, params, stats, T[:3, 3])
            elif pipeline == "complete":
                scene = None
                if scene_camera is not None:
                    from safe_teleop.meshing.occlusion import scene_points

                    try:
                        scene = scene_points(scene_camera, params.occlusion_scene_points)
                    except ValueError as exc:
                        raise BadInput(str(exc)) from None
                result = pipeline_complete.run(P_world, params, stats, T[:3, 3],
                                               T_world_camera=T, scene_camera=scene)
            else:
                result = pipeline_paper.run(P_cam, P_world, T, params, stats)
        except BadInput:
            raise
        except Exception as exc:  # a numerical failure deep in Qhull or Open3D: the safe box
            V, Tri = box_fallback(P_world, params, "%s pipeline failed: %s: %s"
                                  % (pipeline, type(exc).__name__, exc), stats)
            result = MeshResult(vertices_world=V, triangles=Tri, stats=stats)
    if not np.isfinite(result.vertices_world).all():  # never hand out NaN
        V, Tri = box_fallback(P_world, params, "non-finite hull vertices", stats)
        result = MeshResult(vertices_world=V, triangles=Tri, stats=stats)
    result.vertices_world = np.ascontiguousarray(result.vertices_world, dtype=np.float64)
    result.triangles = np.ascontiguousarray(result.triangles, dtype=np.int32)
    stats["vertices"] = int(len(result.vertices_world))
    stats["triangles"] = int(len(result.triangles))
    stats["volume_m3"] = mesh_volume(result.vertices_world, result.triangles)
    stats["seconds"] = time.perf_counter() - t_start
    stats["cpu_seconds"] = time.process_time() - cpu_start
    return result


def _second_extent(points: np.ndarray) -> float:
    """Extent (m) of the points along their second principal axis: ~0 when collinear."""
    sample = points[:: max(1, len(points) // 5000)]
    centered = sample - sample.mean(axis=0)
    _, vecs = np.linalg.eigh(centered.T @ centered)
    proj = centered @ vecs[:, 1]  # eigh sorts ascending: column 1 is the middle axis
    return float(proj.max() - proj.min())


def mesh_views(views, params: Optional[MesherParams] = None) -> MeshResult:
    """Fuse several views of one unmoved object into one world-frame obstacle.

    views: a sequence of (points_camera (N, 3), T_world_camera (4, 4)) pairs, or of
    ``fusion.ViewHulls`` from earlier ``mesh_object(..., pipeline="complete").view``.
    Each cloud is meshed with the pipeline "complete"; the completions are intersected (the
    free space seen from each view carves the others' occluded space) and joined with every
    view's visible hull (``fusion.fuse``). A view whose cloud gives a fallback box joins by
    its box (which it must contain; it carves nothing). Raises BadInput as mesh_object does.
    """
    from safe_teleop.meshing.fusion import ViewHulls, fuse

    params = (params or MesherParams()).validate()
    t0 = time.perf_counter()
    hulls = []
    for item in views:
        if isinstance(item, ViewHulls):
            hulls.append(item)
            continue
        points, T = item
        res = mesh_object(points, T, params, pipeline="complete")
        hulls.append(res.view if res.view is not None else ViewHulls(
            camera_world=np.asarray(T, float)[:3, 3], visible=res.vertices_world,
            completed=None))
    if not hulls:
        raise BadInput("mesh_views: no view")
    with single_threaded():
        result = fuse(hulls, params)
    result.stats["seconds"] = time.perf_counter() - t0
    return result
