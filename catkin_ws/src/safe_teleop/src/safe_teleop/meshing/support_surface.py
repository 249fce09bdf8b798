"""The support surface: the table (or shelf) top the objects stand on, found in the head cloud.

Nobody names the table, yet the hands work a few centimetres above it. ``detect_support``
finds the dominant near-horizontal plane in the head camera's cloud (world frame) inside the
working volume, and ``support_mesh`` turns it into a thin slab (the plane's inlier footprint,
convex, ``thickness_m`` deep below the surface) that goes to the controller as the obstacle
``SUPPORT_ID`` with its own, smaller safety distance (bridge.yaml
``obstacle_d_safety_m: {support_surface: 0.01}``). The slab's top is the measured surface (no
inflation upwards), so an object standing on it can still be grasped: the hand may come within
that safety distance of the surface.

Furniture above it (a shelf: a board over the support surface, a back panel behind it) is
found in the same cloud by ``detect_furniture`` and becomes the support-like obstacles
``support_board`` and ``support_back`` (same small safety distance). The head camera sees
only the board's front edge (it looks down from under or just above it) and the lower part of
the panel, so both are extended by a shelf prior: the board runs from its seen front edge back
over the whole support footprint, the panel from the surface up to the board (documented in
docs/sim.md, "The support surface and the furniture").

Frames: world (z up), metres. Pure numpy/scipy: no ROS here (support_surface_node publishes it).
"""

import math
from dataclasses import dataclass
from typing import Dict, Optional, Sequence, Tuple

import numpy as np

from safe_teleop.errors import BadInput

SUPPORT_ID = "support_surface"
# names an operator uses for the support surface ("you may touch the table")
SUPPORT_NAMES = ("table", "shelf", "support_surface", "support surface")
BOARD_ID = "support_board"  # a shelf board over the support surface
BACK_ID = "support_back"  # a back panel behind it
FURNITURE_IDS = (BOARD_ID, BACK_ID)
# every support-like obstacle: switched on and off together ("you may touch the table/shelf")
SUPPORT_IDS = (SUPPORT_ID,) + FURNITURE_IDS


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


@dataclass
class FurnitureParams:
    """Furniture (shelf board, back panel) detection settings (metres; robot base frame)."""

    overhead_min_m: float = 0.30  # points this far above the surface are overhead structure
    overhead_max_m: float = 0.90  # ... up to this far
    min_points: int = 200  # fewer points: no board / no panel
    board_min_span_m: float = 0.15  # a board's seen edge is at least this wide (y), m
    back_margin_m: float = 0.04  # a panel stands this close to the footprint's far edge, or beyond
    back_above_m: float = 0.02  # panel points are this far above the surface, m
    back_min_span_m: float = 0.30  # a panel is seen at least this wide (y), m
    back_depth_m: float = 0.015  # the panel's seen face has at most this spread in x, m
    back_max_gap_bins: int = 4  # gaps (2 cm bins) bridged: objects standing in front of it
    min_thickness_m: float = 0.03  # a slab is at least this thick, m
    no_board_height_m: float = 0.5  # a panel with no board over it: this high above the surface


def _longest_run_m(ys: np.ndarray, zs: Optional[np.ndarray] = None, bin_m: float = 0.02,
                   min_count: int = 3, min_rise_m: float = 0.0, max_gap: int = 0) -> float:
    """Length (m) of the longest run of consecutive ``bin_m`` bins along y that each hold at
    least ``min_count`` points (spanning at least ``min_rise_m`` in z when given: an upright
    face, not a top face), gaps of up to ``max_gap`` bins bridged (objects standing in front):
    one continuous surface, not objects side by side."""
    if len(ys) == 0:
        return 0.0
    idx = np.floor((ys - ys.min()) / bin_m).astype(int)
    counts = np.bincount(idx)
    good = counts >= min_count
    if zs is not None and min_rise_m > 0:
        lo = np.full(len(counts), np.inf)
        hi = np.full(len(counts), -np.inf)
        np.minimum.at(lo, idx, zs)
        np.maximum.at(hi, idx, zs)
        good &= (hi - lo) >= min_rise_m
    best, start, gap = 0, None, 0
    for i, g in enumerate(good):
        if g:
            start = i if start is None else start
            gap = 0
            best = max(best, i - start + 1)
        elif start is not None:
            gap += 1
            if gap > max_gap:
                start, gap = None, 0
    return best * bin_m


def _to_local(xy: np.ndarray, base_xy_yaw: Sequence[float]) -> np.ndarray:
    bx, by, yaw = (float(v) for v in base_xy_yaw)
    c, s = math.cos(yaw), math.sin(yaw)
    dx, dy = xy[:, 0] - bx, xy[:, 1] - by
    return np.column_stack([c * dx + s * dy, -s * dx + c * dy])


