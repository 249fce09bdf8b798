"""Mask-leakage filters: flying pixels, sensor speckle and the band of the supporting surface.

A segmented RGB-D object cloud carries more than the object:

* flying pixels at depth edges, strung out along the viewing rays between the object and
  what is behind it: sparse in 3-D, so they fail a local density test on a fine voxel grid;
* speckle noise and small clumps (other objects' edges): they form small connected
  components, away from the object's component on a coarser grid;
* the density test also takes the object's sparse rim (surfaces seen edge-on), so the kept
  cells are grown back by ``regrow_steps`` occupied neighbour cells (a few mm of curtain);
* a band of the table the object stands on: a horizontal plane at the bottom of the cloud,
  found by RANSAC restricted to near-horizontal planes with (almost) nothing below them.

All of it runs on voxel cells, not on points, so the cost hardly grows with the cloud size.
Points are in the world frame (metres, z up). The result is a mask over the input points plus
the support plane, so that the hull can be extended down to it (the object rests on it).
"""

import dataclasses
import math
from typing import Any, Dict, Optional

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from safe_teleop.errors import BadInput
from safe_teleop.meshing.params import MesherParams
from safe_teleop.meshing.voxels import VoxelGrid


@dataclasses.dataclass
class SupportPlane:
    """A plane n . x + d = 0 in the world frame, n a unit vector pointing up (metres);
    floor_m (<= 0): where the surface surely is, as a signed distance from the plane."""

    normal: np.ndarray
    offset: float
    floor_m: float = 0.0

    def signed_distance(self, points: np.ndarray) -> np.ndarray:
        return points @ self.normal + self.offset

    def project(self, points: np.ndarray) -> np.ndarray:
        return points - np.outer(self.signed_distance(points), self.normal)


@dataclasses.dataclass
class FilterResult:
    """Which input points are the object, and why the others were dropped.

    keep: (N,) bool over the input points; voxel_keep: (M,) bool over ``grid`` cells;
    support: the supporting plane the object rests on, or None; counts: cells per stage.
    """

    keep: np.ndarray
    grid: VoxelGrid
    voxel_keep: np.ndarray
    support: Optional[SupportPlane]
    counts: Dict[str, Any]


def density_mask(grid: VoxelGrid, params: MesherParams) -> np.ndarray:
    """Cells with enough occupied neighbours: drops flying pixels and isolated speckle."""
    n = grid.neighbour_counts()
    threshold = max(float(params.density_min_neighbors), params.density_rel * float(np.median(n)))
    return n >= threshold


def component_mask(points: np.ndarray, grid: VoxelGrid, keep: np.ndarray,
                   params: MesherParams, camera_world: Optional[np.ndarray] = None
                   ) -> np.ndarray:
    """Cells of the object's connected components, connectivity being 26-neighbourhood on a
    grid of edge cluster_voxel_m.

    The largest component (by points) is the object. Another one with at least
    cluster_join_min_frac of its points is kept when it lies within cluster_join_m of it,
    or, given the camera position, when its nearest cell is no farther from the camera than
    cluster_join_depth_m beyond the object's farthest cell: a face of the same object cut
    off by an occlusion. Small clumps go (speckle, remnants of flying pixels), and so does
    the background seen past the object's silhouette. Without a camera position,
    components with at least cluster_keep_frac of the object's points are kept too.
    """
    idx = np.flatnonzero(keep)
    if len(idx) == 0:
        return keep
    coarse = VoxelGrid(grid.centers[idx], params.cluster_voxel_m)
    m = len(coarse)
    i, j = coarse.neighbour_pairs()
    graph = coo_matrix((np.ones(len(i), dtype=np.int8), (i, j)), shape=(m, m))
    n_comp, label = connected_components(graph, directed=False)
    # component size in points
    weight = np.bincount(label[coarse.inverse], weights=grid.counts[idx], minlength=n_comp)
    main = int(np.argmax(weight))
    big = np.zeros(n_comp, dtype=bool)
    big[main] = True
    if camera_world is None:
        big |= weight >= params.cluster_keep_frac * weight[main]
    candidates = np.flatnonzero(~big & (weight >= params.cluster_join_min_frac * weight[main]))
    if len(candidates):
        from scipy.spatial import cKDTree

        tree = cKDTree(coarse.centers[label == main])
        if camera_world is not None:
            ranges = np.linalg.norm(coarse.centers - camera_world, axis=1)
            farthest = ranges[label == main].max()
        for comp in candidates:
            gap, _ = tree.query(coarse.centers[label == comp], k=1,
                                distance_upper_bound=params.cluster_join_m)
            join = bool(np.isfinite(gap).any())
            if not join and camera_world is not None:
                join = bool(ranges[label == comp].min()
                            <= farthest + params.cluster_join_depth_m)
            big[comp] = join
    out = np.zeros_like(keep)
    out[idx[big[label[coarse.inverse]]]] = True
    return out


