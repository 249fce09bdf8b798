"""The whole-object evaluation set of the mesher: single and multi-view clouds with truth.

Issue 16: the obstacle is the whole object, not the side the camera sees. Each case is one
object standing on the table of the virtual depth camera (``safe_teleop_eval.meshing.synthetic``:
Gaussian depth noise, flying pixels, a mask dilated into the table and the wall), seen from
one or several views, with two truths:

* ``true_points_world`` of each view: the noise-free *visible* surface (what the camera hit);
* ``whole_surface_world``: the object's *whole* true surface, sampled evenly by area (parts of
  a compound object that lie inside another part are not surface and are left out).

Shapes: box, cylinder, sphere, capsule (lying on its side), a drill-like compound (body,
chuck, handle, battery; non-convex), an irregular convex polytope and an irregular
non-convex polytope (three convex lumps in a bent row). Views: from above (elevation 70 deg),
oblique (35 deg), from the side (10 deg) and grazing (3 deg, the camera just above the
table). The case list is fixed here (names, angles, seeds) and written before the completion
code it measures; ``dev_cases`` / ``dev_multiview_cases`` are a separate development set
(other seeds, other object sizes, other angles) for tuning. Units: metres, degrees; the world
frame has z up, the table top at ``synthetic.TABLE_TOP_Z``.
"""

import dataclasses
import math
from typing import List, Optional, Sequence, Tuple

import numpy as np
import trimesh

from safe_teleop_eval.meshing import synthetic

EVAL_SHAPES = ("box", "cylinder", "sphere", "capsule", "drill", "polytope",
               "nonconvex_polytope")
ELEVATIONS = {"above": 70.0, "oblique": 35.0, "side": 10.0, "grazing": 3.0}  # deg


def shape_parts(kind: str, variant: int = 0, scale: float = 1.0) -> List[trimesh.Trimesh]:
    """The convex parts of an evaluation shape (m), resting on z = 0, centred on x = y = 0.

    variant: seed of the irregular polytopes (another variant, another polytope);
    scale: uniform size factor (the development set uses other sizes).
    """
    rng = np.random.default_rng(1000 + variant)
    if kind == "box":
        parts = [trimesh.creation.box(extents=(0.12, 0.18, 0.22))]
    elif kind == "cylinder":
        parts = [trimesh.creation.cylinder(radius=0.04, height=0.20, sections=48)]
    elif kind == "sphere":
        parts = [trimesh.creation.icosphere(subdivisions=3, radius=0.07)]
    elif kind == "capsule":  # lying on its side, axis along x (a bottle, a can on its side)
        cap = trimesh.creation.capsule(height=0.14, radius=0.04, count=[24, 24])
        cap.apply_transform(trimesh.transformations.rotation_matrix(math.pi / 2, (0, 1, 0)))
        parts = [cap]
    elif kind == "drill":  # body along x, chuck in front, handle down, battery at the bottom
        body = trimesh.creation.cylinder(radius=0.032, height=0.17, sections=32)
        body.apply_transform(trimesh.transformations.rotation_matrix(math.pi / 2, (0, 1, 0)))
        body.apply_translation((0.0, 0.0, 0.20))
        chuck = trimesh.creation.cylinder(radius=0.014, height=0.05, sections=24)
        chuck.apply_transform(trimesh.transformations.rotation_matrix(math.pi / 2, (0, 1, 0)))
        chuck.apply_translation((0.105, 0.0, 0.20))
        handle = trimesh.creation.box(extents=(0.04, 0.035, 0.13))
        handle.apply_translation((-0.03, 0.0, 0.11))
        battery = trimesh.creation.box(extents=(0.09, 0.075, 0.05))
        battery.apply_translation((-0.025, 0.0, 0.025))
        parts = [body, chuck, handle, battery]
    elif kind == "polytope":
        parts = [_random_polytope(rng, (0.08, 0.06, 0.07), 24)]
    elif kind == "nonconvex_polytope":  # three lumps in a bent row: an L / boomerang
        parts = []
        for center in ((-0.07, -0.02, 0.0), (0.0, 0.03, 0.0), (0.07, -0.03, 0.02)):
            lump = _random_polytope(rng, (0.045, 0.04, 0.05), 16)
            lump.apply_translation(center)
            parts.append(lump)
    else:
        raise ValueError("unknown evaluation shape %r" % kind)
    parts = [p.copy() for p in parts]
    low = min(float(p.bounds[0][2]) for p in parts)
    for p in parts:
        p.apply_translation((0.0, 0.0, -low))
        if scale != 1.0:
            p.apply_scale(scale)
    return parts


