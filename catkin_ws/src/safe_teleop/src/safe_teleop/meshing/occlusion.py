"""Occluder-aware completion: the part of an object hidden behind something nearer.

``completion`` continues the camera rays through the object's *visible* pixels behind it. A
part of the object may also hide behind an *occluder* (another object, a shelf board, a
cabinet side) or lie beyond the image's border: there the object's silhouette ends not
because the object ends, but because something nearer (or nothing measured) is seen. This
module reads the whole depth image of the view (the scene cloud, camera frame) around the
object's silhouette and adds the rays through those pixels to the conservative hull.

Assumptions and bounds (world / camera frame, metres; all in ``MesherParams``):

* the silhouette and the scene are binned on one grid of image coordinates (x/z, y/z of the
  camera frame; cells of ``complete_cell_px`` x the object's median point spacing);
* a scene cell **occludes** where its nearest measured range is nearer, by more than
  ``occlusion_margin_m``, than the object's farthest nearest-range among the silhouette cells
  within ``occlusion_ring_cells`` of it (the leaky mask takes a band of the occluder into the
  object's cloud, so the cell right at the border may be the occluder itself), and it is not
  on the support plane (within ``occlusion_support_m`` of it or below it: the table in front
  of the object is no occluder, nothing hides inside it); a cell with no measured range at
  all (beyond the image border, an invalid depth) may hide the object as well;
* from the silhouette's border cells next to such cells, the hidden part may continue
  through the cells that could hide it (occluding or unmeasured, or measured nearer than the
  far bound below, not on the support plane), up to ``occlusion_extend_m`` (at the object's
  median range) beyond the silhouette: the **size prior** (an object is no larger than that
  beyond what is seen of it); a cell whose measured range lies beyond the far bound shows free
  space along its ray and stops it, as does the support plane (the table seen);
* along the ray of every such cell the object lies between max(the cell's measured range,
  the nearest visible range less ``occlusion_extend_m``) and the **far bound**: the nearest
  visible range plus min(``occlusion_depth_m``, ``complete_max_depth_m``); the far end
  stops at the support plane's floor when the ray goes down into it first
  (``completion.back_points_per_ray``);
* the points at both ends join the completion's back points; their convex hull with the
  visible hull is the obstacle: convex, never smaller than without the scene, and bounded
  by the size prior's cone and the far bound.

Without a scene cloud nothing changes (``mesh_object(..., scene_camera=None)``).
"""

from typing import Any, Dict, Optional

import numpy as np

from safe_teleop.meshing.completion import back_points_per_ray
from safe_teleop.meshing.filters import SupportPlane
from safe_teleop.meshing.params import MesherParams


def idx0_full(shape):
    """(n0, n1) int array of each cell's first grid index."""
    return np.broadcast_to(np.arange(shape[0])[:, None], shape)


def idx1_full(shape):
    """(n0, n1) int array of each cell's second grid index."""
    return np.broadcast_to(np.arange(shape[1])[None, :], shape)


def scene_points(scene_camera: Optional[np.ndarray], max_points: int) -> Optional[np.ndarray]:
    """(M, 3) finite camera-frame points in front of the camera (z > 0) of an organized
    (H, W, 3) or flat (M, 3) scene cloud, evenly thinned to at most ``max_points``; None when
    no scene is given. Raises ValueError on a wrong shape."""
    if scene_camera is None:
        return None
    s = np.asarray(scene_camera, dtype=np.float64)
    if s.ndim == 3 and s.shape[2] == 3:
        if s.shape[0] * s.shape[1] > max_points:  # thin an image by rows and columns
            k = int(np.ceil(np.sqrt(s.shape[0] * s.shape[1] / max_points)))
            s = s[::k, ::k]
        s = s.reshape(-1, 3)
    elif s.ndim != 2 or s.shape[1] != 3:
        raise ValueError("scene cloud must be (H, W, 3) or (M, 3), got %s" % (s.shape,))
    if len(s) > max_points:
        s = s[::int(np.ceil(len(s) / max_points))]
    ok = np.isfinite(s).all(axis=1)
    s = s[ok]
    return s[s[:, 2] > 1e-6]


