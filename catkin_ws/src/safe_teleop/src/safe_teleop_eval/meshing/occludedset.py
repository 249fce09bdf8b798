"""The occluded evaluation set of the mesher: single views of objects partly hidden.

Issue 16 (session 5): an object that stands behind another object, beside a cabinet side or
under a shelf board is seen only in part, and the part hidden *behind the occluder* (nearer to
the camera than the object) is as much the obstacle as its back. ``evalset`` has no occluder;
this set has one in every view. The object, the table, the wall, the noise, the flying pixels
and the leaky mask are those of ``evalset`` / ``synthetic``; each view adds one occluder,
placed from the camera's pose so that it hides a stated share of the object:

* ``board_top``: a shelf board 2 cm thick, its underside 1.5 cm above the object's top,
  reaching from 0.3 m behind the object towards the camera until the line of sight to the
  object's axis at ``frac`` x its height below the top passes under its front edge (the top
  ``frac`` of the object is hidden behind the board; only where the camera is above it:
  views from above and oblique);
* ``panel_low``: a vertical panel (2 cm thick, 0.6 m wide, across the line of sight) standing on
  the table between the camera and the object, ``ρ + 8 cm`` in front of the object's centre
  (ρ: its largest horizontal radius), as high as the line of sight to the object's axis at
  ``frac`` x its height: the lower ``frac`` is hidden;
* ``panel_side``: a tall vertical panel at the same place whose edge is on the line of sight
  to the point ``g`` x ρ beside the axis (g = ``frac`` - 0.5, the side alternates): about
  ``frac`` of the object's width is hidden, top to bottom;
* ``object``: another object, a box 10 cm x 10 cm standing at the same place, its inner edge
  where ``panel_side`` has its edge, as high as ``panel_low`` for ``frac``: one lower corner
  of the view is hidden.

Each view's ``SyntheticCloud`` carries the whole rendered window as an organized cloud
(``scene_camera``): what a mesher may read of the occluder. Truth: ``whole_surface_world``
(the object's whole surface, as in ``evalset``) and ``true_points_world`` (what the camera
saw of the object). The case list is fixed here (names, angles, seeds, occluders) and was
committed before the occluder-aware completion it measures; ``dev_occluded_cases`` is a
separate development set (other seeds, sizes and elevations), reported apart. Units:
metres, degrees; world frame z up, the table top at ``synthetic.TABLE_TOP_Z``.
"""

import dataclasses
import math
from typing import List, Sequence

import numpy as np
import trimesh

from safe_teleop_eval.meshing import synthetic
from safe_teleop_eval.meshing.evalset import (
    ELEVATIONS,
    EVAL_SHAPES,
    Case,
    RenderedCase,
    View,
    _stable_seed,
    shape_parts,
    whole_surface,
)

OCCLUDERS = ("board_top", "panel_low", "panel_side", "object")
# occluders that can hide part of a view from the camera's height (a board above the object
# hides nothing from a camera below it)
HIGH_VIEW_OCCLUDERS = ("board_top", "panel_low", "panel_side", "object")
LOW_VIEW_OCCLUDERS = ("panel_low", "panel_side", "object")


@dataclasses.dataclass(frozen=True)
class OccludedCase:
    """An ``evalset.Case`` (one view) with its occluder: kind (one of OCCLUDERS), frac (the
    share of the object it is placed to hide, 0..1), side (+1 / -1: which side a side
    occluder stands on, seen from the camera)."""

    case: Case
    occluder: str
    frac: float
    side: int = 1

    @property
    def name(self) -> str:
        return self.case.name

    @property
    def shape(self) -> str:
        return self.case.shape

    @property
    def angle(self) -> str:
        return self.case.angle


def _frame(obj: trimesh.Trimesh, eye: np.ndarray):
    """The object's centre c, the unit horizontal direction d from it to the camera, the
    horizontal unit l to the camera's left of it, the horizontal distance D (m) from c to the
    camera, the object's largest horizontal radius rho (m), its top z (m)."""
    c = obj.bounds.mean(axis=0)
    d = np.array([eye[0] - c[0], eye[1] - c[1], 0.0])
    D = float(np.linalg.norm(d))
    d = d / max(D, 1e-9)
    left = np.cross([0.0, 0.0, 1.0], d)
    rho = float(np.linalg.norm(obj.vertices[:, :2] - c[:2], axis=1).max())
    return c, d, left, D, rho, float(obj.bounds[1][2])


def _box(extents, center, d: np.ndarray) -> trimesh.Trimesh:
    """A box (extents along d, across d, up; m) centred at ``center`` (world), turned so its
    first axis is the horizontal direction d."""
    b = trimesh.creation.box(extents=extents)
    b.apply_transform(trimesh.transformations.rotation_matrix(math.atan2(d[1], d[0]),
                                                              (0, 0, 1)))
    b.apply_translation(center)
    return b