def _random_polytope(rng: np.random.Generator, semi_axes: Tuple[float, float, float],
                     n: int) -> trimesh.Trimesh:
    """The convex hull of ``n`` random points on an ellipsoid with radial jitter (m)."""
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    pts = d * np.asarray(semi_axes) * rng.uniform(0.7, 1.0, size=(n, 1))
    return trimesh.convex.convex_hull(pts)


def shape_mesh(kind: str, variant: int = 0, scale: float = 1.0) -> trimesh.Trimesh:
    """One mesh of the shape's parts (overlapping parts simply concatenated: ray casting
    sees the union)."""
    parts = shape_parts(kind, variant, scale)
    return parts[0] if len(parts) == 1 else trimesh.util.concatenate(parts)


def whole_surface(parts: Sequence[trimesh.Trimesh], n: int, seed: int) -> np.ndarray:
    """(n', 3) points sampled evenly (by area) on the whole surface of the union of convex
    ``parts``: samples strictly inside another part (> 0.1 mm) are no surface and dropped."""
    areas = np.array([p.area for p in parts])
    counts = np.maximum(1, np.round(n * areas / areas.sum()).astype(int))
    out = []
    for i, (part, k) in enumerate(zip(parts, counts)):
        pts, _ = trimesh.sample.sample_surface(part, int(k), seed=seed + i)
        keep = np.ones(len(pts), dtype=bool)
        for j, other in enumerate(parts):
            if j == i:
                continue
            hull = other.convex_hull
            normals = hull.face_normals
            offsets = np.einsum("ij,ij->i", normals, hull.triangles[:, 0])
            inside = (pts @ normals.T - offsets).max(axis=1) < -1e-4
            keep &= ~inside
        out.append(pts[keep])
    return np.vstack(out)


@dataclasses.dataclass(frozen=True)
class View:
    """One camera view: azimuth and elevation of the camera about the object (deg), its
    distance from the object's centre (m); seed of the noise."""

    azimuth_deg: float
    elevation_deg: float
    distance_m: float
    seed: int


@dataclasses.dataclass(frozen=True)
class Case:
    """One evaluation case: a shape at a yaw (deg) seen from one or more views."""

    name: str
    shape: str
    angle: str  # above | oblique | side | grazing | mixed
    yaw_deg: float
    views: Tuple[View, ...]
    variant: int = 0
    scale: float = 1.0
    noise_m: float = 0.003


@dataclasses.dataclass
class RenderedCase:
    """A case's clouds (one per view, camera frame) and its truth (world frame)."""

    case: Case
    clouds: List[synthetic.SyntheticCloud]
    whole_surface_world: np.ndarray
    object_mesh_world: trimesh.Trimesh

    @property
    def true_hull_volume_m3(self) -> float:
        return float(self.object_mesh_world.convex_hull.volume)


def _single(prefix: str, seed0: int, elevations: dict, azimuths: Sequence[float],
            yaws: Sequence[float], distances: Sequence[float], variant0: int,
            scales: Optional[Sequence[float]] = None, reps: int = 2) -> List[Case]:
    cases = []
    k = 0
    for shape in EVAL_SHAPES:
        for angle, el in elevations.items():
            for rep in range(reps):
                az = azimuths[(rep + k) % len(azimuths)]
                yaw = yaws[(rep + 2 * k) % len(yaws)]
                dist = distances[(rep + k) % len(distances)]
                scale = 1.0 if scales is None else scales[(rep + k) % len(scales)]
                seed = seed0 + 17 * k + rep
                cases.append(Case("%s/%s/%s/%d" % (prefix, shape, angle, rep), shape, angle,
                                  yaw, (View(az, el, dist, seed),), variant=variant0 + rep,
                                  scale=scale))
            k += 1
    return cases


