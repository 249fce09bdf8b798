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
                      params: MesherParams, triangles: Optional[np.ndarray] = None
                      ) -> Tuple[np.ndarray, bool]:
    """Add the projections of ``vertices`` onto the support plane when the object rests on
    it (its lowest point within 4 band widths), at the plane's floor less
    support_extend_below_m: nothing fits between an object and its table, and the band
    removal took the object's bottom with it.

    ``triangles``: when given, the outward triangles of the hull whose vertices are
    ``vertices``; then only the points that can be vertices of the extended hull are
    returned (``_extension_vertices``): the same hull from fewer points."""
    if support is None or not params.support_extend or len(vertices) == 0:
        return vertices, False
    dist = support.signed_distance(vertices)
    if dist.min() > 4.0 * params.support_band_m:
        return vertices, False
    floor = support.floor_m - params.support_extend_below_m
    below = support.project(vertices) + floor * support.normal
    if triangles is not None and len(triangles) >= 4 and dist.min() > floor:
        keep_top, keep_below = _extension_vertices(vertices, triangles, support.normal,
                                                   dist - floor)
        return np.vstack([vertices[keep_top], below[keep_below]]), True
    return np.vstack([vertices, below]), True


def _extension_vertices(vertices: np.ndarray, triangles: np.ndarray, up: np.ndarray,
                        height: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """Which vertices v and which of their floor copies b_v = v - height_v up can be
    vertices of the hull of both (every height > 0: the hull lies above the floor).

    With s_f = n_f . up over the outward normals of v's triangles: v is no vertex when
    every s_f < 0 (for any d in its normal cone d . up < 0, so b_v gets d . b_v > d . v);
    b_v lies in the floor plane, a face of the extended hull, and is a vertex only when
    v's shadow is a corner of the shadow of the hull, i.e. some horizontal d lies in v's
    cone, which needs an s_f >= 0 and an s_f <= 0. Slack 1e-6 on the unit normals (a kept
    point that is no vertex only costs Qhull a point)."""
    hi, lo = hull.vertex_normal_extremes(vertices, triangles, up)  # of s_f
    lone = ~np.isfinite(hi)  # on no triangle: nothing known, keep both
    keep_top = (hi > -1e-6) | lone
    keep_below = ((hi > -1e-6) & (lo < 1e-6)) | lone
    return keep_top, keep_below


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
        V, extended = extend_to_support(V, support, params, T)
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
        V, T = hull.offset_outward(V, margin, T)
    V, T = hull.limit_triangles(V, T, params.max_triangles)
    return V, T


def median_range(points: np.ndarray, camera_world: Optional[np.ndarray]) -> float:
    """Median distance (m) of the points from the camera (0 when it is not known)."""
    if camera_world is None or len(points) == 0:
        return 0.0
    sample = points[:: max(1, len(points) // 2000)]
    return float(np.median(np.linalg.norm(sample - camera_world, axis=1)))