def box_mesh(lo: Sequence[float], hi: Sequence[float],
             base_xy_yaw: Sequence[float] = (0.0, 0.0, 0.0)) -> Tuple[np.ndarray, np.ndarray]:
    """A closed box, axis-aligned in the robot base frame from ``lo`` to ``hi`` (x, y, z; m),
    as world-frame vertices (8 x 3) and outward triangles (12 x 3)."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    if not np.all(hi > lo):
        raise BadInput("furniture box: hi must exceed lo, got %s .. %s" % (lo, hi))
    corners = np.array([[x, y, z] for z in (lo[2], hi[2]) for y in (lo[1], hi[1])
                        for x in (lo[0], hi[0])])
    bx, by, yaw = (float(v) for v in base_xy_yaw)
    c, s = math.cos(yaw), math.sin(yaw)
    world = np.column_stack([bx + c * corners[:, 0] - s * corners[:, 1],
                             by + s * corners[:, 0] + c * corners[:, 1], corners[:, 2]])
    # vertex index = x + 2 y + 4 z (bits)
    tris = np.array([(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6),  # bottom (-z), top (+z)
                     (0, 1, 4), (1, 5, 4), (2, 6, 3), (3, 6, 7),  # -y, +y
                     (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)], dtype=np.int64)  # -x, +x
    return world, tris


def detect_furniture(points_world: np.ndarray, surface: SupportSurface,
                     params: Optional[FurnitureParams] = None,
                     base_xy_yaw: Sequence[float] = (0.0, 0.0, 0.0),
                     support_params: Optional[SupportParams] = None
                     ) -> Dict[str, Tuple[np.ndarray, np.ndarray]]:
    """Shelf parts over and behind ``surface`` in a cloud (N x 3, world, NaN allowed):
    ``{BOARD_ID: mesh, BACK_ID: mesh}`` for those found (meshes: world vertices, triangles).

    * board: at least ``min_points`` points ``overhead_min_m``..``overhead_max_m`` above the
      surface, over its footprint, seen at least ``board_min_span_m`` wide; the slab spans the
      seen points' heights (at least ``min_thickness_m``) and, in x, from the nearest seen point
      to the footprint's (or the panel's) far edge, in y the footprint's and the seen width
      ("wide": one continuous run of 2 cm bins along y, not objects side by side);
    * back panel: at least ``min_points`` points above the surface (by ``back_above_m``, under
      the board) within ``back_margin_m`` of the footprint's far edge or beyond it, one face
      (x spread <= ``back_depth_m``) seen at least ``back_min_span_m`` wide (gaps of up to
      ``back_max_gap_bins`` 2 cm bins bridged: objects in front of it); the slab goes from
      the surface up to the board (or ``no_board_height_m``), ``min_thickness_m`` deep behind
      the seen face.
    Objects standing on the surface are neither: they are lower than the board and in front
    of the panel. Axis-aligned in the robot's base frame (the robot faces the furniture)."""
    prm = params or FurnitureParams()
    sprm = support_params or SupportParams()
    pts = np.asarray(points_world, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise BadInput("furniture: expected N x 3 points, got shape %s" % (pts.shape,))
    pts = pts[np.all(np.isfinite(pts), axis=1)]
    out: Dict[str, Tuple[np.ndarray, np.ndarray]] = {}
    if len(pts) < prm.min_points:
        return out
    local_xy = _to_local(pts[:, :2], base_xy_yaw)
    foot = _to_local(surface.footprint, base_xy_yaw)
    fx1 = float(foot[:, 0].max())
    fy0, fy1 = float(foot[:, 1].min()), float(foot[:, 1].max())
    n = surface.normal
    height = -(surface.offset + n[0] * pts[:, 0] + n[1] * pts[:, 1]) / n[2]
    above = pts[:, 2] - height  # height over the support plane, m
    inside_y = (local_xy[:, 1] >= fy0 - 0.05) & (local_xy[:, 1] <= fy1 + 0.05)
    in_x = (local_xy[:, 0] >= sprm.x_range_m[0]) & (local_xy[:, 0] <= fx1 + 0.10)
    z_surface = surface.height_m
    # the back panel: one face at (or beyond) the footprint's far edge
    back = None
    cand = in_x & inside_y & (above > prm.back_above_m) & (above < prm.overhead_min_m) \
        & (local_xy[:, 0] >= fx1 - prm.back_margin_m)
    if int(cand.sum()) >= prm.min_points:
        xs = local_xy[cand, 0]
        x_face = float(np.quantile(xs, 0.05))
        face = cand & (np.abs(local_xy[:, 0] - x_face) <= prm.back_depth_m)
        ys = local_xy[face, 1]
        run = _longest_run_m(ys, max_gap=prm.back_max_gap_bins)
        if int(face.sum()) >= prm.min_points and run >= prm.back_min_span_m:
            back = (x_face, min(float(ys.min()), fy0), max(float(ys.max()), fy1),
                    float(pts[face, 2].max()))
    # the board: overhead structure over the footprint
    board = None
    x_far = fx1 if back is None else max(fx1, back[0] + prm.min_thickness_m)
    cand = inside_y & (local_xy[:, 0] >= sprm.x_range_m[0]) & (local_xy[:, 0] <= x_far) \
        & (above >= prm.overhead_min_m) & (above <= prm.overhead_max_m)
    if int(cand.sum()) >= prm.min_points:
        ys = local_xy[cand, 1]
        if _longest_run_m(ys) >= prm.board_min_span_m:
            z0 = float(np.quantile(pts[cand, 2], 0.02))
            z1 = max(float(pts[cand, 2].max()), z0 + prm.min_thickness_m)
            x0 = float(np.quantile(local_xy[cand, 0], 0.02))
            board = (x0, x_far, min(float(ys.min()), fy0), max(float(ys.max()), fy1), z0, z1)
    if board is not None:
        x0, x1, y0, y1, z0, z1 = board
        out[BOARD_ID] = box_mesh((x0, y0, z0), (max(x1, x0 + prm.min_thickness_m), y1, z1),
                                 base_xy_yaw)
    if back is not None:
        x_face, y0, y1, z_seen = back
        top = board[4] if board is not None else max(z_seen, z_surface + prm.no_board_height_m)
        out[BACK_ID] = box_mesh((x_face, y0, z_surface),
                                (x_face + prm.min_thickness_m, y1, max(top, z_surface + 0.05)),
                                base_xy_yaw)
    return out