def occluder_meshes(kind: str, frac: float, side: int, obj: trimesh.Trimesh,
                    eye: np.ndarray) -> List[trimesh.Trimesh]:
    """The occluder of one view (world frame), from the placed object and the camera's
    position ``eye`` (see the module docstring)."""
    c, d, left, D, rho, top = _frame(obj, eye)
    table = synthetic.TABLE_TOP_Z
    height = top - table
    s = min(rho + 0.08, 0.6 * D)  # horizontal distance of a standing occluder from c
    if kind == "board_top":
        z_b = top + 0.015
        z_h = top - frac * height
        if eye[2] <= z_b + 0.01:
            raise ValueError("board_top needs the camera above the board")
        s_b = D * (z_b - z_h) / (eye[2] - z_h)  # where the line of sight meets the underside
        back = rho + 0.3
        length = back + s_b
        center = c + d * (0.5 * (s_b - back))
        center[2] = z_b + 0.01
        return [_box((length, 0.8, 0.02), center, d)]
    if kind in ("panel_low", "object"):
        z_h = table + frac * height
        z_top = z_h + (eye[2] - z_h) * s / D
    if kind == "panel_low":
        center = c + d * s
        center[2] = 0.5 * (table + z_top)
        return [_box((0.02, 0.6, z_top - table), center, d)]
    g = side * (frac - 0.5)
    edge = g * rho * (D - s) / D  # lateral offset (along left) of the edge at distance s
    if kind == "panel_side":
        z_top = max(eye[2], top) + 0.3
        width = 0.5
        center = c + d * s + left * (edge + side * 0.5 * width)
        center[2] = 0.5 * (table + z_top)
        return [_box((0.02, width, z_top - table), center, d)]
    if kind == "object":
        width = 0.10
        center = c + d * s + left * (edge + side * 0.5 * width)
        center[2] = 0.5 * (table + z_top)
        return [_box((0.10, width, z_top - table), center, d)]
    raise ValueError("unknown occluder %r" % kind)


def _cases(prefix: str, seed0: int, elevations: dict, azimuths: Sequence[float],
           yaws: Sequence[float], distances: Sequence[float], fracs: Sequence[float],
           variant0: int, scales: Sequence[float] = (1.0,), reps: int = 2
           ) -> List[OccludedCase]:
    cases = []
    k = 0
    n = 0  # the case's index: the occluder kind cycles with it, its share with n // kinds
    for shape in EVAL_SHAPES:
        for angle, el in elevations.items():
            kinds = HIGH_VIEW_OCCLUDERS if el >= 30.0 else LOW_VIEW_OCCLUDERS
            for rep in range(reps):
                az = azimuths[(rep + k) % len(azimuths)]
                yaw = yaws[(rep + 2 * k) % len(yaws)]
                dist = distances[(rep + k) % len(distances)]
                scale = scales[(rep + k) % len(scales)]
                seed = seed0 + 17 * k + rep
                kind = kinds[n % len(kinds)]
                frac = fracs[(n // len(kinds)) % len(fracs)]
                case = Case("%s/%s/%s/%d" % (prefix, shape, angle, rep), shape, angle, yaw,
                            (View(az, el, dist, seed),), variant=variant0 + rep, scale=scale)
                cases.append(OccludedCase(case, kind, frac, side=1 if (n // 2) % 2 else -1))
                n += 1
            k += 1
    return cases


def occluded_cases() -> List[OccludedCase]:
    """The held occluded evaluation set: 7 shapes x 4 view angles (above, oblique, side,
    grazing) x 2 draws = 56 single views, each with one occluder hiding 30-60 % of the
    object (the same list every run)."""
    return _cases("occ", 400, ELEVATIONS, azimuths=(15.0, -40.0, 95.0, 160.0),
                  yaws=(10.0, 55.0, 130.0, 0.0, 85.0), distances=(0.9, 1.0, 0.8),
                  fracs=(0.3, 0.45, 0.6), variant0=0)


def dev_occluded_cases() -> List[OccludedCase]:
    """The occluded development set (tuning only, reported apart): other elevations, seeds,
    sizes and polytopes; 7 shapes x 3 angles x 1 = 21 single views."""
    return _cases("occdev", 8000, {"above": 55.0, "side": 18.0, "grazing": 6.0},
                  azimuths=(-25.0, 60.0, 135.0), yaws=(40.0, 100.0, 160.0),
                  distances=(0.85, 1.1), fracs=(0.35, 0.5, 0.55), variant0=60,
                  scales=(0.9, 1.15, 1.0), reps=1)


def render_occluded(oc: OccludedCase, n_points=None, n_surface: int = 20000) -> RenderedCase:
    """Render the view of ``oc`` with its occluder (``scene_camera`` kept) and sample the
    object's whole true surface (world frame)."""
    case = oc.case
    parts = shape_parts(case.shape, case.variant, case.scale)
    mesh = parts[0] if len(parts) == 1 else trimesh.util.concatenate(parts)
    v = case.views[0]

    def build(obj, eye, _T):
        return occluder_meshes(oc.occluder, oc.frac, oc.side, obj, eye)

    cloud = synthetic.render(mesh=mesh, n_points=n_points, noise_m=case.noise_m,
                             distance_m=v.distance_m, azimuth_deg=v.azimuth_deg,
                             elevation_deg=v.elevation_deg, yaw_deg=case.yaw_deg, seed=v.seed,
                             occluder_fn=build, scene=True)
    world_parts = []
    rot = trimesh.transformations.rotation_matrix(math.radians(case.yaw_deg), (0, 0, 1))
    for p in parts:
        q = p.copy()
        q.apply_transform(rot)
        q.apply_translation((0.0, 0.0, synthetic.TABLE_TOP_Z))
        world_parts.append(q)
    surface = whole_surface(world_parts, n_surface, seed=_stable_seed(case.name))
    return RenderedCase(case=case, clouds=[cloud], whole_surface_world=surface,
                        object_mesh_world=cloud.object_mesh_world)
