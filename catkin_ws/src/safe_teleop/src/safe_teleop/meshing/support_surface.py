"""The support surface: the table (or shelf) top the objects stand on, found in the head cloud.

Nobody names the table, yet the hands work a few centimetres above it. ``detect_support``
finds the dominant near-horizontal plane in the head camera's cloud (world frame) inside the
working volume, and ``support_mesh`` turns it into a thin slab (the plane's inlier footprint,
convex, ``thickness_m`` deep below the surface) that goes to the controller as the obstacle
``SUPPORT_ID`` with its own, smaller safety distance (bridge.yaml
``obstacle_d_safety_m: {support_surface: 0.01}``). The slab's top is the measured surface (no
inflation upwards), so an object standing on it can still be grasped: the hand may come within
that safety distance of the surface.

Frames: world (z up), metres. Pure numpy/scipy: no ROS here (mesher_node publishes it).
"""

import math
from dataclasses import dataclass
from typing import Optional, Sequence, Tuple

import numpy as np

from safe_teleop.errors import BadInput

SUPPORT_ID = "support_surface"
# names an operator uses for the support surface ("you may touch the table")
SUPPORT_NAMES = ("table", "shelf", "support_surface", "support surface")


@dataclass
class SupportParams:
    """Detection settings (metres, degrees)."""

    x_range_m: Tuple[float, float] = (0.2, 1.6)  # working volume in the robot's base frame
    y_half_m: float = 1.0
    z_range_m: Tuple[float, float] = (0.3, 1.4)  # above the floor, below the head
    bin_m: float = 0.005  # height histogram bin, m
    band_m: float = 0.01  # inliers within this of the plane, m
    max_tilt_deg: float = 10.0
    min_points: int = 300  # fewer inliers: no support surface
    thickness_m: float = 0.05  # depth of the slab below the surface, m
    edge_margin_m: float = 0.0  # grow the footprint by this (m)


@dataclass
class SupportSurface:
    """A plane n . x + d = 0 (n up, world frame) and its inlier footprint (K x 2, convex)."""

    normal: np.ndarray
    offset: float
    height_m: float  # the plane's height at the footprint's centroid, m
    footprint: np.ndarray  # convex polygon (K x 2, world x y), m
    inliers: int


def detect_support(points_world: np.ndarray,
                   params: Optional[SupportParams] = None,
                   base_xy_yaw: Sequence[float] = (0.0, 0.0, 0.0)) -> Optional[SupportSurface]:
    """The dominant near-horizontal plane of a cloud (N x 3, world, NaN allowed), or None.

    The cloud is cut to the working volume (``x_range_m`` ahead of the robot's base, within
    ``y_half_m`` sideways, ``z_range_m`` high); the height histogram's largest peak seeds the
    plane, which is refined by least squares on its band (tilt at most ``max_tilt_deg``).
    """
    prm = params or SupportParams()
    pts = np.asarray(points_world, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise BadInput("support surface: expected N x 3 points, got shape %s" % (pts.shape,))
    pts = pts[np.all(np.isfinite(pts), axis=1)]
    if len(pts) < prm.min_points:
        return None
    bx, by, yaw = (float(v) for v in base_xy_yaw)
    c, s = math.cos(yaw), math.sin(yaw)
    local_x = c * (pts[:, 0] - bx) + s * (pts[:, 1] - by)
    local_y = -s * (pts[:, 0] - bx) + c * (pts[:, 1] - by)
    keep = ((local_x >= prm.x_range_m[0]) & (local_x <= prm.x_range_m[1])
            & (np.abs(local_y) <= prm.y_half_m)
            & (pts[:, 2] >= prm.z_range_m[0]) & (pts[:, 2] <= prm.z_range_m[1]))
    pts = pts[keep]
    if len(pts) < prm.min_points:
        return None
    edges = np.arange(prm.z_range_m[0], prm.z_range_m[1] + prm.bin_m, prm.bin_m)
    hist, edges = np.histogram(pts[:, 2], bins=edges)
    smooth = np.convolve(hist, np.ones(3), mode="same")
    z0 = float(edges[int(np.argmax(smooth))] + prm.bin_m / 2)
    band = pts[np.abs(pts[:, 2] - z0) <= prm.band_m]
    if len(band) < prm.min_points:
        return None
    normal = np.array([0.0, 0.0, 1.0])
    centre = band.mean(axis=0)
    for _ in range(2):
        _, _, vt = np.linalg.svd(band - band.mean(axis=0), full_matrices=False)
        n = vt[2] * (1.0 if vt[2][2] >= 0 else -1.0)
        if n[2] < math.cos(math.radians(prm.max_tilt_deg)):
            break
        normal, centre = n, band.mean(axis=0)
        dist = (pts - centre) @ normal
        band = pts[np.abs(dist) <= prm.band_m]
        if len(band) < prm.min_points:
            return None
    offset = -float(normal @ centre)
    # the surface's top: the upper side of the band (the plane through the band's middle
    # would put half of the measured surface above it)
    dist = band @ normal + offset
    offset -= float(np.quantile(dist, 0.95))
    footprint = _convex_hull_2d(band[:, :2])
    if prm.edge_margin_m > 0:
        centroid = footprint.mean(axis=0)
        vec = footprint - centroid
        norms = np.linalg.norm(vec, axis=1, keepdims=True)
        footprint = footprint + vec / np.maximum(norms, 1e-9) * prm.edge_margin_m
    cxy = footprint.mean(axis=0)
    height = float(-(offset + normal[0] * cxy[0] + normal[1] * cxy[1]) / normal[2])
    return SupportSurface(normal=normal, offset=offset, height_m=height, footprint=footprint,
                          inliers=int(len(band)))


def _convex_hull_2d(xy: np.ndarray) -> np.ndarray:
    """Convex hull (counter-clockwise, K x 2) of 2-D points (monotone chain)."""
    pts = np.unique(np.round(xy, 4), axis=0)
    if len(pts) < 3:
        raise BadInput("support surface: footprint has fewer than 3 distinct points")
    pts = pts[np.lexsort((pts[:, 1], pts[:, 0]))]

    def cross(o, a, b) -> float:
        return float((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]))

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in pts[::-1]:
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def support_mesh(surface: SupportSurface,
                 params: Optional[SupportParams] = None) -> Tuple[np.ndarray, np.ndarray]:
    """The slab under the surface: vertices (2K x 3, world, m) and triangles (M x 3), a closed
    convex mesh whose top face lies on the plane and whose bottom is ``thickness_m`` below."""
    prm = params or SupportParams()
    n, d = surface.normal, surface.offset
    fp = surface.footprint
    z_top = -(d + n[0] * fp[:, 0] + n[1] * fp[:, 1]) / n[2]
    top = np.column_stack([fp, z_top])
    bottom = top - prm.thickness_m * n
    vertices = np.vstack([top, bottom])
    k = len(fp)
    tris = []
    for i in range(1, k - 1):  # top fan (counter-clockwise seen from above: normal up)
        tris.append((0, i, i + 1))
        tris.append((k, k + i + 1, k + i))  # bottom, facing down
    for i in range(k):  # sides, facing out
        j = (i + 1) % k
        tris.append((i, k + i, k + j))
        tris.append((i, k + j, j))
    return vertices, np.array(tris, dtype=np.int64)
