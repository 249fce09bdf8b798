"""What a segment looks like: colour name, size, coarse shape, place on the table.

Frames: the camera optical frame for the points; the *view frame on the support plane* for
everything said about place and size (``Plane.basis``: left = the camera's -x on the plane,
away = its +z on the plane, up = the plane normal; origin at the camera's foot on the plane).
For a robot head looking straight ahead, left/away are the robot's left and forward.

Shape, from surface normals (central differences over ``NORMAL_STEP`` px of the organized
cloud) and fit residuals:

* sphere: many normals are tilted (neither vertical like a top nor horizontal like a side),
  and a least-squares sphere fits the points (residual, centre about a radius above the plane);
* box vs cylinder: the horizontal directions of the side normals. A box shows one or two faces
  90 degrees apart, so 4 * angle is the same for all of them (the mean resultant of
  exp(4i angle) is near 1); a cylinder's side normals sweep half a circle (resultant near 0).
  A circle fit to the side points (residual < 3 % of a radius that the points' span allows)
  is cylinder evidence: it turns a middling resultant to cylinder and a high one to "unsure"
  (a thin strip of a cylinder looks like one face);
* attributes: ``flat`` (height < 0.035 m or < 0.35 x width), ``tall`` (height > 1.8 x width).

Sizes (m): height = top of the segment above the plane (robust to a hidden bottom); length /
width = the footprint (box: the rectangle aligned with its faces; cylinder: 2 x circle radius;
sphere: 2 x sphere radius); volume from the primitive; elongation = longest / shortest extent.
"""

import math
from dataclasses import dataclass, field
from typing import Dict, List, Tuple

import numpy as np

from safe_teleop.grounding.pixels import colors
from safe_teleop.grounding.pixels.plane import Plane
from safe_teleop.grounding.pixels.segments import Segment
from safe_teleop.grounding.pixels.vec import cross_rows, norm_rows

NORMAL_STEP = 2
MAX_FIT_POINTS = 800   # fits and normals use at most this many evenly spread pixels
SHAPES = ("box", "cylinder", "sphere")
TILTED_SPHERE = 0.35     # this share of tilted normals: a sphere (boxes, cylinders show < 0.25)
MIN_TOP_FRACTION = 0.01      # this share of up-facing normals: its top is in view
MAX_OCCLUDED_FRACTION = 0.2   # a segment with more of its outline hidden: size unknown
NARROW_SPAN_M = 0.03     # a cut-off segment whose sides span less than this: shape not known
# the roundest primitives the fits name (``circle_ok``: radius < 0.2 m; ``sphere_fit``: < 0.3 m)
MAX_RADIUS_M = {"cylinder": 0.2, "sphere": 0.3}
FLAT_RADIUS_FACTOR = 1.5  # sides flatter than this x a shape's largest radius rule it out
MIN_FLAT_SPAN_M = 0.002   # ... over a span of at least this (side points ~2 px apart)


