"""A virtual RGB-D camera: single-view partial clouds of known shapes, with mask leakage.

Used by the tests and by ``safe-teleop bench mesh``. A pinhole camera (optical frame: z
forward, x right, y down) looks at one object standing on a table in front of a wall; rays
are cast with Open3D's RaycastingScene against trimesh shapes. The "segmentation mask" is the
object's pixels dilated by ``leak_px`` (so it takes a band of the table and of the
background), depth edges get flying pixels (depth mixed between the two sides), and every
depth gets Gaussian noise along its ray. Everything is metres; the world frame has z up.
"""

import dataclasses
import math
from typing import Optional, Sequence, Tuple

import numpy as np
import trimesh

TABLE_TOP_Z = 0.75  # m


@dataclasses.dataclass
class SyntheticCloud:
    """points_camera: the segmented (leaky, noisy) cloud, camera frame, (N, 3) m;
    T_world_camera: (4, 4); true_points_world: noise-free visible surface points of the
    object, world frame; object_mesh_world: the true object (trimesh, world frame)."""

    points_camera: np.ndarray
    T_world_camera: np.ndarray
    true_points_world: np.ndarray
    object_mesh_world: trimesh.Trimesh
    n_leak: int
    n_flying: int
    # the whole rendered window as an organized cloud (H, W, 3), camera frame, m, with the
    # same noise and flying pixels (NaN where a ray hit nothing); only with render(scene=True)
    scene_camera: Optional[np.ndarray] = None

    @property
    def true_hull_volume_m3(self) -> float:
        return float(self.object_mesh_world.convex_hull.volume)

    def whole_surface_world(self, n: int = 4000, seed: int = 0) -> np.ndarray:
        """(n, 3) points sampled evenly on the object's whole true surface, seen or not
        (world frame, m). For the concatenated L bracket, samples of one box's faces inside
        the other are inside the object too."""
        pts, _ = trimesh.sample.sample_surface(self.object_mesh_world, n, seed=seed)
        return np.asarray(pts, dtype=float)


def make_shape(kind: str) -> trimesh.Trimesh:
    """A test object resting on z = 0, centred on x = y = 0 (m).

    kinds: box, cylinder, sphere, flat_box (a book lying flat), small_box (5 cm cube),
    lshape (a non-convex L-shaped bracket), mug (a non-convex open annulus).
    """
    if kind == "box":
        m = trimesh.creation.box(extents=(0.12, 0.18, 0.22))
    elif kind == "cylinder":
        m = trimesh.creation.cylinder(radius=0.04, height=0.20, sections=48)
    elif kind == "sphere":
        m = trimesh.creation.icosphere(subdivisions=3, radius=0.07)
    elif kind == "flat_box":
        m = trimesh.creation.box(extents=(0.22, 0.16, 0.025))
    elif kind == "small_box":
        m = trimesh.creation.box(extents=(0.05, 0.05, 0.05))
    elif kind == "lshape":
        a = trimesh.creation.box(extents=(0.20, 0.06, 0.04))
        b = trimesh.creation.box(extents=(0.04, 0.06, 0.16))
        b.apply_translation((-0.08, 0.0, 0.06))
        m = trimesh.util.concatenate([a, b])
    elif kind == "mug":
        m = trimesh.creation.annulus(r_min=0.035, r_max=0.045, height=0.10, sections=48)
    else:
        raise ValueError("unknown shape %r" % kind)
    m.apply_translation((0.0, 0.0, -m.bounds[0][2]))
    return m


def look_at(eye: np.ndarray, target: np.ndarray) -> np.ndarray:
    """T_world_camera of an optical frame at ``eye`` looking at ``target`` (world z up)."""
    z = target - eye
    z = z / np.linalg.norm(z)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x = x / np.linalg.norm(x)
    y = np.cross(z, x)
    T = np.eye(4)
    T[:3, :3] = np.stack([x, y, z], axis=1)
    T[:3, 3] = eye
    return T


def _shift(a: np.ndarray, dy: int, dx: int, fill) -> np.ndarray:
    out = np.full_like(a, fill)
    h, w = a.shape
    ys, yd = (slice(0, h - dy), slice(dy, h)) if dy >= 0 else (slice(-dy, h), slice(0, h + dy))
    xs, xd = (slice(0, w - dx), slice(dx, w)) if dx >= 0 else (slice(-dx, w), slice(0, w + dx))
    out[yd, xd] = a[ys, xs]
    return out


