"""The head RGB-D camera of the twin (TIAGo's xtion), rendered by pybullet.

The camera sits on the ``xtion_rgb_optical_frame`` link (optical convention: x right, y down,
z forward). Intrinsics are those of a pinhole with square pixels and the xtion's horizontal field
of view (about 58 degrees at 640x480; the default here is 320x240 for speed). Pixel centres are
at integer coordinates, as in ROS CameraInfo, so ``cx = (width - 1) / 2``.

``render`` returns RGB (uint8, HxWx3), depth along the optical axis (float32, m, NaN where
nothing was hit), the segmentation (int32 pybullet body ids, -1 background) and the organized
point cloud (HxWx3 float32, metres, in the optical frame; NaN where there is no depth), i.e. a
depth image registered to the RGB image by construction.

Speed: TinyRenderer (CPU) transforms every triangle of every visual shape, and the TIAGo++'s
meshes cost most of a frame although most of the robot (base, torso, the arms when lowered) is
outside the head camera's view. With ``cull_links`` each robot link whose bounding sphere (its
collision AABB's, which holds the visual mesh on this robot, grown by ``cull_margin_m``) lies
entirely outside the view frustum is hidden for the render and shown again right after, so the
image, depth and segmentation are the same as without culling (tests/core/test_sim_twin.py
compares them pixel for pixel), only faster.
"""

import math
from dataclasses import dataclass
from typing import Dict, List, Optional, Tuple

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.rotations import to_matrix as quat_to_matrix
from safe_teleop.sim.twin.robot import Twin

OPTICAL_FRAME = "xtion_rgb_optical_frame"


@dataclass
class CameraParams:
    """Camera settings (see config/sim.yaml)."""

    width: int = 320  # px (TIAGo's xtion: 640)
    height: int = 240  # px (TIAGo's xtion: 480)
    hfov_deg: float = 58.0  # horizontal field of view, degrees
    near_m: float = 0.05  # near clip plane, m
    far_m: float = 5.0  # far clip plane, m (the xtion's range is about 0.4-4 m)
    frame: str = OPTICAL_FRAME
    cull_links: bool = True  # hide robot links outside the view frustum while rendering (bool)
    cull_margin_m: float = 0.10  # the culling spheres are grown by this, m

    def validate(self) -> "CameraParams":
        if not isinstance(self.cull_links, bool):
            raise BadInput("camera cull_links must be true or false, got %r" % (self.cull_links,))
        if not (isinstance(self.cull_margin_m, (int, float)) and self.cull_margin_m >= 0):
            raise BadInput("camera cull_margin_m must be >= 0, got %r" % (self.cull_margin_m,))
        if int(self.width) < 8 or int(self.height) < 8:
            raise BadInput("camera width/height must be >= 8 px, got %rx%r"
                           % (self.width, self.height))
        if not (1.0 < self.hfov_deg < 170.0):
            raise BadInput("camera hfov_deg must lie in (1, 170), got %r" % self.hfov_deg)
        if not (0 < self.near_m < self.far_m):
            raise BadInput("camera needs 0 < near_m < far_m, got %r, %r"
                           % (self.near_m, self.far_m))
        return self

    @property
    def fx(self) -> float:
        """Focal length in pixels (fx = fy)."""
        return (self.width / 2.0) / math.tan(math.radians(self.hfov_deg) / 2.0)

    @property
    def vfov_deg(self) -> float:
        """Vertical field of view (degrees) for square pixels."""
        return math.degrees(2.0 * math.atan((self.height / 2.0) / self.fx))

    def K(self) -> np.ndarray:
        """The 3x3 intrinsic matrix (pixels)."""
        return np.array([[self.fx, 0.0, (self.width - 1) / 2.0],
                         [0.0, self.fx, (self.height - 1) / 2.0],
                         [0.0, 0.0, 1.0]])


@dataclass
class Frame:
    """One rendered camera frame."""

    rgb: np.ndarray  # HxWx3 uint8
    depth_m: np.ndarray  # HxW float32, z along the optical axis, NaN = no return
    segmentation: np.ndarray  # HxW int32 pybullet body ids, -1 = background
    cloud: np.ndarray  # HxWx3 float32, optical frame, metres, NaN = no return
    T_world_camera: np.ndarray  # 4x4, pose of the optical frame in the world
    K: np.ndarray  # 3x3 intrinsics