def _fit_plane(points: np.ndarray) -> np.ndarray:
    """Least-squares unit normal (pointing up) of (K, 3) points."""
    _, _, vt = np.linalg.svd(points - points.mean(axis=0), full_matrices=False)
    return vt[2] * (1.0 if vt[2][2] >= 0 else -1.0)


def find_support_plane(centroids: np.ndarray, params: MesherParams) -> Optional[SupportPlane]:
    """The lowest well-supported near-horizontal plane under the cloud, or None.

    RANSAC over 3-cell samples drawn from the lowest 30 % of the cells, restricted to planes
    tilted at most support_max_tilt_deg from horizontal, plus 32 level planes over that
    height range; a plane qualifies when its band
    (|distance| <= support_band_m) holds between support_min_frac and support_max_frac of
    the cells and the cells below the band are at most support_max_below_ratio times as many
    as those in it (noise of a table band, not the cap of an object cut through its belly).
    The best has the most band cells; it is refined by least squares on the lower part of its
    band, and its floor is put at the 5 % quantile of the band cells' heights.
    """
    m_all = len(centroids)
    if m_all < 40:  # too few cells to tell a table from the object's own faces
        return None
    rng = np.random.default_rng(params.ransac_seed)
    # score on at most 3000 cells: fractions are what count
    cells = centroids if m_all <= 3000 else centroids[rng.choice(m_all, 3000, replace=False)]
    m = len(cells)
    z = cells[:, 2]
    pool = np.flatnonzero(z <= np.quantile(z, 0.3))
    if len(pool) < 3:
        return None
    samples = pool[rng.integers(0, len(pool), size=(params.support_ransac_iters, 3))]
    a, b, c = (cells[samples[:, k]] for k in range(3))
    normal = np.cross(b - a, c - a)
    norm = np.linalg.norm(normal, axis=1)
    ok = norm > 1e-12
    normal = normal[ok] / norm[ok, None]
    a = a[ok]
    normal *= np.where(normal[:, 2:3] < 0, -1.0, 1.0)  # point up
    cos_tilt = math.cos(math.radians(params.support_max_tilt_deg))
    horizontal = normal[:, 2] >= cos_tilt
    # and exactly level planes at heights spread over the lowest 30 % (a level table)
    levels = np.linspace(z.min(), np.quantile(z, 0.3), 32)
    normal = np.vstack([normal[horizontal], np.tile([0.0, 0.0, 1.0], (len(levels), 1))])
    offset = np.concatenate([-np.einsum("ij,ij->i", normal[:horizontal.sum()], a[horizontal]),
                             -levels])
    band = params.support_band_m
    dist = cells @ normal.T + offset  # (m, H)
    inliers = (np.abs(dist) <= band).sum(axis=0)
    below = (dist < -band).sum(axis=0)
    valid = ((inliers >= max(12, params.support_min_frac * m))
             & (inliers <= params.support_max_frac * m)
             & (below <= params.support_max_below_ratio * inliers))
    if not valid.any():
        return None
    best = int(np.argmax(np.where(valid, inliers, -1)))
    n, d = normal[best], float(offset[best])
    for half in (band, 0.5 * band):  # refine on the lower part of the band, twice
        dist_now = cells @ n + d
        sel = cells[(dist_now >= -band) & (dist_now <= half)]
        if len(sel) < 3:
            break
        n_new = _fit_plane(sel)
        d_new = float(-n_new @ sel.mean(axis=0))
        dist_new = cells @ n_new + d_new
        if (n_new[2] < cos_tilt or (dist_new < -band).sum()
                > params.support_max_below_ratio * (np.abs(dist_new) <= band).sum()):
            break  # keep the last plane that still qualifies
        n, d = n_new, d_new
    # the floor: below nearly all of the band's cells (the table's noise spreads both ways,
    # the object's own cells only lie above it)
    dist_now = cells @ n + d
    floor = float(np.quantile(dist_now[np.abs(dist_now) <= band], 0.05))
    return SupportPlane(normal=n, offset=float(d), floor_m=min(0.0, floor))