def render(kind: str = "box", n_points: Optional[int] = None, noise_m: float = 0.003,
           leak_px: int = 3, flying_prob: float = 0.7, distance_m: float = 0.9,
           azimuth_deg: float = 25.0, elevation_deg: float = 35.0, yaw_deg: float = 20.0,
           seed: int = 0, mesh: Optional[trimesh.Trimesh] = None,
           occluders: Sequence[trimesh.Trimesh] = (), scene: bool = False,
           occluder_fn=None) -> SyntheticCloud:
    """Render one segmented object cloud; see the module docstring.

    occluders: further meshes in the world frame (other objects, a shelf board) that may
    hide part of the object; occluder_fn(obj_world, eye, T_world_camera) -> meshes builds
    them from the placed object and the camera instead (both are added to the ray scene; the
    object's mask is what the camera sees of it). scene: also return the whole rendered
    window as an organized cloud (``SyntheticCloud.scene_camera``). Neither changes the
    random draws, so a view without them is the same as before.

    n_points: target number of object pixels (the camera's focal length is scaled to
    get about that many, as a higher-resolution or closer camera would); None: a 640x480
    Xtion-like camera (f = 525 px).
    """
    import open3d as o3d

    rng = np.random.default_rng(seed)
    obj = (mesh if mesh is not None else make_shape(kind)).copy()
    rot = trimesh.transformations.rotation_matrix(math.radians(yaw_deg), (0, 0, 1))
    obj.apply_transform(rot)
    obj.apply_translation((0.0, 0.0, TABLE_TOP_Z))
    table = trimesh.creation.box(extents=(1.6, 1.6, 0.05))
    table.apply_translation((0.0, 0.0, TABLE_TOP_Z - 0.025))
    wall = trimesh.creation.box(extents=(4.0, 0.05, 3.0))

    center = obj.bounds.mean(axis=0)
    az, el = math.radians(azimuth_deg), math.radians(elevation_deg)
    direction = np.array([-math.sin(az) * math.cos(el), -math.cos(az) * math.cos(el),
                          math.sin(el)])
    eye = center + distance_m * direction
    T = look_at(eye, center)
    # wall 0.6 m behind the object, facing the camera
    back = -direction.copy()
    back[2] = 0.0
    back /= np.linalg.norm(back)
    wall.apply_transform(trimesh.transformations.rotation_matrix(
        math.atan2(back[1], back[0]) - math.pi / 2, (0, 0, 1)))
    wall.apply_translation(center + 0.6 * back + (0, 0, 0.0))

    extra = list(occluders)
    if occluder_fn is not None:
        extra += list(occluder_fn(obj, eye, T))
    rays_scene = o3d.t.geometry.RaycastingScene()
    ids = [rays_scene.add_triangles(np.asarray(m.vertices, np.float32),
                                    np.asarray(m.faces, np.uint32))
           for m in [obj, table, wall] + extra]

    # pixel window around the object's projection
    corners = trimesh.bounds.corners(obj.bounds)
    cam = (corners - T[:3, 3]) @ T[:3, :3]
    u, v = cam[:, 0] / cam[:, 2], cam[:, 1] / cam[:, 2]  # normalised image coordinates
    pad = 0.15 * max(u.max() - u.min(), v.max() - v.min())
    u0, u1, v0, v1 = u.min() - pad, u.max() + pad, v.min() - pad, v.max() + pad

    def cast(f: float):
        w = max(8, int(math.ceil((u1 - u0) * f)))
        h = max(8, int(math.ceil((v1 - v0) * f)))
        uu, vv = np.meshgrid(u0 + (np.arange(w) + 0.5) / f, v0 + (np.arange(h) + 0.5) / f)
        d_cam = np.stack([uu, vv, np.ones_like(uu)], axis=-1)
        d_cam /= np.linalg.norm(d_cam, axis=-1, keepdims=True)
        d_world = d_cam @ T[:3, :3].T
        rays = np.concatenate([np.broadcast_to(T[:3, 3], d_world.shape), d_world], axis=-1)
        ans = rays_scene.cast_rays(o3d.core.Tensor(rays.astype(np.float32)))
        return d_cam, ans["t_hit"].numpy().astype(np.float64), ans["geometry_ids"].numpy()

    f = 525.0
    d_cam, t_hit, gid = cast(f)
    if n_points is not None:
        n_obj = max(1, int((gid == ids[0]).sum()))
        f *= math.sqrt(n_points / n_obj) * 1.02
        d_cam, t_hit, gid = cast(f)
    hit = np.isfinite(t_hit)
    t_hit = np.where(hit, t_hit, 10.0)
    obj_mask = gid == ids[0]

    mask = obj_mask.copy()
    for _ in range(leak_px):
        grown = mask.copy()
        for dy, dx in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            grown |= _shift(mask, dy, dx, False)
        mask = grown
    mask &= hit

    # flying pixels: at depth edges inside the mask, depth mixes the two sides
    depth = t_hit.copy()
    flying = np.zeros_like(mask)
    far_side = np.zeros_like(t_hit)
    for dy, dx in ((1, 0), (-1, 0), (0, 1), (0, -1)):
        nb = _shift(t_hit, dy, dx, np.nan)
        edge = mask & np.isfinite(nb) & (np.abs(nb - t_hit) > 0.04)
        new = edge & ~flying & (rng.random(t_hit.shape) < flying_prob)
        far_side = np.where(new, nb, far_side)
        flying |= new
    mix = rng.random(t_hit.shape)
    depth = np.where(flying, t_hit + mix * (far_side - t_hit), depth)
    depth = depth + rng.normal(0.0, noise_m, depth.shape)

    sel = mask.copy()
    if n_points is not None:
        n_obj = int(obj_mask.sum())
        if n_obj > n_points:  # thin out all masked pixels evenly to reach n_points object pixels
            sel &= rng.random(sel.shape) < n_points / n_obj
    points_camera = d_cam[sel] * depth[sel, None]
    true_cam = d_cam[obj_mask] * t_hit[obj_mask, None]
    true_world = true_cam @ T[:3, :3].T + T[:3, 3]
    order = rng.permutation(len(points_camera))
    scene_camera = None
    if scene:
        scene_camera = np.where(hit[..., None], d_cam * depth[..., None], np.nan)
    return SyntheticCloud(points_camera=points_camera[order], T_world_camera=T,
                          true_points_world=true_world, object_mesh_world=obj,
                          n_leak=int((sel & ~obj_mask).sum()), n_flying=int((sel & flying).sum()),
                          scene_camera=scene_camera)


def shapes() -> Tuple[str, ...]:
    return ("box", "cylinder", "sphere", "flat_box", "small_box", "lshape", "mug")