@dataclass
class Description:
    """One segment, described (metres; place in the view frame on the plane, see module)."""

    index: int
    pixels: int
    colour: str
    colour_distances: Dict[str, float]
    lab: Tuple[float, float, float]     # naming feature: (L lit, chromaticity a, b)
    shape: str
    shape_scores: Dict[str, float]
    height_m: float
    length_m: float
    width_m: float
    volume_m3: float
    elongation: float
    centre: Tuple[float, float]          # (left, away) on the plane, m
    distance_m: float                    # horizontal distance from the camera's foot, m
    attributes: List[str] = field(default_factory=list)   # flat, tall
    truncated: bool = False              # cut by the image border or hidden in part by a
                                         # nearer segment: its size is a lower bound
    top_fraction: float = 1.0            # share of its normals facing up (a visible top)
    shape_sure: bool = True              # False: the pixels do not show which shape it is
    base_hidden: bool = False            # only its top is seen (behind a nearer object): a
                                         # possible object, never an answer
    border: bool = False                 # cut by the image border
    occluded_fraction: float = 0.0       # share of its outline next to a nearer surface or
                                         # on the image border
    top_hidden: bool = False             # its top may be out of view: height a lower bound
    possible_shapes: Tuple[str, ...] = SHAPES   # when its shape is not seen: the shapes the
                                         # pixels do not rule out (``_possible_shapes``)
    evidence: Dict[str, float] = field(default_factory=dict)   # the shape cues (diagnosis)

    def height_known(self) -> bool:
        """Whether its height is measured, not a lower bound: nothing nearer just above it, not
        cut by the top border, its base not hidden, and either part of its top in view (up-
        facing normals, ``MIN_TOP_FRACTION``: the height of a flat top, or of a sphere's apex,
        is where it is seen) or hardly anything of it out of view."""
        if self._fitted("sphere"):
            return True              # a fitted sphere's height is its diameter
        if self.top_hidden or self.base_hidden:
            return False
        return self.top_fraction >= MIN_TOP_FRACTION or \
            self.occluded_fraction < MAX_OCCLUDED_FRACTION and \
            not (self.border and self.shape == "sphere")

    def size_known(self) -> bool:
        """Whether its volume is measured, not a lower bound: a fitted sphere, a fitted cylinder
        of known height, or its base in view and less than ``MAX_OCCLUDED_FRACTION`` of its
        outline next to a nearer surface or on the image border (a small overlap or a corner
        cut off hides little of it). Measured on dev: 0.74-1.31 x the true volume."""
        if self._fitted("sphere") or (self._fitted("cylinder") and self.height_known()):
            return True              # the fit gives the radius from the part in view
        return not (self.base_hidden or self.occluded_fraction >= MAX_OCCLUDED_FRACTION)

    def _fitted(self, shape: str) -> bool:
        """Whether it is that shape for sure and the fit of its radius held (a sphere fit; a
        circle fit of a cylinder's side points)."""
        key = {"sphere": "sphere_fit", "cylinder": "circle_ok"}[shape]
        return self.shape == shape and self.shape_sure and not self.base_hidden \
            and self.evidence.get(key, 0.0) > 0.5

    def is_panel(self, camera_height_m: float, back_edge_m: float) -> bool:
        """One vertical face without a top (although the camera is above it) standing at the
        back edge of the support plane (``back_edge_m``: farthest plane point, away axis):
        the visible strip of a wall or a shelf's back panel, not an object."""
        return (self.top_fraction < 0.02 and self.width_m < 0.01
                and self.height_m < camera_height_m - 0.1
                and self.centre[1] > back_edge_m - 0.04)

    def summary(self) -> str:
        """``"red cylinder (tall), 0.20 m high, 0.31 m left / 0.55 m away"``."""
        tags = self.attributes + (["top only"] if self.base_hidden else [])
        attrs = " (%s)" % ", ".join(tags) if tags else ""
        return "%s %s%s, %.2f m high, %.2f x %.2f m, at %.2f m left / %.2f m away" % (
            self.colour, self.shape, attrs, self.height_m, self.length_m, self.width_m,
            self.centre[0], self.centre[1])

    def as_dict(self) -> Dict[str, object]:
        return {"index": self.index, "pixels": self.pixels, "colour": self.colour,
                "lab": [round(float(v), 1) for v in self.lab], "shape": self.shape,
                "shape_scores": {k: round(v, 2) for k, v in self.shape_scores.items()},
                "height_m": round(self.height_m, 3), "length_m": round(self.length_m, 3),
                "width_m": round(self.width_m, 3), "volume_m3": round(self.volume_m3, 6),
                "elongation": round(self.elongation, 2),
                "centre_left_away_m": [round(c, 3) for c in self.centre],
                "distance_m": round(self.distance_m, 3), "attributes": list(self.attributes),
                "truncated": self.truncated, "shape_sure": self.shape_sure,
                "base_hidden": self.base_hidden, "border": self.border,
                "occluded_fraction": round(self.occluded_fraction, 3),
                "top_hidden": self.top_hidden, "possible_shapes": list(self.possible_shapes)}


