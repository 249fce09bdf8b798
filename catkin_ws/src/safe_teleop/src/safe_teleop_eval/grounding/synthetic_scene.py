"""A small pybullet scene rendered once, for the oracle's tests, the CLI example and the benchmark.

A table and three objects (a yellow box, a red cylinder, a blue sphere) seen by a camera 1.4 m
above the floor, rendered headless with pybullet's TinyRenderer (``DIRECT``, no GPU). The frame
carries what the twin publishes: RGB, the metric depth, the organized cloud in the camera optical
frame, the segmentation (body ids) and the object table. This is not the twin (``safe_teleop.sim``);
it only shares ``projection``'s camera conventions with it.
"""

import math
from dataclasses import dataclass, field
from typing import Any, Dict, List, Sequence, Tuple

import numpy as np

from safe_teleop.grounding.projection import (
    CameraIntrinsics,
    cloud_from_depth,
    depth_from_opengl_buffer,
    opengl_projection_matrix,
    opengl_view_matrix,
)
from safe_teleop.native_output import import_quietly

NEAR_M = 0.05
FAR_M = 5.0


@dataclass
class SceneObject:
    """A primitive: shape "box" (size = half extents x, y, z m), "cylinder" (radius, length m,
    axis z) or "sphere" (radius m), pose position (m, world) + quaternion (x, y, z, w)."""

    name: str
    description: str
    shape: str
    size: Tuple[float, ...]
    position: Tuple[float, float, float]
    orientation: Tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)
    color: Tuple[float, float, float, float] = (0.5, 0.5, 0.5, 1.0)
    body_id: int = -1


@dataclass
class RenderedFrame:
    """One rendered camera frame (camera optical frame, metres)."""

    rgb: np.ndarray            # (H, W, 3) uint8
    depth_m: np.ndarray        # (H, W) float32 z in m, NaN where nothing was rendered
    cloud: np.ndarray          # (H, W, 3) float32 organized cloud, optical frame, m
    segmentation: np.ndarray   # (H, W) int32 pybullet body id, -1 background
    intrinsics: CameraIntrinsics
    T_world_camera: np.ndarray  # (4, 4) pose of the optical frame in the world
    objects: List[SceneObject] = field(default_factory=list)

    def object_table(self) -> List[Dict[str, Any]]:
        """The oracle's table: [{id, name, description}] (what the twin publishes)."""
        return [{"id": o.body_id, "name": o.name, "description": o.description}
                for o in self.objects]


def default_objects() -> List[SceneObject]:
    """Table + box + cylinder + sphere on it (world frame, table top at z = 0.75 m)."""
    yaw = math.radians(30.0)
    return [
        SceneObject("table", "wooden table", "box", (0.4, 0.6, 0.375), (0.9, 0.0, 0.375),
                    color=(0.55, 0.4, 0.25, 1.0)),
        SceneObject("yellow box", "yellow cardboard box", "box", (0.05, 0.07, 0.06),
                    (0.75, -0.25, 0.81), (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2)),
                    color=(0.9, 0.8, 0.1, 1.0)),
        SceneObject("ketchup", "red sauce bottle", "cylinder", (0.04, 0.2), (0.8, 0.0, 0.85),
                    color=(0.8, 0.1, 0.1, 1.0)),
        SceneObject("ball", "blue ball", "sphere", (0.06,), (0.75, 0.25, 0.81),
                    color=(0.1, 0.2, 0.9, 1.0)),
    ]


def look_at(eye: Sequence[float], target: Sequence[float]) -> np.ndarray:
    """T_world_optical (4x4) of a camera at ``eye`` looking at ``target`` (world, m), image
    rows downward (world z up)."""
    eye_v, target_v = np.asarray(eye, float), np.asarray(target, float)
    z = target_v - eye_v
    z /= np.linalg.norm(z)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    T = np.eye(4)
    T[:3, 0], T[:3, 1], T[:3, 2], T[:3, 3] = x, y, z, eye_v
    return T


def render_scene(objects: Sequence[SceneObject] = (), width: int = 320, height: int = 240,
                 fov_deg: float = 50.0, eye: Sequence[float] = (0.1, 0.0, 1.4),
                 target: Sequence[float] = (0.8, 0.0, 0.8)) -> RenderedFrame:
    """Build the scene in a fresh pybullet DIRECT client, render one frame, disconnect."""
    p = import_quietly("pybullet")
    objs = [SceneObject(**{k: getattr(o, k) for k in o.__dataclass_fields__})
            for o in (objects or default_objects())]
    client = p.connect(p.DIRECT)
    try:
        for o in objs:
            if o.shape == "box":
                vis = p.createVisualShape(p.GEOM_BOX, halfExtents=list(o.size), rgbaColor=o.color,
                                          physicsClientId=client)
            elif o.shape == "cylinder":
                vis = p.createVisualShape(p.GEOM_CYLINDER, radius=o.size[0], length=o.size[1],
                                          rgbaColor=o.color, physicsClientId=client)
            elif o.shape == "sphere":
                vis = p.createVisualShape(p.GEOM_SPHERE, radius=o.size[0], rgbaColor=o.color,
                                          physicsClientId=client)
            else:
                raise ValueError("unknown shape %r" % o.shape)
            o.body_id = p.createMultiBody(baseMass=0.0, baseVisualShapeIndex=vis,
                                          basePosition=list(o.position),
                                          baseOrientation=list(o.orientation),
                                          physicsClientId=client)
        K = CameraIntrinsics.from_vertical_fov(width, height, fov_deg)
        T = look_at(eye, target)
        _, _, rgba, depth_buf, seg = p.getCameraImage(
            width, height, viewMatrix=opengl_view_matrix(T),
            projectionMatrix=opengl_projection_matrix(K, NEAR_M, FAR_M),
            renderer=p.ER_TINY_RENDERER, physicsClientId=client)
    finally:
        p.disconnect(client)
    rgb = np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3].copy()
    depth = depth_from_opengl_buffer(np.asarray(depth_buf, dtype=np.float32).reshape(height, width),
                                     NEAR_M, FAR_M)
    segmentation = np.asarray(seg, dtype=np.int32).reshape(height, width)
    depth[segmentation < 0] = np.nan
    return RenderedFrame(rgb=rgb, depth_m=depth, cloud=cloud_from_depth(depth, K),
                         segmentation=segmentation, intrinsics=K, T_world_camera=T, objects=objs)
