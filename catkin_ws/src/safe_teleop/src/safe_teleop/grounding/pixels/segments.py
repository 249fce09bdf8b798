"""Objects on the support plane: connected components of the organized cloud above it.

Camera optical frame, metres. A pixel belongs to the candidate set when its point is valid and
more than ``min_height_m`` above the plane. Two 4-neighbours of that set are joined when their
depths differ by less than ``depth_jump_m + depth_jump_per_m * z`` (a depth discontinuity cuts)
and their shading-invariant chromaticities (``colors.chromaticity``) differ by less than
``chroma_jump`` (a colour edge cuts), so touching objects split where their depth or their
colour jumps. The components are the segments; pixels left in tiny fragments at silhouettes
(where the depth changes fast between neighbours) are given back to the adjacent segment of
similar depth. A segment must rest on the plane (its lowest visible point within
``max_base_height_m``) and be object-sized (footprint at most ``max_extent_m``): that leaves
out the robot's own arms above the table and furniture (shelf boards and panels).
"""

from dataclasses import dataclass
from typing import List, Optional, Tuple

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from safe_teleop.grounding.pixels.colors import lab_chroma_of_keys, lut_keys
from safe_teleop.grounding.pixels.plane import Plane
from safe_teleop.grounding.pixels.vec import cross_rows, norm_rows

# the coarse graph is built on strided views of the whole grid (``_grid_components``) when more
# than this share of the grid pixels are nodes, else on the nodes' gathered arrays
# (``_components``): both give the same labels; views cost per grid pixel, gathers per node
GRID_VIEWS_FRACTION = 0.3


@dataclass
class SegmentParams:
    """Segmentation thresholds (metres, pixels, chroma units)."""

    min_height_m: float = 0.008       # a point this far above the plane is not the plane
    depth_jump_m: float = 0.008       # neighbours farther apart in depth are cut, m ...
    depth_jump_per_m: float = 0.012   # ... plus this much per metre of depth
    chroma_jump: float = 9.0          # neighbours whose chromaticity differs more are cut
    min_pixels: int = 60              # smaller components are fragments, px
    reattach_m: float = 0.04          # a fragment pixel joins a neighbour this close in depth, m
    reattach_passes: int = 3          # px of silhouette given back
    max_base_height_m: float = 0.16   # the lowest visible point of an object, above the plane
    max_extent_m: float = 0.5         # an object's footprint is smaller than this, m
    max_top_m: float = 0.8            # and its top lower than this above the plane, m
    graph_stride: int = 2             # frames over full_graph_max_pixels: components on every
    full_graph_max_pixels: int = 100000   # 2nd pixel (px), then the full-resolution mask
    panel_width_m: float = 0.02       # a segment thinner than this ...
    panel_length_m: float = 0.2       # ... and longer than this is a panel (furniture), m
    occluder_gap_m: float = 0.02      # a neighbour this much nearer hides part of a segment, m
    sliver_px: float = 6.0            # a component this thin on average (px) joins a neighbour
    base_hidden_fraction: float = 0.6   # a floating segment hidden below in this share of its
                                        # columns is an object behind another (kept, never an
                                        # answer)
    concave_deg: float = 35.0         # neighbours whose normals fold inwards by more are cut, deg
    silhouette_lum_jump: float = 20.0   # a lightness step (CIELAB L) this big cuts at a rim
    silhouette_facing: float = 0.3    # |normal . view ray| below this: a rim (grazing), ...
    normal_step_px: int = 2           # central differences over this many px for the normals


@dataclass
class Segment:
    """One object candidate: its pixels (flat indices into the H*W image), their points (N, 3,
    camera frame), heights above the plane (N,), and Lab colours (N, 3)."""

    index: int
    pixels: np.ndarray
    points: np.ndarray
    heights: np.ndarray
    lab: np.ndarray
    shape_hw: Tuple[int, int]
    truncated: bool = False   # touches the image border or a nearer segment hides part of it
    base_hidden: bool = False  # floats above the plane, its lower part behind a nearer object
    border: bool = False       # touches the image border
    occluded_fraction: float = 0.0   # share of its outline next to a nearer surface
    top_hidden: bool = False   # its top may be out of view (top border, a nearer one above)

    def mask(self) -> np.ndarray:
        """(H, W) bool, True on the segment's pixels."""
        m = np.zeros(self.shape_hw[0] * self.shape_hw[1], dtype=bool)
        m[self.pixels] = True
        return m.reshape(self.shape_hw)