class LinkCuller:
    """Hides the robot links that cannot appear in a view (frustum culling), then restores them.

    A link is culled only when it has a collision shape (its AABB bounds it) and the sphere
    around that AABB, grown by ``margin_m``, is entirely outside one frustum plane."""

    def __init__(self, twin: Twin, params: "CameraParams") -> None:
        p = twin.p
        self.twin = twin
        self.margin_m = float(params.cull_margin_m)
        self.near_m, self.far_m = params.near_m, params.far_m
        tx = math.tan(math.radians(params.hfov_deg) / 2.0)
        ty = math.tan(math.radians(params.vfov_deg) / 2.0)
        # unit normals (optical frame) of the four side planes through the origin, pointing out
        self.side_normals = np.array([[1.0, 0.0, -tx], [-1.0, 0.0, -tx],
                                      [0.0, 1.0, -ty], [0.0, -1.0, -ty]])
        self.side_normals /= np.linalg.norm(self.side_normals, axis=1, keepdims=True)
        shapes: Dict[int, List[Tuple[float, ...]]] = {}
        for entry in p.getVisualShapeData(twin.robot, physicsClientId=twin.client):
            shapes.setdefault(int(entry[1]), []).append(tuple(entry[7]))
        self.links: Dict[int, List[Tuple[float, ...]]] = {}
        for link, colors in shapes.items():
            if p.getCollisionShapeData(twin.robot, link, physicsClientId=twin.client):
                self.links[link] = colors

    def outside(self, T_world_camera: np.ndarray) -> List[int]:
        """The robot links entirely outside the frustum of a camera at ``T_world_camera``."""
        p, tw = self.twin.p, self.twin
        T_cam_world = np.linalg.inv(T_world_camera)
        out = []
        for link in self.links:
            lo, hi = p.getAABB(tw.robot, link, physicsClientId=tw.client)
            lo, hi = np.asarray(lo), np.asarray(hi)
            r = 0.5 * float(np.linalg.norm(hi - lo)) + self.margin_m
            c = T_cam_world[:3, :3] @ (0.5 * (lo + hi)) + T_cam_world[:3, 3]
            if (c[2] + r < self.near_m or c[2] - r > self.far_m
                    or float(np.max(self.side_normals @ c)) > r):
                out.append(link)
        return out

    def hide(self, links: List[int]) -> None:
        p, tw = self.twin.p, self.twin
        for link in links:
            p.changeVisualShape(tw.robot, link, rgbaColor=[0.0, 0.0, 0.0, 0.0],
                                physicsClientId=tw.client)

    def show(self, links: List[int]) -> None:
        p, tw = self.twin.p, self.twin
        for link in links:
            colors = self.links[link]
            if len(set(colors)) == 1:
                p.changeVisualShape(tw.robot, link, rgbaColor=list(colors[0]),
                                    physicsClientId=tw.client)
            else:
                for i, color in enumerate(colors):
                    p.changeVisualShape(tw.robot, link, shapeIndex=i, rgbaColor=list(color),
                                        physicsClientId=tw.client)


class Camera:
    """Renders the twin's head camera."""

    def __init__(self, twin: Twin, params: Optional[CameraParams] = None) -> None:
        self.twin = twin
        self.params = (params or CameraParams()).validate()
        if self.params.frame not in twin.link_index and self.params.frame not in \
                twin.fixed_offsets:
            raise BadInput("camera frame %r is not a robot link" % self.params.frame)
        p = twin.p
        self.projection = p.computeProjectionMatrixFOV(
            fov=self.params.vfov_deg, aspect=self.params.width / float(self.params.height),
            nearVal=self.params.near_m, farVal=self.params.far_m)
        self.culler = LinkCuller(twin, self.params) if self.params.cull_links else None

    def pose(self) -> np.ndarray:
        """T_world_camera (4x4) of the optical frame, now."""
        pos, quat = self.twin.link_pose(self.params.frame)
        T = np.eye(4)
        T[:3, :3] = quat_to_matrix(quat)
        T[:3, 3] = pos
        return T

    def view_matrix(self, T_world_camera: np.ndarray) -> Tuple[float, ...]:
        """pybullet's (OpenGL, column-major) view matrix for an optical-frame pose."""
        T_world_gl = T_world_camera.copy()
        T_world_gl[:3, :3] = T_world_camera[:3, :3] @ np.diag([1.0, -1.0, -1.0])
        return tuple(np.linalg.inv(T_world_gl).flatten(order="F"))

    def render(self) -> Frame:
        """Render RGB, depth, segmentation and the organized cloud at the current state."""
        p, prm = self.twin.p, self.params
        T = self.pose()
        hidden = self.culler.outside(T) if self.culler is not None else []
        if hidden:
            self.culler.hide(hidden)
        try:
            _, _, rgba, depth_buffer, seg = p.getCameraImage(
                prm.width, prm.height, viewMatrix=self.view_matrix(T),
                projectionMatrix=self.projection, renderer=p.ER_TINY_RENDERER,
                physicsClientId=self.twin.client)
        finally:
            if hidden:
                self.culler.show(hidden)
        rgba = np.asarray(rgba, dtype=np.uint8).reshape(prm.height, prm.width, 4)
        buf = np.asarray(depth_buffer, dtype=np.float64).reshape(prm.height, prm.width)
        seg = np.asarray(seg, dtype=np.int64).reshape(prm.height, prm.width)
        near, far = prm.near_m, prm.far_m
        depth = far * near / (far - (far - near) * buf)
        depth[buf >= 1.0 - 1e-7] = np.nan
        seg = np.where(seg < 0, -1, seg & ((1 << 24) - 1)).astype(np.int32)
        seg[np.isnan(depth)] = -1
        return Frame(rgb=np.ascontiguousarray(rgba[:, :, :3]), depth_m=depth.astype(np.float32),
                     segmentation=seg, cloud=depth_to_cloud(depth, prm.K()),
                     T_world_camera=T, K=prm.K())


def depth_to_cloud(depth_m: np.ndarray, K: np.ndarray) -> np.ndarray:
    """Organized cloud (HxWx3 float32, optical frame, m) from a z-depth image and intrinsics."""
    h, w = depth_m.shape
    u = np.arange(w, dtype=np.float64)[None, :]
    v = np.arange(h, dtype=np.float64)[:, None]
    z = depth_m.astype(np.float64)
    x = (u - K[0, 2]) * z / K[0, 0]
    y = (v - K[1, 2]) * z / K[1, 1]
    return np.stack([x, y, z], axis=-1).astype(np.float32)