def _normals(cloud: np.ndarray, seg: Segment) -> Tuple[np.ndarray, np.ndarray]:
    """Unit normals (M, 3) at the segment's pixels whose neighbours +-NORMAL_STEP are in it too
    (camera frame, oriented towards the camera), and the pixels' positions in ``seg``."""
    H, W = seg.shape_hw
    s = NORMAL_STEP
    v, u = np.divmod(seg.pixels, W)
    inside = (u >= s) & (u < W - s) & (v >= s) & (v < H - s)
    mask = np.zeros(H * W, dtype=bool)
    mask[seg.pixels] = True
    idx = np.flatnonzero(inside)
    if len(idx) > MAX_FIT_POINTS:
        idx = idx[np.linspace(0, len(idx) - 1, MAX_FIT_POINTS).astype(np.int64)]
    p = seg.pixels[idx]
    ok = mask[p - s] & mask[p + s] & mask[p - s * W] & mask[p + s * W]
    idx, p = idx[ok], p[ok]
    flat = cloud.reshape(-1, 3)
    du = np.take(flat, p + s, axis=0).astype(np.float64) - np.take(flat, p - s, axis=0)
    dv = np.take(flat, p + s * W, axis=0).astype(np.float64) - np.take(flat, p - s * W, axis=0)
    n = cross_rows(du, dv)
    norm = norm_rows(n)
    good = np.isfinite(norm) & (norm > 1e-12)
    n, idx = n[good] / norm[good, None], idx[good]
    flip = np.einsum("ij,ij->i", n, np.take(flat, p[good], axis=0).astype(np.float64)) > 0
    n[flip] *= -1.0
    return n, idx


def _col_min(a: np.ndarray) -> np.ndarray:
    """``a.min(axis=0)`` of an (N, k) array, column by column (exact; faster for small k)."""
    return np.array([a[:, j].min() for j in range(a.shape[1])])


def _col_max(a: np.ndarray) -> np.ndarray:
    """``a.max(axis=0)`` of an (N, k) array, column by column (exact; faster for small k)."""
    return np.array([a[:, j].max() for j in range(a.shape[1])])


def _fit_round(p: np.ndarray) -> Tuple[np.ndarray, float, float]:
    """Least-squares (Kasa) circle of (N, 2) or sphere of (N, 3) points: centre, radius and rms
    residual (m). |p - c|^2 = r^2 is linear in (c, r^2 - |c|^2)."""
    dim = p.shape[1]
    A = np.column_stack([2 * p, np.ones(len(p))])
    b = (p ** 2).sum(axis=1)
    sol, *_ = np.linalg.lstsq(A, b, rcond=None)
    c = sol[:dim]
    r = math.sqrt(max(sol[dim] + float(c @ c), 1e-12))
    res = np.linalg.norm(p - c, axis=1) - r
    return c, r, float(np.sqrt(np.mean(res ** 2)))


def _fit_round_trimmed(p: np.ndarray) -> Tuple[np.ndarray, float, float]:
    """``_fit_round``, then once more without the points farther than 2.5 rms (at least 2 mm)
    from the first fit (a neighbour's silhouette pixels, a hidden part's edge): centre, radius,
    rms of the kept points (m)."""
    c, r, rms = _fit_round(p)
    res = np.abs(np.linalg.norm(p - c, axis=1) - r)
    keep = res < max(2.5 * rms, 0.002)
    if np.count_nonzero(keep) >= max(10, int(0.7 * len(p))) and not keep.all():
        return _fit_round(p[keep])
    return c, r, rms


def _turn(ang: np.ndarray) -> float:
    """How far horizontal normal directions ``ang`` (rad) turn: the 2nd-98th percentile range
    of their deviations from the mean direction (rad)."""
    z = np.exp(1j * ang)
    dev = np.angle(z * np.conj(z.mean()))
    lo, hi = np.quantile(dev, [0.02, 0.98])
    return float(hi - lo)