def eval_cases() -> List[Case]:
    """The held evaluation set: 7 shapes x 4 view angles x 2 azimuth/yaw draws = 56 single
    views (the same list every run)."""
    return _single("eval", 100, ELEVATIONS, azimuths=(25.0, -50.0, 110.0, 0.0),
                   yaws=(20.0, 65.0, 0.0, 140.0, 95.0), distances=(0.9, 1.1, 0.75),
                   variant0=0)


def dev_cases() -> List[Case]:
    """The development set (tuning only, reported apart): other angles, seeds, sizes and
    polytopes; 7 shapes x 3 angles x 2 = 42 single views."""
    return _single("dev", 5000, {"above": 55.0, "side": 18.0, "grazing": 6.0},
                   azimuths=(40.0, -15.0, 160.0), yaws=(10.0, 50.0, 120.0, 80.0),
                   distances=(0.8, 1.0, 1.25), variant0=50, scales=(0.8, 1.2, 1.0))


def _multi(prefix: str, seed0: int, spreads: Sequence[Tuple[str, Sequence[float]]],
           el: Sequence[float], az0: Sequence[float], yaws: Sequence[float], variant0: int,
           scales: Optional[Sequence[float]] = None) -> List[Case]:
    cases = []
    k = 0
    for shape in EVAL_SHAPES:
        for label, offsets in spreads:
            base = az0[k % len(az0)]
            elev = el[k % len(el)]
            views = tuple(View(base + off, elev + (5.0 if i % 2 else 0.0), 0.9 + 0.1 * (i % 3),
                               seed0 + 31 * k + i) for i, off in enumerate(offsets))
            scale = 1.0 if scales is None else scales[k % len(scales)]
            cases.append(Case("%s/%s/%s" % (prefix, shape, label), shape, "mixed",
                              yaws[k % len(yaws)], views, variant=variant0 + k % 2, scale=scale))
            k += 1
    return cases


def multiview_cases() -> List[Case]:
    """Held multi-view cases: each shape seen from 2 views 90 deg apart, 2 views 60 deg apart
    and 3 views spread over 240 deg (elevations 20-40 deg)."""
    return _multi("mv", 300, (("2views_90", (0.0, 90.0)), ("2views_60", (0.0, 60.0)),
                              ("3views_240", (0.0, 120.0, 240.0))),
                  el=(30.0, 20.0, 35.0), az0=(10.0, -35.0, 70.0, 150.0),
                  yaws=(15.0, 70.0, 130.0), variant0=0)


def dev_multiview_cases() -> List[Case]:
    """Development multi-view cases (tuning only)."""
    return _multi("mvdev", 7000, (("2views_75", (0.0, 75.0)), ("3views_180", (0.0, 90.0, 180.0))),
                  el=(25.0, 40.0), az0=(-20.0, 45.0, 100.0), yaws=(35.0, 100.0),
                  variant0=50, scales=(0.85, 1.15))


def render_case(case: Case, n_points: Optional[int] = None, n_surface: int = 20000,
                **render_kwargs) -> RenderedCase:
    """Render every view of ``case`` (``synthetic.render``, the object at the same world pose
    in each) and sample its whole true surface (``n_surface`` points, world frame)."""
    parts = shape_parts(case.shape, case.variant, case.scale)
    mesh = parts[0] if len(parts) == 1 else trimesh.util.concatenate(parts)
    clouds = [synthetic.render(mesh=mesh, n_points=n_points, noise_m=case.noise_m,
                               distance_m=v.distance_m, azimuth_deg=v.azimuth_deg,
                               elevation_deg=v.elevation_deg, yaw_deg=case.yaw_deg,
                               seed=v.seed, **render_kwargs) for v in case.views]
    world_parts = []
    rot = trimesh.transformations.rotation_matrix(math.radians(case.yaw_deg), (0, 0, 1))
    for p in parts:
        q = p.copy()
        q.apply_transform(rot)
        q.apply_translation((0.0, 0.0, synthetic.TABLE_TOP_Z))
        world_parts.append(q)
    surface = whole_surface(world_parts, n_surface, seed=_stable_seed(case.name))
    return RenderedCase(case=case, clouds=clouds, whole_surface_world=surface,
                        object_mesh_world=clouds[0].object_mesh_world)


def _stable_seed(name: str) -> int:
    """A seed from the case name that does not change between Python runs."""
    return sum((i + 1) * ord(c) for i, c in enumerate(name)) % 100003