def extension_points(kept_world: np.ndarray, T_world_camera: np.ndarray,
                     scene_cam: np.ndarray, support: Optional[SupportPlane],
                     params: MesherParams, info: Dict[str, Any]) -> np.ndarray:
    """(K, 3) world-frame points along the rays of the scene cells that may hide a part of
    the object (see the module docstring); empty when the silhouette borders no occluder.
    ``info`` gets the figures (cells occluding, grown, the far bound)."""
    from scipy import ndimage

    R = T_world_camera[:3, :3]
    t = T_world_camera[:3, 3]
    obj = (kept_world[::max(1, len(kept_world) // params.complete_grid_points)] - t) @ R
    obj = obj[obj[:, 2] > 1e-6]
    if len(obj) < 4 or len(scene_cam) == 0:
        return np.zeros((0, 3))
    r_obj = np.sqrt(np.einsum("ij,ij->i", obj, obj))
    uv = obj[:, :2] / obj[:, 2:3]
    z_med = float(np.median(obj[:, 2]))
    lo, hi = uv.min(axis=0), uv.max(axis=0)
    span = hi - lo
    spacing = float(np.sqrt(max(span[0] * span[1], 1e-12) / len(uv)))
    cell = float(np.clip(params.complete_cell_px * spacing, span.max() / 256.0,
                         max(span.max() / 8.0, 1e-5)))
    grow = params.occlusion_extend_m / max(z_med, 1e-3)  # the size prior, image units
    n_grow = int(np.ceil(grow / cell))
    ring = params.occlusion_ring_cells
    origin = lo - (n_grow + ring + 2) * cell
    shape = np.ceil((span + 2 * (n_grow + ring + 2) * cell) / cell).astype(int) + 1
    if shape[0] * shape[1] > params.occlusion_max_cells:  # coarser cells, same bounds
        f = float(np.sqrt(shape[0] * shape[1] / params.occlusion_max_cells))
        cell *= f
        n_grow = int(np.ceil(grow / cell))
        origin = lo - (n_grow + ring + 2) * cell
        shape = np.ceil((span + 2 * (n_grow + ring + 2) * cell) / cell).astype(int) + 1
    shape_t = (int(shape[0]), int(shape[1]))

    def cells(points_uv: np.ndarray):
        ij = np.floor((points_uv - origin) / cell).astype(np.int64)
        inside = ((ij >= 0) & (ij < shape)).all(axis=1)
        return ij, inside

    ij, _ = cells(uv)
    ij = np.clip(ij, 0, shape - 1)
    seen = np.zeros(shape_t, dtype=bool)
    seen[ij[:, 0], ij[:, 1]] = True
    sil = ndimage.binary_fill_holes(ndimage.binary_closing(seen, iterations=1) | seen)
    near_obj = np.full(shape_t, np.inf)
    np.minimum.at(near_obj, (ij[:, 0], ij[:, 1]), r_obj)
    # the object's range next to each cell: the farthest nearest-range of the silhouette cells
    # within the ring (leaked occluder pixels at the border are nearer than the object)
    obj_ref = ndimage.maximum_filter(np.where(np.isfinite(near_obj), near_obj, -np.inf),
                                     size=2 * ring + 1)

    # the scene on the same grid
    s_uv = scene_cam[:, :2] / scene_cam[:, 2:3]
    sij, sin = cells(s_uv)
    sc = scene_cam[sin]
    sij = sij[sin]
    r_s = np.sqrt(np.einsum("ij,ij->i", sc, sc))
    measured = np.zeros(shape_t, dtype=bool)
    measured[sij[:, 0], sij[:, 1]] = True
    near_s = np.full(shape_t, np.inf)
    np.minimum.at(near_s, (sij[:, 0], sij[:, 1]), r_s)
    on_support = np.zeros(shape_t, dtype=bool)
    if support is not None:  # the cell's nearest measured point is on the table (or below)
        w = sc @ R.T + t
        low = support.signed_distance(w) <= params.occlusion_support_m
        near_low = np.full(shape_t, np.inf)
        np.minimum.at(near_low, (sij[low, 0], sij[low, 1]), r_s[low])
        on_support = near_low <= near_s + params.occlusion_support_m
    # cells the image never measured (outside the image: the window of the image)
    unmeasured = ~measured & ~sil
    # the anchor: the median visible range (the leaked band of an occluder in the object's
    # cloud moves its nearest range, not its median)
    r_med = float(np.median(r_obj))
    r_far = r_med + min(params.occlusion_depth_m, params.complete_max_depth_m)

    occluding = (measured & ~sil & ~on_support
                 & (near_s < obj_ref - params.occlusion_margin_m)) | unmeasured
    # seeds: occluding cells next to the silhouette (within the ring)
    sil_ring = ndimage.binary_dilation(sil, iterations=ring + 1)
    seeds = occluding & sil_ring
    if seeds.any() and params.occlusion_min_seed_cells > 1:
        # an occluder borders the silhouette along several cells; a lone cell is noise, a
        # flying pixel, or the object's own steep rim
        lab, n_lab = ndimage.label(seeds, structure=np.ones((3, 3), dtype=bool))
        sizes = np.bincount(lab.ravel(), minlength=n_lab + 1)
        big_enough = sizes >= params.occlusion_min_seed_cells
        big_enough[0] = False
        seeds = big_enough[lab]
    info.update({"occlusion_cell": round(cell, 6), "occlusion_grid": list(shape_t),
                 "occlusion_seed_cells": int(seeds.sum()),
                 "occlusion_seed_unmeasured": int((seeds & unmeasured).sum()),
                 "occlusion_far_m": round(r_far, 4)})
    if not seeds.any():
        info["occlusion_cells"] = 0
        return np.zeros((0, 3))
    can_hide = ~sil & ~on_support & ((measured & (near_s < r_far)) | unmeasured)
    # behind an occluder the hidden part grows through measured cells only; through the
    # unmeasured ones (beyond the image) only from where the silhouette itself meets them
    grow_mask = (can_hide & measured) | (can_hide & unmeasured & ndimage.binary_dilation(
        seeds & unmeasured, mask=can_hide, iterations=max(1, n_grow)))
    if params.occlusion_band_m >= 0.0:
        # the hidden part continues the silhouette across the occluder's edge: from an edge
        # above or below it, within the image columns the silhouette spans; from an edge
        # beside it, within its rows; either widened by occlusion_band_m on each side (not
        # sideways along the whole occluder)
        wb = int(np.ceil(params.occlusion_band_m / max(z_med, 1e-3) / cell))
        rows_any = np.flatnonzero(sil.any(axis=0))
        cols_any = np.flatnonzero(sil.any(axis=1))
        in_cols = np.zeros(shape_t, dtype=bool)
        in_cols[cols_any[0]:cols_any[-1] + 1, :] = True
        in_rows = np.zeros(shape_t, dtype=bool)
        in_rows[:, rows_any[0]:rows_any[-1] + 1] = True
        col_band = ndimage.binary_dilation(in_cols, structure=np.ones((3, 1), dtype=bool),
                                           iterations=wb) if wb > 0 else in_cols
        row_band = ndimage.binary_dilation(in_rows, structure=np.ones((1, 3), dtype=bool),
                                           iterations=wb) if wb > 0 else in_rows
        # which way each seed lies from its nearest silhouette cell
        _, (near_i, near_j) = ndimage.distance_transform_edt(~sil, return_indices=True)
        di = np.abs(idx0_full(shape_t) - near_i)
        dj = np.abs(idx1_full(shape_t) - near_j)
        # a seed beside the silhouette opens a sideways growth only away from its top and
        # bottom rows (ring + 1 cells: there the occluder's edge runs along the silhouette's
        # end: a shelf board above a bottle is no reason to widen it), and one above or
        # below only away from its first and last columns
        ii, jj = idx0_full(shape_t), idx1_full(shape_t)
        end = ring + 1  # cells of the silhouette's ends
        mid_rows = (jj >= rows_any[0] + end) & (jj <= rows_any[-1] - end)
        mid_cols = (ii >= cols_any[0] + end) & (ii <= cols_any[-1] - end)
        region = np.zeros(shape_t, dtype=bool)
        for start, band in ((seeds & (dj >= di) & mid_cols, col_band),  # above / below
                            (seeds & (di >= dj) & mid_rows, row_band),  # beside
                            (seeds, col_band & row_band)):  # any: within the silhouette's box
            if start.any():
                region |= ndimage.binary_dilation(start, mask=grow_mask & band,
                                                  iterations=max(1, n_grow))
    else:
        region = ndimage.binary_dilation(seeds, mask=grow_mask, iterations=max(1, n_grow))
    # only the region's outline can give hull vertices (its rays' ends vary a little inside)
    outline = region & ~ndimage.binary_erosion(region)
    ci, cj = np.nonzero(outline)
    if len(ci) > params.occlusion_max_rays:
        step = int(np.ceil(len(ci) / params.occlusion_max_rays))
        ci, cj = ci[::step], cj[::step]
    # the silhouette's chords that end at an occluder were cut short: the depth the completion
    # read from them is no bound; their ends get the far bound too
    touch = ndimage.binary_dilation(seeds, iterations=ring + 1) & sil
    rows_cut = np.flatnonzero(touch.any(axis=0))
    cols_cut = np.flatnonzero(touch.any(axis=1))
    big = 10 ** 9
    idx0 = np.broadcast_to(np.arange(shape_t[0])[:, None], shape_t)
    idx1 = np.broadcast_to(np.arange(shape_t[1])[None, :], shape_t)
    row_lo = np.where(sil, idx0, big).min(axis=0)[rows_cut]
    row_hi = np.where(sil, idx0, -big).max(axis=0)[rows_cut]
    col_lo = np.where(sil, idx1, big).min(axis=1)[cols_cut]
    col_hi = np.where(sil, idx1, -big).max(axis=1)[cols_cut]
    chord_i = np.concatenate([row_lo, row_hi, cols_cut, cols_cut])
    chord_j = np.concatenate([rows_cut, rows_cut, col_lo, col_hi])
    info["occlusion_cells"] = int(region.sum())
    info["occlusion_cut_chords"] = int(len(rows_cut) + len(cols_cut))
    if info.get("want_grids"):  # for looking at it (development), never in the node's stats
        info["grids"] = {"silhouette": sil, "seeds": seeds, "can_hide": can_hide,
                         "region": region, "on_support": on_support}
    # the rays through the cells' corners (camera frame), then world frame
    corners = []
    for du in (0.0, 1.0):
        for dv in (0.0, 1.0):
            corners.append(np.stack([origin[0] + (ci + du) * cell,
                                     origin[1] + (cj + dv) * cell], axis=1))
    uvc = np.vstack(corners)
    rs = np.tile(np.where(np.isfinite(near_s[ci, cj]), near_s[ci, cj], 0.0), 4)
    if len(chord_i):  # the cut chords' end cells: their own nearest range, far bound behind
        for du in (0.0, 1.0):
            for dv in (0.0, 1.0):
                corners.append(np.stack([origin[0] + (chord_i + du) * cell,
                                         origin[1] + (chord_j + dv) * cell], axis=1))
        uvc = np.vstack(corners)
        rs = np.concatenate([rs, np.tile(near_obj[chord_i, chord_j], 4)])
        rs = np.where(np.isfinite(rs), rs, 0.0)
    dirs_cam = np.hstack([uvc, np.ones((len(uvc), 1))])
    dirs_cam /= np.linalg.norm(dirs_cam, axis=1, keepdims=True)
    r_lo = np.maximum(rs, r_med - params.occlusion_near_m)
    r_lo = np.clip(r_lo, 1e-3, r_far)
    dirs_w = dirs_cam @ R.T
    near_pts = t + dirs_w * r_lo[:, None]
    # (each ray given by a point 1 mm from the camera: its far end is never short of it)
    far_pts = back_points_per_ray(t + 1e-3 * dirs_w, t, np.full(len(dirs_w), r_far), support,
                                  params)
    if support is not None:  # a near end below the floor: the ray met the table before
        floor = support.floor_m - params.support_extend_below_m
        ok = support.signed_distance(near_pts) >= floor
        near_pts, far_pts = near_pts[ok], far_pts[ok]
    return np.vstack([near_pts, far_pts])
