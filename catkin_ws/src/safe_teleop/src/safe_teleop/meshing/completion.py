"""Occlusion-aware completion of one view: what lies behind the visible surface.

A depth camera sees the front of an object; its back is *unknown*, not empty. Along each
camera ray through the object's silhouette, the space from the visible surface up to the first
evidence of free space may hold the object. The evidence used here (world frame, metres):

* **the silhouette**: the rays just outside the object's pixels measured a farther depth (the
  table, the wall), so the space along them is free up to there: laterally the object stays
  inside the cone of the rays through its visible points (nothing is added outside it);
* **the support plane** (``filters.SupportPlane``): a ray going down ends where it meets the
  table the object rests on (less ``support_extend_below_m``);
* **the shape of the visible front** (``chord_ranges``): where a horizontal chord of the
  silhouette has both lateral extremes behind its nearest point (a round or a cornered
  cross-section), the cross-section is taken as point-symmetric about the extremes'
  midpoint; where a vertical chord's own points reach far behind its front (a top face
  seen from above), that reach is the depth;
* **a depth prior** elsewhere (a flat front seen head-on): behind the nearest visible point
  of a chord, the object reaches no farther than ``complete_depth_factor`` x the chord's
  length, clamped to [``complete_min_depth_m``, ``complete_max_depth_m``]. A long object
  pointing at the camera (a bottle lying end-on) breaks it unless its top shows its
  length.

The back points (one per ray, at the far end of its segment) join the visible points; their
convex hull is the completed obstacle: convex, and bounded by the cone between the nearest
visible range and the prior's far range.
"""

from typing import Any, Dict, Optional

import numpy as np

from safe_teleop.meshing.filters import SupportPlane
from safe_teleop.meshing.params import MesherParams


def view_depth(points_world: np.ndarray, camera_world: np.ndarray,
               params: MesherParams) -> Dict[str, float]:
    """The depth prior of one view: r_min_m (nearest visible range), width_m (the visible
    points' extent along the horizontal direction across the mean line of sight: world
    z x line of sight; looking straight down, the largest extent across it), depth_m (how
    far behind r_min the object may reach: complete_depth_factor x width_m, clamped)."""
    rel = points_world - camera_world
    ranges = np.sqrt(np.einsum("ij,ij->i", rel, rel))
    axis = rel.mean(axis=0)
    axis /= np.linalg.norm(axis)
    a = np.cross(axis, [0.0, 0.0, 1.0])
    if np.linalg.norm(a) > 0.05:  # not looking (nearly) straight down or up
        a /= np.linalg.norm(a)
        proj = rel @ a
        width = float(proj.max() - proj.min())
    else:
        a = np.cross(axis, [1.0, 0.0, 0.0])
        a /= np.linalg.norm(a)
        b = np.cross(axis, a)
        angles = np.linspace(0.0, np.pi, 16, endpoint=False)
        dirs = np.outer(np.cos(angles), a) + np.outer(np.sin(angles), b)  # (16, 3)
        proj = rel @ dirs.T
        width = float((proj.max(axis=0) - proj.min(axis=0)).max())
    depth = float(np.clip(params.complete_depth_factor * width, params.complete_min_depth_m,
                          params.complete_max_depth_m))
    return {"r_min_m": float(ranges.min()), "width_m": width, "depth_m": depth}


def back_points(ray_points_world: np.ndarray, camera_world: np.ndarray, r_far_m: float,
                support: Optional[SupportPlane], params: MesherParams) -> np.ndarray:
    """(K, 3): the far end of each ray's occluded segment (world frame, m).

    ray_points_world: visible points whose rays are completed; r_far_m: the prior's far
    range from the camera. A ray ends at r_far_m, at its own point if that is farther
    already, or where it meets the support plane (its floor less support_extend_below_m)
    when it goes down into it first.
    """
    rel = ray_points_world - camera_world
    r = np.sqrt(np.einsum("ij,ij->i", rel, rel))
    r = np.maximum(r, 1e-9)
    dirs = rel / r[:, None]
    t = np.maximum(r, r_far_m)  # range of the far end
    if support is not None:
        n = support.normal
        target = support.floor_m - params.support_extend_below_m
        s_cam = float(camera_world @ n + support.offset)
        down = dirs @ n
        with np.errstate(divide="ignore", invalid="ignore"):
            t_plane = (target - s_cam) / down  # range where the ray meets the floor
        hits = (down < -1e-9) & (t_plane > 0)
        t = np.where(hits, np.maximum(r, np.minimum(t, t_plane)), t)
    return camera_world + dirs * t[:, None]