def segment_objects(rgb: np.ndarray, cloud: np.ndarray, valid: np.ndarray, plane: Plane,
                    params: SegmentParams) -> Tuple[List[Segment], List[str]]:
    """The object segments above ``plane`` and notes on what was left out."""
    H, W = valid.shape
    n32 = plane.normal.astype(np.float32)
    heights = np.where(valid, cloud @ n32 + np.float32(plane.d), -np.inf).astype(np.float32)
    above = heights > params.min_height_m
    notes: List[str] = []
    idx = np.flatnonzero(above.ravel())            # flat pixel index of every node
    if not len(idx):
        return [], ["nothing stands on the support plane"]
    n_nodes = len(idx)
    flat_cloud = cloud.reshape(-1, 3)
    z = flat_cloud[idx, 2]
    keys = lut_keys(rgb)            # (H, W) colour-table rows: Lab / chromaticity by lookup
    lab, ch = lab_chroma_of_keys(keys.ravel()[idx])
    node = np.full(H * W, -1, dtype=np.int64)
    node[idx] = np.arange(n_nodes)
    above_flat = above.ravel()
    v, u = np.divmod(idx, W)          # pixel row, column of every node
    s = max(1, int(params.graph_stride)) if H * W > params.full_graph_max_pixels else 1
    if s > 1 and not above[::s].any():
        s = 1     # nothing on the coarse grid (a few thin rows): the full graph is small anyway
    if s == 1:
        label = _components(idx, z, ch, lab[:, 0],
                            _node_normals(flat_cloud, idx, above_flat, H, W, params),
                            flat_cloud[idx], node, H, W, params, params.min_pixels)
    else:
        # components on every s-th pixel, then each pixel takes its grid parent's label when
        # their depths agree (the rest is given back by the silhouette passes below). The grid
        # graph is built on strided views of the image (``_grid_components``): the same edges
        # and the same arithmetic as ``_components`` on the grid nodes, without gathers.
        Hs, Ws = (H + s - 1) // s, (W + s - 1) // s
        g_above = above[::s, ::s]
        g_idx = np.flatnonzero(g_above.ravel())     # grid flat index of every grid node
        g_node = np.full(Hs * Ws, -1, dtype=np.int64)
        g_node[g_idx] = np.arange(len(g_idx))
        g_nodes = node[(g_idx // Ws) * (s * W) + (g_idx % Ws) * s]   # their node numbers
        g_min = max(1, params.min_pixels // (s * s))
        if int(params.normal_step_px) % s == 0 and len(g_idx) > GRID_VIEWS_FRACTION * Hs * Ws:
            g_label = _grid_components(keys, cloud, g_above, g_node.reshape(Hs, Ws), s,
                                       params, g_min)
        else:       # few grid nodes (or normals off the grid): on gathered arrays
            g_pix = idx[g_nodes]
            g_label = _components(g_idx, z[g_nodes], ch[g_nodes], lab[g_nodes, 0],
                                  _node_normals(flat_cloud, g_pix, above_flat, H, W, params),
                                  flat_cloud[g_pix], g_node, Hs, Ws, params, g_min)
        parent = g_node[(v // s) * Ws + u // s]
        label = np.full(n_nodes, -1, dtype=np.int64)
        has = parent >= 0
        if not len(g_nodes):
            has[:] = False
        label[has] = g_label[parent[has]]
        z_parent = z[g_nodes][np.maximum(parent, 0)] if len(g_nodes) else np.zeros_like(z)
        far = has & (np.abs(z - np.where(has, z_parent, 0.0)) >= params.reattach_m)
        label[far] = -1
    # silhouette fragments: give pixels back to an adjacent segment of similar depth
    for _ in range(max(0, params.reattach_passes)):
        free = np.flatnonzero(label < 0)
        if not len(free):
            break
        changed = False
        for step in (1, -1, W, -W):
            pix = idx[free] + step
            inside = (pix >= 0) & (pix < H * W)
            if step == 1:
                inside &= (idx[free] % W) < W - 1
            elif step == -1:
                inside &= (idx[free] % W) > 0
            nb = np.full(len(free), -1, dtype=np.int64)
            nb[inside] = node[pix[inside]]
            okn = nb >= 0
            nl = np.full(len(free), -1, dtype=np.int64)
            nl[okn] = label[nb[okn]]
            take = (nl >= 0) & (label[free] < 0)
            take[take] &= np.abs(z[nb[take]] - z[free[take]]) < params.reattach_m
            if take.any():
                label[free[take]] = nl[take]
                changed = True
        if not changed:
            break
    label = _merge_slivers(label, idx, z, ch, node, H, W, params, v, u)
    segments: List[Segment] = []
    keep = np.flatnonzero(label >= 0)
    kept = label[keep]
    if len(kept) and int(kept.max()) < 1 << 16:
        kept = kept.astype(np.uint16)   # a stable sort of 16-bit keys is a radix sort: faster
    order = keep[np.argsort(kept, kind="stable")]
    sorted_labels = label[order]
    starts = np.flatnonzero(np.r_[True, sorted_labels[1:] != sorted_labels[:-1]]) \
        if len(order) else np.zeros(0, dtype=np.int64)
    ids = sorted_labels[starts]        # = np.unique(sorted_labels, return_index=True)
    ends = np.append(starts[1:], len(order))
    flat_h = heights.ravel()
    z_full = cloud[:, :, 2].ravel()
    label_full = np.full(H * W, -1, dtype=np.int64)
    label_full[idx] = label
    label_of = ids
    for k in range(len(ids)):
        nodes = order[starts[k]:ends[k]]
        if len(nodes) < params.min_pixels:
            continue
        pix = idx[nodes]
        hts = flat_h[pix].astype(np.float64)
        base_hidden = False
        if float(np.min(hts)) > params.max_base_height_m:
            if not _base_hidden(pix, z_full, valid, H, W, params):
                notes.append("left out a segment of %d px floating %.2f m above the plane "
                             "(not resting on it: robot or furniture)" % (len(pix), np.min(hts)))
                continue
            base_hidden = True     # its lower part is behind a nearer object: kept as a
            notes.append("a segment of %d px whose base is hidden %.2f m above the plane: "
                         "kept as a possible object, never an answer" % (len(pix), np.min(hts)))
        if float(np.max(hts)) > params.max_top_m:
            notes.append("left out a segment of %d px reaching %.2f m above the plane"
                         % (len(pix), np.max(hts)))
            continue
        pts = np.take(flat_cloud, pix, axis=0).astype(np.float64)   # take: = [pix], faster
        flat = pts - np.outer(hts, plane.normal)
        span = np.array([flat[:, j].max() - flat[:, j].min() for j in range(3)])  # m
        if float(np.max(span)) > params.max_extent_m:
            notes.append("left out a segment of %d px spanning %.2f m (furniture)"
                         % (len(pix), float(np.max(span))))
            continue
        if _is_panel(flat, plane, params, span):
            notes.append("left out a thin panel of %d px (furniture)" % len(pix))
            continue
        vis = _visibility(pix, z_full, label_full, int(label_of[k]), valid, H, W, params)
        segments.append(Segment(index=len(segments), pixels=pix, points=pts, heights=hts,
                                lab=np.take(lab, nodes, axis=0), shape_hw=(H, W),
                                truncated=base_hidden or vis[0], border=vis[1],
                                occluded_fraction=vis[2], top_hidden=vis[3],
                                base_hidden=base_hidden))
    return segments, notes


def _base_hidden(pix: np.ndarray, z: np.ndarray, valid: np.ndarray, H: int, W: int,
                 params: SegmentParams) -> bool:
    """Whether a nearer surface hides the segment's lower part: below its lowest pixel in at
    least ``base_hidden_fraction`` of its columns, one of the next 3 pixels is valid and nearer
    by ``occluder_gap_m`` (an object behind another, only its top in view)."""
    v, u = np.divmod(pix, W)
    lowest = np.full(W, -1, dtype=np.int64)
    np.maximum.at(lowest, u, v)            # the lowest pixel's row in each column
    ub = np.flatnonzero(lowest >= 0)
    vb = lowest[ub]
    zb = z[vb * W + ub]
    hidden = np.zeros(len(ub), dtype=bool)
    vflat = valid.ravel()
    for dv in (1, 2, 3):
        inside = vb + dv < H
        q = (vb + dv) * W + ub
        q = np.where(inside, q, 0)
        hidden |= inside & vflat[q] & (z[q] < zb - params.occluder_gap_m)
    return bool(len(ub)) and float(np.mean(hidden)) >= params.base_hidden_fraction


def _merge_slivers(label: np.ndarray, idx: np.ndarray, z: np.ndarray, ch: np.ndarray,
                   node: np.ndarray, H: int, W: int, params: SegmentParams,
                   v: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Join each sliver (a component at most ``sliver_px`` wide or high on average, e.g. a box
    face seen at a grazing angle, whose depth jumps from pixel to pixel across it) to the
    neighbouring component it touches most along pixels of similar depth (``reattach_m``) and
    similar mean chromaticity (``chroma_jump``). Labels per node (v, u: their pixel rows and
    columns); returns the new labels."""
    ok = label >= 0
    if not ok.any():
        return label
    n_lab = int(label.max()) + 1
    count = np.bincount(label[ok], minlength=n_lab).astype(np.float64)
    occ_rows = np.zeros(n_lab * H, dtype=bool)     # (label, row) pairs, flat
    occ_rows[label[ok] * H + v[ok]] = True
    occ_cols = np.zeros(n_lab * W, dtype=bool)
    occ_cols[label[ok] * W + u[ok]] = True
    rows, cols = occ_rows.reshape(n_lab, H).sum(axis=1), occ_cols.reshape(n_lab, W).sum(axis=1)
    thin = (count / np.maximum(rows, 1) <= params.sliver_px) | \
        (count / np.maximum(cols, 1) <= params.sliver_px)
    thin &= count > 0
    if not thin.any():
        return label
    mean_ch = np.stack([np.bincount(label[ok], weights=ch[ok, j], minlength=n_lab)
                        for j in range(2)], axis=1) / np.maximum(count, 1)[:, None]
    # contacts between a thin component and any other, over 4-neighbours (up to 2 px away)
    src, dst = [], []
    tn = np.flatnonzero(ok & thin[np.maximum(label, 0)])     # the nodes of thin components
    ut, vt = u[tn], v[tn]
    for step, valid_step in ((1, ut < W - 1), (-1, ut > 0), (W, vt < H - 1), (-W, vt > 0),
                             (2, ut < W - 2), (-2, ut > 1), (2 * W, vt < H - 2),
                             (-2 * W, vt > 1)):
        a = tn[valid_step]
        nb = node[idx[a] + step]
        has = nb >= 0
        a, nb = a[has], nb[has]
        other = (label[nb] >= 0) & (label[nb] != label[a]) & \
            (np.abs(z[nb] - z[a]) < params.reattach_m)
        src.append(label[a[other]])
        dst.append(label[nb[other]])
    s_, d_ = np.concatenate(src), np.concatenate(dst)
    if not len(s_):
        return label
    dch = mean_ch[s_] - mean_ch[d_]
    similar = (dch ** 2).sum(axis=1) < params.chroma_jump ** 2
    s_, d_ = s_[similar], d_[similar]
    target = np.arange(n_lab)
    for lab in np.unique(s_):
        partners, hits = np.unique(d_[s_ == lab], return_counts=True)
        # join the partner touched most; prefer one that is no sliver itself
        order = np.lexsort((-hits, thin[partners]))
        target[lab] = partners[order[0]]
    for _ in range(4):           # follow chains (a sliver joined to a sliver)
        target = target[target]
    out = label.copy()
    out[ok] = target[label[ok]]
    return out


def _is_panel(flat: np.ndarray, plane: Plane, params: SegmentParams,
              span: Optional[np.ndarray] = None) -> bool:
    """Thin and long on the plane: a board or a panel, not an object. span: the points'
    bounding-box extents (m), when known: no extent along any direction exceeds its diagonal,
    so a segment whose diagonal is shorter than ``panel_length_m`` is no panel (decided
    without the principal axes)."""
    if span is not None and float(np.sqrt(np.sum(np.square(span)))) < \
            params.panel_length_m - 1e-6:
        return False
    basis = plane.basis()
    if len(flat) > 2000:
        flat = flat[np.linspace(0, len(flat) - 1, 2000).astype(np.int64)]
    uv = flat @ basis[:2].T
    uv = uv - uv.mean(axis=0)
    if len(uv) < 3:
        return False
    evals, evecs = np.linalg.eigh(np.cov(uv.T))
    proj = uv @ evecs
    ext = proj.max(axis=0) - proj.min(axis=0)
    return float(ext[0]) < params.panel_width_m and float(ext[1]) > params.panel_length_m


def _visibility(pix: np.ndarray, z: np.ndarray, label_full: np.ndarray, label: int,
                valid: np.ndarray, H: int, W: int, params: SegmentParams
                ) -> Tuple[bool, bool, float, bool]:
    """How much of the segment may be out of view: (truncated, border, occluded_fraction,
    top_hidden). truncated: it touches the image border (``border``), or at least 3 pixels
    next to it are valid and nearer by ``occluder_gap_m`` in one direction (something in front
    hides part of it); occluded_fraction: the share of its outline pixels next to such a nearer
    pixel or on the image border; top_hidden: it touches the top border, or 3 or more of its
    pixels have a nearer one just above them (something in front may hide its top)."""
    v, u = np.divmod(pix, W)
    border = bool(u.min() <= 1 or v.min() <= 1 or u.max() >= W - 2 or v.max() >= H - 2)
    vflat = valid.ravel()
    outline = np.zeros(len(pix), dtype=bool)
    hidden = np.zeros(len(pix), dtype=bool)
    truncated = border
    top_hidden = bool(v.min() <= 1)
    for step, inside in ((1, u < W - 1), (-1, u > 0), (W, v < H - 1), (-W, v > 0)):
        nb = np.where(inside, pix + step, pix)
        other = inside & (label_full[nb] != label)
        near = other & vflat[nb] & (z[nb] < z[pix] - params.occluder_gap_m)
        outline |= other
        hidden |= near
        n_near = int(np.count_nonzero(near))
        truncated = truncated or n_near >= 3
        if step == -W:
            top_hidden = top_hidden or n_near >= 3
    on_border = (u <= 1) | (v <= 1) | (u >= W - 2) | (v >= H - 2)
    outline |= on_border
    hidden |= on_border                  # the image border hides what lies beyond it
    frac = float(np.count_nonzero(hidden)) / max(1, int(np.count_nonzero(outline)))
    return truncated, border, frac, top_hidden


def _node_normals(flat_cloud: np.ndarray, idx: np.ndarray, above: np.ndarray, H: int, W: int,
                  params: SegmentParams) -> np.ndarray:
    """Unit surface normal (camera frame, towards the camera) at each node's pixel from central
    differences over ``normal_step_px``; NaN where a neighbour is not above the plane or is
    farther than ``reattach_m`` in depth (a silhouette)."""
    s = int(params.normal_step_px)
    out = np.full((len(idx), 3), np.nan, dtype=np.float32)
    v, u = np.divmod(idx, W)
    inside = (u >= s) & (u < W - s) & (v >= s) & (v < H - s)
    k = np.flatnonzero(inside)
    p = idx[k]
    ok = above[p - s] & above[p + s] & above[p - s * W] & above[p + s * W]
    k, p = k[ok], p[ok]
    du = np.take(flat_cloud, p + s, axis=0) - np.take(flat_cloud, p - s, axis=0)
    dv = np.take(flat_cloud, p + s * W, axis=0) - np.take(flat_cloud, p - s * W, axis=0)
    near = (np.abs(du[:, 2]) < params.reattach_m) & (np.abs(dv[:, 2]) < params.reattach_m)
    k, p, du, dv = k[near], p[near], du[near], dv[near]
    n = cross_rows(du, dv)
    norm = norm_rows(n)
    good = norm > 1e-12
    n = n[good] / norm[good, None]
    flip = np.einsum("ij,ij->i", n, np.take(flat_cloud, p[good], axis=0)) > 0
    n[flip] *= -1.0
    out[k[good]] = n
    return out


def _grid_normals(gx: np.ndarray, gy: np.ndarray, gz: np.ndarray, g_above: np.ndarray, k: int,
                  params: SegmentParams) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``_node_normals`` of every grid node when the normals' step is ``k`` grid steps (the
    neighbours +-normal_step_px of a grid pixel are grid pixels): the x, y, z planes (Hs, Ws)
    float32 of the unit normals, NaN where there is none. gx, gy, gz: the points of the grid
    pixels (m, camera frame, float32 planes); g_above: which of them are above the plane.
    Every value comes from the same float32 operations as ``_node_normals`` (``cross_rows``,
    ``norm_rows``, the orientation's dot product summed in the same order), element-wise on
    views instead of on gathered rows, so the normals are the same bit for bit."""
    Hs, Ws = g_above.shape
    out = [np.full((Hs, Ws), np.nan, dtype=np.float32) for _ in range(3)]
    if Hs <= 2 * k or Ws <= 2 * k:
        return out[0], out[1], out[2]
    r0, c0 = slice(k, Hs - k), slice(k, Ws - k)
    rp, rm, cp, cm = slice(2 * k, None), slice(0, Hs - 2 * k), slice(2 * k, None), \
        slice(0, Ws - 2 * k)
    ok = g_above[r0, c0] & g_above[r0, cp] & g_above[r0, cm] & g_above[rp, c0] & \
        g_above[rm, c0]
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        a0, a1, a2 = (g[r0, cp] - g[r0, cm] for g in (gx, gy, gz))     # along the row
        b0, b1, b2 = (g[rp, c0] - g[rm, c0] for g in (gx, gy, gz))     # down the column
        ok &= (np.abs(a2) < params.reattach_m) & (np.abs(b2) < params.reattach_m)
        n0, n1, n2 = a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0
        norm = np.sqrt(n0 * n0 + n1 * n1 + n2 * n2)
        ok &= norm > 1e-12
        n0, n1, n2 = n0 / norm, n1 / norm, n2 / norm
        flip = n0 * gx[r0, c0] + n1 * gy[r0, c0] + n2 * gz[r0, c0] > 0
    for o, n in zip(out, (n0, n1, n2)):
        o[r0, c0] = np.where(ok, np.where(flip, -n, n), np.float32(np.nan))
    return out[0], out[1], out[2]


def _grid_components(keys: np.ndarray, cloud: np.ndarray, g_above: np.ndarray,
                     g_node: np.ndarray, s: int, params: SegmentParams, min_pixels: int
                     ) -> np.ndarray:
    """``_components`` of the graph of every ``s``-th pixel (the grid nodes: ``g_above``,
    (Hs, Ws) bool; ``g_node``: node number of each grid pixel, -1 for none, raster order;
    ``keys``: the image's colour-table rows, ``colors.lut_keys``), with the node normals of
    ``_node_normals``. Computed element-wise on strided views of the image: every edge test
    is the same float32 arithmetic on the same values (the dot products summed in
    ``np.einsum``'s order for float32 rows), and the edges come in the same order
    (horizontal, then vertical, by their first node), so the labels are the same as
    ``_components`` gives on gathered arrays. Needs ``normal_step_px`` to be a whole number
    of grid steps."""
    n_nodes = int(np.count_nonzero(g_above))
    if n_nodes == 0:
        return np.zeros(0, dtype=np.int64)
    Hs, Ws = g_above.shape
    gx, gy, gz = (np.ascontiguousarray(cloud[::s, ::s, j]) for j in range(3))
    lab_g, ch_g = lab_chroma_of_keys(keys[::s, ::s].ravel())
    lum = lab_g[:, 0].reshape(Hs, Ws)
    c0, c1 = ch_g[:, 0].reshape(Hs, Ws), ch_g[:, 1].reshape(Hs, Ws)
    nx, ny, nz = _grid_normals(gx, gy, gz, g_above, int(params.normal_step_px) // s, params)
    cos_crease = float(np.cos(np.radians(params.concave_deg)))
    src, dst = [], []
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        rn = np.maximum(np.sqrt(gx * gx + gy * gy + gz * gz), 1e-9)      # ``norm_rows``
        rim = ~(np.abs(nx * (gx / rn) + ny * (gy / rn) + nz * (gz / rn))
                >= params.silhouette_facing)
        for a, b in (((slice(None), slice(0, Ws - 1)), (slice(None), slice(1, Ws))),
                     ((slice(0, Hs - 1), slice(None)), (slice(1, Hs), slice(None)))):
            za, zb = gz[a], gz[b]
            tau = params.depth_jump_m + params.depth_jump_per_m * np.minimum(za, zb)
            d0, d1 = c0[a] - c0[b], c1[a] - c1[b]
            ok = g_above[a] & g_above[b] & (np.abs(za - zb) < tau) & \
                ((d0 ** 2 + d1 ** 2) < params.chroma_jump ** 2)
            if params.concave_deg < 180:
                crease = nx[a] * nx[b] + ny[a] * ny[b] + nz[a] * nz[b] < cos_crease
                # the edges that fold: inwards (a cut) or outwards (a box's edge)?
                crease &= (nx[b] - nx[a]) * (gx[b] - gx[a]) + (ny[b] - ny[a]) * (gy[b] - gy[a]) \
                    + (nz[b] - nz[a]) * (gz[b] - gz[a]) < 0
                ok &= ~crease      # NaN normals compare False: no cut without normals
            if params.silhouette_lum_jump > 0:
                ok &= ~((np.abs(lum[a] - lum[b]) > params.silhouette_lum_jump)
                        & (rim[a] | rim[b]))
            src.append(g_node[a][ok])
            dst.append(g_node[b][ok])
    s_, d_ = np.concatenate(src), np.concatenate(dst)
    graph = coo_matrix((np.ones(len(s_), dtype=np.int8), (s_, d_)), shape=(n_nodes, n_nodes))
    n_comp, comp = connected_components(graph, directed=False)
    sizes = np.bincount(comp, minlength=n_comp)
    return np.where(sizes[comp] >= min_pixels, comp, -1)


def _components(idx: np.ndarray, z: np.ndarray, ch: np.ndarray, lum: np.ndarray,
                nrm: np.ndarray, pts: np.ndarray, node: np.ndarray, H: int, W: int,
                params: SegmentParams, min_pixels: int) -> np.ndarray:
    """Component label of every node (-1: in a component smaller than ``min_pixels``) of the
    grid graph whose 4-neighbour edges join nodes with no depth or colour jump and no concave
    crease (normals ``nrm`` turning away from each other by more than ``concave_deg`` where the
    surface folds inwards, as where two touching objects meet; a box's convex edges stay
    joined), and no lightness jump (``lum``: CIELAB L, more than ``silhouette_lum_jump``) where
    one side is a silhouette (its normal unknown or at a grazing angle to the view ray): the
    edge of a nearer object in front of one of the same chroma (a gray thermos before a white
    mug). idx: flat pixel index of each node in an H x W grid; pts: its point (m, camera
    frame); node: node of every pixel (-1: none)."""
    cos_crease = float(np.cos(np.radians(params.concave_deg)))
    ray = pts / np.maximum(norm_rows(pts)[:, None], 1e-9)
    facing = np.abs(np.einsum("ij,ij->i", nrm, ray))
    rim = ~(facing >= params.silhouette_facing)          # NaN (no normal) counts as rim
    n_nodes = len(idx)
    if n_nodes == 0:
        return np.zeros(0, dtype=np.int64)
    col = idx % W
    src, dst = [], []
    for step, ok_edge in ((1, col < W - 1), (W, idx < (H - 1) * W)):
        cand = np.flatnonzero(ok_edge)
        nb = node[idx[cand] + step]
        keep = nb >= 0
        a_, b_ = cand[keep], nb[keep]
        tau = params.depth_jump_m + params.depth_jump_per_m * np.minimum(z[a_], z[b_])
        dch = np.take(ch, a_, axis=0) - np.take(ch, b_, axis=0)
        ok = (np.abs(z[a_] - z[b_]) < tau) & \
            ((dch[:, 0] ** 2 + dch[:, 1] ** 2) < params.chroma_jump ** 2)
        if params.concave_deg < 180:
            na, nb_ = np.take(nrm, a_, axis=0), np.take(nrm, b_, axis=0)
            crease = np.einsum("ij,ij->i", na, nb_) < cos_crease
            e = np.flatnonzero(crease)     # the few edges that fold: inwards or outwards?
            ea, eb = a_[e], b_[e]
            crease[e] = np.einsum("ij,ij->i", nb_[e] - na[e],
                                  np.take(pts, eb, axis=0) - np.take(pts, ea, axis=0)) < 0
            ok &= ~crease            # NaN normals compare False: no cut without normals
        if params.silhouette_lum_jump > 0:
            ok &= ~((np.abs(lum[a_] - lum[b_]) > params.silhouette_lum_jump)
                    & (rim[a_] | rim[b_]))
        src.append(a_[ok])
        dst.append(b_[ok])
    s, d = np.concatenate(src), np.concatenate(dst)
    graph = coo_matrix((np.ones(len(s), dtype=np.int8), (s, d)), shape=(n_nodes, n_nodes))
    n_comp, comp = connected_components(graph, directed=False)
    sizes = np.bincount(comp, minlength=n_comp)
    return np.where(sizes[comp] >= min_pixels, comp, -1)