def _possible_shapes(shape_sure: bool, n_sides: int, side_span: float, turn: float,
                     tilted: float) -> Tuple[str, ...]:
    """The shapes a segment may be when its shape is not seen: all of them, except that a side
    that does not bend cannot belong to a round primitive. On a cylinder (sphere) of radius r
    the side normals turn by span / r over a horizontal span of side points; sides spanning
    ``MIN_FLAT_SPAN_M`` or more that turn so little that r would be over
    ``FLAT_RADIUS_FACTOR`` x the largest radius the fits name (``MAX_RADIUS_M``), with no tilted
    normals (sphere evidence), rule the shape out. Noise only adds turn, so it keeps shapes
    possible (the safe side: a possible rival refuses a guess)."""
    if shape_sure:
        return SHAPES
    if n_sides < 10 or side_span < MIN_FLAT_SPAN_M or tilted >= TILTED_SPHERE:
        return SHAPES
    radius = side_span / max(turn, 1e-9)
    return tuple(s for s in SHAPES if s not in MAX_RADIUS_M
                 or radius <= FLAT_RADIUS_FACTOR * MAX_RADIUS_M[s])


def describe(seg: Segment, cloud: np.ndarray, plane: Plane) -> Description:
    """The description of one segment (see the module docstring)."""
    basis = plane.basis()
    foot = -plane.d * plane.normal
    n_all = len(seg.pixels)
    sel = np.linspace(0, n_all - 1, min(n_all, MAX_FIT_POINTS)).astype(np.int64)
    pts = seg.points[sel]
    uv_all = (seg.points - foot) @ basis[:2].T                 # (left, away), m
    uv = uv_all[sel]
    height = float(np.quantile(seg.heights[sel], 0.99))
    lab = colors.segment_feature(seg.lab[sel])
    dist = colors.name_distances(lab)
    colour = min(dist, key=dist.get)

    normals, nidx = _normals(cloud, seg)
    up_dot = np.abs(normals @ plane.normal) if len(normals) else np.zeros(0)
    tilted = float(np.mean((up_dot > 0.35) & (up_dot < 0.92))) if len(up_dot) else 0.0
    side = up_dot < 0.35
    r4 = 0.0
    theta0 = 0.0
    turn = math.pi
    if np.count_nonzero(side) >= 10:
        hn = normals[side] @ basis[:2].T
        ang = np.arctan2(hn[:, 1], hn[:, 0])
        z4 = np.exp(4j * ang).mean()
        r4 = float(abs(z4))
        theta0 = float(np.angle(z4)) / 4.0
        turn = _turn(ang)
    side_pts = uv_all[nidx[side]] if np.count_nonzero(side) >= 10 else uv
    centre_c, radius_c, rms_c = _fit_round(side_pts) if len(side_pts) >= 5 \
        else (uv.mean(axis=0), 0.0, 1.0)
    centre_s, radius_s, rms_s = _fit_round_trimmed(pts) if len(pts) >= 10 \
        else (pts.mean(axis=0), 0.0, 1.0)
    centre_s_h = float(plane.height(centre_s))

    sphere_fit = (rms_s < max(0.0015, 0.04 * radius_s)
                  and abs(centre_s_h - radius_s) < 0.25 * radius_s + 0.004
                  and 0.01 < radius_s < 0.3)
    if sphere_fit and tilted > 0.08:
        sphere = 1.0
    elif tilted >= TILTED_SPHERE:
        # boxes and cylinders show tops and sides, hardly any tilted normals: a sphere whose
        # points do not fit one (a part hidden, silhouette pixels of a neighbour)
        sphere = 0.8
    else:
        sphere = 0.3 * float(np.clip((tilted - 0.2) / 0.3, 0.0, 1.0))
    side_span = float(np.max(side_pts.max(axis=0) - side_pts.min(axis=0))) if len(side_pts) \
        else 0.0
    circle_ok = (0.01 < radius_c < 0.2 and rms_c < 0.03 * radius_c
                 and radius_c < 0.8 * side_span + 0.005)
    base = float(np.clip((r4 - 0.35) / 0.5, 0.0, 1.0))
    if circle_ok:
        boxness = min(base, 0.5) if r4 >= 0.9 else 0.3 * base
    else:
        boxness = max(base, 0.7) if r4 >= 0.6 else base
    scores = {"sphere": sphere, "box": (1 - sphere) * boxness,
              "cylinder": (1 - sphere) * (1 - boxness)}
    shape = max(scores, key=scores.get)
    n_sides = int(np.count_nonzero(side))
    # when the pixels do not show the shape, its scores are no evidence (``shape_sure``):
    # no side normals and no tilted ones; or a part cut off / hidden that leaves sides too
    # narrow to tell a face from a curved side (or a sphere fit without tilted normals)
    narrow = side_span < NARROW_SPAN_M
    shape_sure = not ((n_sides < 10 and tilted < TILTED_SPHERE)
                      or (seg.truncated and sphere < 1.0 and narrow)
                      or (seg.truncated and sphere_fit and tilted <= 0.08))
    possible = _possible_shapes(shape_sure, n_sides, side_span, turn, tilted)

    if shape == "box":
        c, s = math.cos(theta0), math.sin(theta0)
        rot = uv_all @ np.array([[c, -s], [s, c]])
        lo, hi = _col_min(rot), _col_max(rot)
        ext = hi - lo
        mid = 0.5 * (lo + hi)
        centre = (float(mid[0] * c - mid[1] * s), float(mid[0] * s + mid[1] * c))
        length, width = float(max(ext)), float(min(ext))
        volume = length * width * height
    elif shape == "cylinder":
        span = _col_max(uv_all) - _col_min(uv_all)
        r = radius_c if 0.0 < radius_c < 0.6 * float(max(span)) + 0.01 else 0.5 * float(max(span))
        centre = (float(centre_c[0]), float(centre_c[1]))
        length = width = 2 * r
        volume = math.pi * r * r * height
    else:
        cs = (centre_s - foot) @ basis[:2].T
        centre = (float(cs[0]), float(cs[1]))
        length = width = 2 * radius_s
        height = max(height, 2 * radius_s) if abs(height - 2 * radius_s) < radius_s else height
        volume = 4.0 / 3.0 * math.pi * radius_s ** 3
    extents = sorted([length, width, height])
    attributes = []
    if height < 0.035 or height < 0.35 * max(length, width):
        attributes.append("flat")
    if height > 1.8 * max(length, width):
        attributes.append("tall")
    return Description(index=seg.index, pixels=int(len(seg.pixels)), colour=colour,
                       colour_distances=dist, lab=tuple(float(v) for v in lab), shape=shape,
                       shape_scores=scores, height_m=height, length_m=length, width_m=width,
                       volume_m3=float(volume), elongation=extents[2] / max(extents[0], 1e-3),
                       centre=centre, distance_m=float(math.hypot(*centre)),
                       attributes=attributes, truncated=seg.truncated, shape_sure=shape_sure,
                       base_hidden=seg.base_hidden, border=seg.border,
                       occluded_fraction=seg.occluded_fraction, top_hidden=seg.top_hidden,
                       possible_shapes=possible,
                       top_fraction=float(np.mean(up_dot > 0.9)) if len(up_dot) else 0.0,
                       evidence={"r4": r4, "tilted": tilted, "sphere_fit": float(sphere_fit),
                                 "circle_ok": float(circle_ok), "sphere_rms_m": rms_s,
                                 "sphere_r_m": radius_s, "sphere_centre_h_m": centre_s_h,
                                 "circle_rms_m": rms_c, "circle_r_m": radius_c,
                                 "side_span_m": side_span, "sides": float(n_sides),
                                 "turn_rad": turn,
                                 "normals": float(len(up_dot))})