def _frame(axis: np.ndarray):
    """Unit vectors across the line of sight ``axis``: a horizontal (world z x axis), b
    (a x axis, upwards in the image). Looking straight down: any pair."""
    a = np.cross(axis, [0.0, 0.0, 1.0])
    if np.linalg.norm(a) < 0.05:
        a = np.cross(axis, [1.0, 0.0, 0.0])
    a /= np.linalg.norm(a)
    return a, np.cross(a, axis)


def chord_ranges(kept_world: np.ndarray, ray_points: np.ndarray, camera_world: np.ndarray,
                 params: MesherParams, info: Dict[str, Any]) -> np.ndarray:
    """(K,) the far range (m from the camera) of each ray through ``ray_points``: how far
    behind its visible point the object may reach, from the silhouette's chords.

    The silhouette is the kept points binned on a grid across the line of sight (cells of
    ``complete_cell_px`` x the median point spacing, at the object's median range; closed
    and hole-filled). Grid row j is a horizontal chord (length h_j, nearest visible range
    front_j), column i a vertical one (v_i, front_i). For a ray in row j and column i:

    * **symmetry across the row** (round and box-like cross-sections): the row's two lateral
      extremes (the nearest range of its leftmost and rightmost cells) lie at r_L, r_R; when
      both lie ``complete_sym_min_ratio`` x h_j or more behind the row's front (a curved
      front, or two faces meeting at a corner; not one slanted face, whose reflection about
      its own midpoint is itself), the cross-section is taken as point-symmetric about
      their midpoint, s_j = (r_L + r_R) / 2 - front_j behind the front: the ray ends at
      front_j + 2 (1 + ``complete_sym_margin``) s_j + ``complete_sym_pad_m``, never farther
      than the prior (next item). A circle: short only by the limb's offset (about R^2 /
      range, which the margin covers); a rectangle seen at a corner: its far corner is
      L + R - the near corner.
    * otherwise (a flat front, a face seen head-on) **the prior**: the object reaches no
      deeper behind the front of a chord than f = ``complete_depth_factor`` x that chord's
      length, for at least one of the two chords: min(front_j + f h_j, front_i + f v_i);
      where column i's own visible points reach e_i behind its front (the farthest of its
      cells' nearest ranges less its front) with e_i >= ``complete_top_min_ratio`` x v_i
      (a top face seen from above, which shows the depth), the column's term is
      front_i + min(f v_i, ``complete_top_factor`` x e_i + ``complete_sym_pad_m``);
    * and never short of the column's farthest visible range (front_i + e_i, when the
      column shows one): an object lying end-on shows its length along its top.

    The symmetry and the top face's depth are used only on chords of ``complete_min_cells``
    grid cells or more (a dense view); coarser chords keep the prior alone. Clamped to
    [complete_min_depth_m, complete_max_depth_m] behind the ray's own visible point.
    ``info`` gets the grid, the cell and the share of rows that used the symmetry."""
    from scipy import ndimage

    # the silhouette and the fronts from at most complete_grid_points points (the front of a
    # chord from a subsample is at most one point spacing farther: the far end moves with it)
    kept_world = kept_world[::max(1, len(kept_world) // params.complete_grid_points)]
    rel = kept_world - camera_world
    rng = np.sqrt(np.einsum("ij,ij->i", rel, rel))
    axis = rel.mean(axis=0)
    axis /= np.linalg.norm(axis)
    a, b = _frame(axis)
    along = rel @ axis
    r_ref = float(np.median(along))
    uv = np.stack([rel @ a, rel @ b], axis=1) * (r_ref / along)[:, None]
    lo = uv.min(axis=0)
    span = uv.max(axis=0) - lo
    # cell: a few point spacings (area per point), at least span / 256, at most span / 8
    spacing = float(np.sqrt(max(span[0] * span[1], 1e-12) / max(1, len(uv))))
    cell = float(np.clip(params.complete_cell_px * spacing, span.max() / 256.0,
                         max(span.max() / 8.0, 1e-4)))
    shape = np.maximum(1, np.ceil(span / cell).astype(int) + 1)
    ij = np.minimum(((uv - lo) / cell).astype(int), shape - 1)
    seen = np.zeros(tuple(shape), dtype=bool)
    seen[ij[:, 0], ij[:, 1]] = True
    occ = ndimage.binary_closing(np.pad(seen, 2), iterations=2)[2:-2, 2:-2] | seen
    occ = ndimage.binary_fill_holes(occ)
    big = 10 ** 9
    idx0 = np.broadcast_to(np.arange(shape[0])[:, None], occ.shape)
    idx1 = np.broadcast_to(np.arange(shape[1])[None, :], occ.shape)
    # grid axis 0 runs along a (horizontal), axis 1 along b (vertical)
    h = np.maximum(0, np.where(occ, idx0, -big).max(axis=0)
                   - np.where(occ, idx0, big).min(axis=0) + 1) * cell  # (n1,) per row j
    v = np.maximum(0, np.where(occ, idx1, -big).max(axis=1)
                   - np.where(occ, idx1, big).min(axis=1) + 1) * cell  # (n0,) per column i
    near = np.full(tuple(shape), np.inf)  # the nearest visible range of every cell
    np.minimum.at(near, (ij[:, 0], ij[:, 1]), rng)
    front_row = near.min(axis=0)
    front_col = near.min(axis=1)
    f = params.complete_depth_factor
    pad = params.complete_sym_pad_m
    # symmetry across each row: the ranges at its lateral extremes (cells with points)
    rows = np.arange(shape[1])
    has = seen.any(axis=0)
    i_left = np.clip(np.where(seen, idx0, big).min(axis=0), 0, shape[0] - 1)
    i_right = np.clip(np.where(seen, idx0, -big).max(axis=0), 0, shape[0] - 1)
    r_left, r_right = near[i_left, rows], near[i_right, rows]
    with np.errstate(invalid="ignore"):  # rows without points: inf - inf
        sym = 0.5 * (r_left + r_right) - front_row
        # both extremes behind the front: a curved front or a corner, not one slanted face
        # (whose reflection about its own midpoint is itself: no depth)
        bulge = np.minimum(r_left, r_right) - front_row
    # only on chords of complete_min_cells cells or more: on coarser ones the extreme cell's
    # nearest range lies well in front of a round object's limb, and flying pixels and noise
    # are a larger share of the offsets
    fine_row = h >= params.complete_min_cells * cell
    fine_col = v >= params.complete_min_cells * cell
    use_sym = (has & fine_row & np.isfinite(sym) & np.isfinite(bulge)
               & (bulge >= params.complete_sym_min_ratio * h))
    depth_row = np.where(use_sym, np.minimum(
        2.0 * (1.0 + params.complete_sym_margin) * np.where(use_sym, sym, 0.0) + pad, f * h),
        f * h)
    # a column whose own points reach far behind its front (a top face seen from above)
    with np.errstate(invalid="ignore"):  # the farthest cell's nearest range: not one noisy point
        reach = np.where(np.isfinite(near), near, -np.inf).max(axis=1) - front_col
    reach = np.where(np.isfinite(reach), np.maximum(reach, 0.0), 0.0)
    shows_top = reach >= params.complete_top_min_ratio * v
    depth_col = np.where(shows_top & fine_col,
                         np.minimum(params.complete_top_factor * reach + pad, f * v), f * v)
    # rows / columns without a visible point (the rim rays of the grown hull fall there): the
    # nearest row / column that has one
    front_row, (depth_row, use_sym_f) = _fill_nearest(front_row, depth_row,
                                                      use_sym.astype(float))
    front_col, (depth_col, reach, shows_top_f) = _fill_nearest(front_col, depth_col, reach,
                                                               shows_top.astype(float))
    rel_r = ray_points - camera_world
    r_r = np.sqrt(np.einsum("ij,ij->i", rel_r, rel_r))
    along_r = np.maximum(rel_r @ axis, 1e-9)
    uv_r = np.stack([rel_r @ a, rel_r @ b], axis=1) * (r_ref / along_r)[:, None]
    ij_r = np.clip(((uv_r - lo) / cell).astype(int), 0, shape - 1)
    jr, ir = ij_r[:, 1], ij_r[:, 0]
    far_row = front_row[jr] + depth_row[jr]
    far_col = front_col[ir] + depth_col[ir]
    far = np.where(use_sym_f[jr] > 0.5, far_row, np.minimum(far_row, far_col))
    far = np.where(shows_top_f[ir] > 0.5, np.maximum(far, front_col[ir] + reach[ir]), far)
    far = np.where(np.isfinite(far), far, r_r + params.complete_max_depth_m)
    info.update({"grid": [int(shape[0]), int(shape[1])], "cell_m": round(cell, 5),
                 "max_chord_h_m": round(float(h.max()), 4),
                 "max_chord_v_m": round(float(v.max()), 4),
                 "symmetric_rows": round(float(use_sym[has].mean()) if has.any() else 0.0, 3),
                 "top_columns": round(float(shows_top.mean()), 3)})
    return np.clip(far, r_r + params.complete_min_depth_m, r_r + params.complete_max_depth_m)


def _fill_nearest(front: np.ndarray, *values: np.ndarray):
    """Copy front (range) and every array of ``values`` from the nearest finite entry of
    front into the infinite ones. Returns (front, tuple of values)."""
    ok = np.isfinite(front)
    if ok.all() or not ok.any():
        return front, values
    idx = np.flatnonzero(ok)
    pos = np.searchsorted(idx, np.arange(len(front)))
    lo = idx[np.clip(pos - 1, 0, len(idx) - 1)]
    hi = idx[np.clip(pos, 0, len(idx) - 1)]
    k = np.arange(len(front))
    near = np.where(np.abs(k - lo) <= np.abs(hi - k), lo, hi)
    return front[near], tuple(v[near] for v in values)


def back_points_per_ray(ray_points_world: np.ndarray, camera_world: np.ndarray,
                        far_m: np.ndarray, support: Optional[SupportPlane],
                        params: MesherParams) -> np.ndarray:
    """(K, 3): each ray continued to the range ``far_m`` (K,) (never short of its own
    visible point), stopped where it meets the support plane's floor (less
    support_extend_below_m) first."""
    rel = ray_points_world - camera_world
    r = np.maximum(np.sqrt(np.einsum("ij,ij->i", rel, rel)), 1e-9)
    dirs = rel / r[:, None]
    t = np.maximum(r, far_m)
    if support is not None:
        n = support.normal
        target = support.floor_m - params.support_extend_below_m
        s_cam = float(camera_world @ n + support.offset)
        down = dirs @ n
        with np.errstate(divide="ignore", invalid="ignore"):
            t_plane = (target - s_cam) / down
        hits = (down < -1e-9) & (t_plane > 0)
        t = np.where(hits, np.maximum(r, np.minimum(t, t_plane)), t)
    return camera_world + dirs * t[:, None]


def completion_points(kept_world: np.ndarray, rim_world: np.ndarray,
                      camera_world: np.ndarray, support: Optional[SupportPlane],
                      params: MesherParams, info: Dict[str, Any]) -> np.ndarray:
    """The back points of one view: rays through complete_ray_samples evenly spaced kept
    points and through ``rim_world``, the vertices of the visible hull (the silhouette's rim
    is among them: an image coordinate, a ratio of linear functions, takes its extremes at
    hull vertices). ``info`` gets the prior's figures."""
    step = max(1, len(kept_world) // max(1, params.complete_ray_samples))
    rays = np.vstack([kept_world[::step], rim_world])
    far = chord_ranges(kept_world, rays, camera_world, params, info)
    return back_points_per_ray(rays, camera_world, far, support, params)