def filter_leakage(points_world: np.ndarray, params: MesherParams,
                   camera_world: Optional[np.ndarray] = None) -> FilterResult:
    """Run the leakage filters on (N, 3) world-frame points; see the module docstring.

    camera_world: the camera's position in the world frame (m), used to tell an occluded
    part of the object (same range) from the background (farther)."""
    grid = VoxelGrid(points_world, params.filter_voxel_m)
    # a sparse cloud (few points, far away, grazing views) is coarsened until its cells have
    # neighbours and hold a few points each, at most twice: uniform noise stays isolated at
    # 4 voxels and is still rejected
    for _ in range(params.filter_coarsen_steps):
        if not params.filters_enabled or (
                np.median(grid.neighbour_counts()) >= params.density_min_neighbors
                and len(points_world) >= params.filter_min_points_per_voxel * len(grid)):
            break
        grid = VoxelGrid(points_world, 2.0 * grid.size_m)
    counts: Dict[str, Any] = {"voxels": len(grid), "filter_voxel_m": grid.size_m}
    if not params.filters_enabled:
        keep_cells = np.ones(len(grid), dtype=bool)
        return FilterResult(np.ones(len(points_world), dtype=bool), grid, keep_cells, None,
                            counts)
    # too few points to tell stray ones from a sparse surface: keep them all
    sparse = len(points_world) < params.filter_min_points
    keep_cells = np.ones(len(grid), dtype=bool) if sparse else density_mask(grid, params)
    counts["voxels_dense"] = int(keep_cells.sum())
    # the band first: a table band behind the object would otherwise join it, and the
    # flying pixels that reach down to it would be grown back
    allowed = np.ones(len(grid), dtype=bool)
    support = None
    if params.support_enabled and keep_cells.any():
        support = find_support_plane(grid.centroids[keep_cells], params)
        if support is not None:
            allowed = support.signed_distance(grid.centroids) > params.support_band_m
            # an object (nearly) as flat as the band: keep it whole, forget the plane
            if (keep_cells & allowed).sum() < max(4, 0.2 * keep_cells.sum()):
                support, allowed = None, np.ones(len(grid), dtype=bool)
    keep_cells &= allowed
    counts["voxels_above_support"] = int(keep_cells.sum())
    if not sparse:
        keep_cells = component_mask(points_world, grid, keep_cells, params, camera_world)
    counts["voxels_component"] = int(keep_cells.sum())
    if params.regrow_steps > 0 and keep_cells.any() and not sparse:
        keep_cells = grid.dilate(keep_cells, params.regrow_steps, allowed)
        counts["voxels_regrown"] = int(keep_cells.sum())
    counts["support_plane"] = (None if support is None else
                               [float(v) for v in support.normal] + [support.offset])
    return FilterResult(keep_cells[grid.inverse], grid, keep_cells, support, counts)


def require_object(filt: FilterResult, params: MesherParams) -> None:
    """Raise BadInput when the filters kept less than min_kept_frac of the points: the cloud
    is noise (or a segmentation of nothing), not an object with a few stray points."""
    n = len(filt.keep)
    kept = int(np.count_nonzero(filt.keep))
    if kept == 0 or kept < params.min_kept_frac * n:
        raise BadInput("no object surface in the cloud: only %d of %d points lie on a "
                       "dense surface, the rest are isolated (noise or flying pixels)"
                       % (kept, n))
