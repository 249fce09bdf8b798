"""From the points an obstacle must contain to the final conservative convex mesh.

Shared by both pipelines: hull of the points (extended down to the support plane when the
object rests on it), uniform scale about the centroid, optional outward margin, triangle
budget; or the inflated oriented box when the points span no usable volume.
"""

from typing import Any, Dict, Optional, Tuple

import numpy as np

from safe_teleop.meshing import fallback, hull
from safe_teleop.meshing.filters import SupportPlane
from safe_teleop.meshing.params import MesherParams


def extend_to_support(vertices: np.ndarray, support: Optional[SupportPlane],
                      params: MesherParams) -> Tuple[np.ndarray, bool]:
    """Add the projections of ``vertices`` onto the support plane when the object rests on
    it (its lowest point within 4 band widths), at the plane's floor less
    support_extend_below_m: nothing fits between an object and its table, and the band
    removal took the object's bottom with it."""
    if support is None or not params.support_extend or len(vertices) == 0:
        return vertices, False
    dist = support.signed_distance(vertices)
    if dist.min() > 4.0 * params.support_band_m:
        return vertices, False
    below = support.project(vertices) + (support.floor_m - params.support_extend_below_m) \
        * support.normal
    return np.vstack([vertices, below]), True


def box_fallback(points: np.ndarray, params: MesherParams, reason: str,
                 info: Dict[str, Any]) -> Tuple[np.ndarray, np.ndarray]:
    """The inflated oriented box of ``points``; records the reason in ``info``."""
    info["fallback"] = True
    info["fallback_reason"] = reason
    return fallback.oriented_box(points, params.fallback_margin_m, params.fallback_min_extent_m)


def conservative_hull(points: np.ndarray, params: MesherParams,
                      support: Optional[SupportPlane], info: Dict[str, Any],
                      fallback_points: Optional[np.ndarray] = None,
                      range_m: float = 0.0) -> Tuple[np.ndarray, np.ndarray]:
    """(V, 3), (T, 3): a convex mesh containing ``points`` (world frame, m).

    ``fallback_points`` (default ``points``): what the fallback box must contain.
    ``range_m``: the object's distance from the camera (m); the faces move out by margin_m
    plus rim_margin_px pixel footprints at that range.
    ``info`` receives: fallback, fallback_reason, extended_to_support, hull_triangles_raw.
    """
    info.setdefault("fallback", False)
    info.setdefault("fallback_reason", "")
    if fallback_points is None:
        fallback_points = points
    if len(points) < max(4, params.min_points):
        return box_fallback(fallback_points, params, "only %d points" % len(points), info)
    try:
        V, T = hull.convex_hull(points)
        V, extended = extend_to_support(V, support, params)
        info["extended_to_support"] = extended
        if extended:
            V, T = hull.convex_hull(V)
    except hull.HullError as exc:
        return box_fallback(fallback_points, params, str(exc), info)
    width = hull.min_width(V)
    if width < params.min_thickness_m:
        return box_fallback(fallback_points, params, "points span %.4f m along their thinnest axis "
                            "(< min_thickness_m=%.3f): planar or collinear"
                            % (width, params.min_thickness_m), info)
    info["hull_triangles_raw"] = int(len(T))
    center = V.mean(axis=0)
    if params.scale != 1.0:
        V = hull.scale_about(V, center, params.scale)
    margin = params.margin_m + params.rim_margin_px * params.pixel_angle_rad * range_m
    info["margin_m"] = margin
    if margin > 0.0:
        V, T = hull.offset_outward(V, margin)
    V, T = hull.limit_triangles(V, T, params.max_triangles)
    return V, T


def median_range(points: np.ndarray, camera_world: Optional[np.ndarray]) -> float:
    """Median distance (m) of the points from the camera (0 when it is not known)."""
    if camera_world is None or len(points) == 0:
        return 0.0
    sample = points[:: max(1, len(points) // 2000)]
    return float(np.median(np.linalg.norm(sample - camera_world, axis=1)))
