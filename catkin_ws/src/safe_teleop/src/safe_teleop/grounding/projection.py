"""Pixels <-> 3-D points of an RGB-D camera (no ROS, no torch; numpy only).

Conventions (the same as ROS ``sensor_msgs/CameraInfo``):

* camera *optical* frame: x right, y down, z forward (TIAGo's ``xtion_rgb_optical_frame``);
* pixel (u, v) = (column, row); the centre of the top-left pixel is (0, 0);
* intrinsics fx, fy, cx, cy in pixels: ``u = fx * x / z + cx``, ``v = fy * y / z + cy``;
* an *organized cloud* is an (H, W, 3) float32 array: ``cloud[v, u]`` is the point seen by
  pixel (u, v) in metres, camera optical frame, NaN where the depth is invalid.

API (reusable by the pybullet twin)::

    K = CameraIntrinsics.from_camera_info(msg.K, msg.width, msg.height)
    K = CameraIntrinsics.from_vertical_fov(width, height, fov_deg)     # pybullet's camera
    depth_m = depth_from_opengl_buffer(depth_buffer, near_m, far_m)       # getCameraImage depth
    cloud = cloud_from_depth(depth_m, K)                                  # (H, W, 3), NaN invalid
    points = points_from_mask(cloud, mask)                                # (N, 3), invalid dropped
    view = opengl_view_matrix(T_world_optical)                            # for getCameraImage
    proj = opengl_projection_matrix(K, near_m, far_m)                     # for getCameraImage
"""

import math
from dataclasses import dataclass
from typing import List, Optional, Sequence

import numpy as np

from safe_teleop.errors import BadInput

# OpenGL camera axes (x right, y up, z backward) expressed in the optical frame.
R_OPTICAL_OPENGL = np.diag([1.0, -1.0, -1.0])


@dataclass(frozen=True)
class CameraIntrinsics:
    """Pinhole intrinsics in pixels (ROS convention: top-left pixel centre at (0, 0))."""

    fx: float
    fy: float
    cx: float
    cy: float
    width: int
    height: int

    def __post_init__(self) -> None:
        values = (self.fx, self.fy, self.cx, self.cy)
        if not all(math.isfinite(float(v)) for v in values):
            raise BadInput("camera intrinsics must be finite, got fx=%s fy=%s cx=%s cy=%s" % values)
        if self.fx <= 0 or self.fy <= 0:
            raise BadInput("focal lengths must be > 0 px, got fx=%s fy=%s" % (self.fx, self.fy))
        if int(self.width) <= 0 or int(self.height) <= 0:
            raise BadInput("image size must be > 0 px, got %sx%s" % (self.width, self.height))

    @classmethod
    def from_camera_info(cls, K: Sequence[float], width: int, height: int) -> "CameraIntrinsics":
        """From CameraInfo's row-major 3x3 ``K`` (9 values) and its width/height (px)."""
        k = np.asarray(K, dtype=float).reshape(-1)
        if k.size != 9:
            raise BadInput("CameraInfo K must have 9 values, got %d" % k.size)
        if not np.all(np.isfinite(k)):
            raise BadInput("CameraInfo K has non-finite values")
        return cls(fx=float(k[0]), fy=float(k[4]), cx=float(k[2]), cy=float(k[5]),
                   width=int(width), height=int(height))

    @classmethod
    def from_vertical_fov(cls, width: int, height: int, fov_deg: float) -> "CameraIntrinsics":
        """Square pixels, principal point at the image centre, vertical field of view in degrees.

        This is the camera of ``pybullet.computeProjectionMatrixFOV(fov_deg, width / height, ...)``.
        """
        if not (0.0 < float(fov_deg) < 180.0):
            raise BadInput("vertical field of view must be in (0, 180) deg, got %s" % fov_deg)
        f = 0.5 * height / math.tan(math.radians(fov_deg) / 2.0)
        return cls(fx=f, fy=f, cx=(width - 1) / 2.0, cy=(height - 1) / 2.0,
                   width=int(width), height=int(height))

    def matrix(self) -> np.ndarray:
        """The 3x3 camera matrix K."""
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    def project(self, points_camera: np.ndarray) -> np.ndarray:
        """(N, 3) points (optical frame, m, z > 0) -> (N, 2) pixel coordinates (u, v)."""
        p = np.asarray(points_camera, dtype=float).reshape(-1, 3)
        return np.stack([self.fx * p[:, 0] / p[:, 2] + self.cx,
                         self.fy * p[:, 1] / p[:, 2] + self.cy], axis=1)


def depth_from_opengl_buffer(depth_buffer: np.ndarray, near_m: float, far_m: float) -> np.ndarray:
    """OpenGL depth buffer values in [0, 1] (pybullet's getCameraImage) -> metric depth z (m).

    Pixels at the far plane (buffer >= 1, nothing rendered) become NaN.
    """
    if not (0.0 < near_m < far_m):
        raise BadInput("need 0 < near < far, got near=%s far=%s m" % (near_m, far_m))
    buf = np.asarray(depth_buffer, dtype=np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        z = far_m * near_m / (far_m - (far_m - near_m) * buf)
    z[~np.isfinite(buf) | (buf >= 1.0) | (buf < 0.0)] = np.nan
    return z.astype(np.float32)


def cloud_from_depth(depth: np.ndarray, intrinsics: CameraIntrinsics,
                     depth_scale: float = 1.0) -> np.ndarray:
    """Depth image (H, W) -> organized cloud (H, W, 3) float32 in the optical frame (m).

    ``depth_scale`` converts the stored values to metres (1.0 for 32FC1 in m, 0.001 for 16UC1 in
    mm). Zero, negative, NaN and infinite depths become NaN points.
    """
    d = np.asarray(depth)
    if d.ndim != 2:
        raise BadInput("depth image must be 2-D (H, W), got shape %s" % (d.shape,))
    if d.shape != (intrinsics.height, intrinsics.width):
        raise BadInput("depth image is %dx%d px but the camera info says %dx%d"
                       % (d.shape[1], d.shape[0], intrinsics.width, intrinsics.height))
    z = d.astype(np.float32) * np.float32(depth_scale)
    z[~np.isfinite(z) | (z <= 0.0)] = np.nan
    v, u = np.indices(d.shape, dtype=np.float32)
    x = (u - np.float32(intrinsics.cx)) / np.float32(intrinsics.fx) * z
    y = (v - np.float32(intrinsics.cy)) / np.float32(intrinsics.fy) * z
    return np.stack([x, y, z], axis=-1).astype(np.float32)


def check_organized_cloud(cloud: np.ndarray) -> np.ndarray:
    """Return ``cloud`` as (H, W, 3) float32 or raise BadInput."""
    c = np.asarray(cloud)
    if c.ndim != 3 or c.shape[2] != 3 or c.shape[0] == 0 or c.shape[1] == 0:
        raise BadInput("organized cloud must be (H, W, 3), got shape %s" % (c.shape,))
    if not np.issubdtype(c.dtype, np.floating):
        raise BadInput("organized cloud must hold floats (m), got dtype %s" % c.dtype)
    return c.astype(np.float32, copy=False)


def valid_mask(cloud: np.ndarray) -> np.ndarray:
    """(H, W) bool: pixels whose point is finite and in front of the camera (z > 0)."""
    c = check_organized_cloud(cloud)
    z = c[:, :, 2]        # per component: the same mask as np.all(isfinite, axis=2), faster
    return np.isfinite(c[:, :, 0]) & np.isfinite(c[:, :, 1]) & np.isfinite(z) & (z > 0.0)


def points_from_mask(cloud: np.ndarray, mask: np.ndarray,
                     valid: Optional[np.ndarray] = None) -> np.ndarray:
    """The points (N, 3) float32 of the organized ``cloud`` under ``mask`` (H, W) bool.

    Invalid points (NaN, inf, z <= 0) are dropped. Same frame and unit as the cloud.
    ``valid``: ``valid_mask(cloud)`` when the caller already has it (several masks, one cloud).
    """
    c = check_organized_cloud(cloud)
    m = np.asarray(mask)
    if m.shape != c.shape[:2]:
        raise BadInput("mask is %s but the organized cloud is %s: they must be registered pixel "
                       "for pixel" % (m.shape, c.shape[:2]))
    if m.dtype != bool:
        m = m != 0
    if valid is None:
        valid = valid_mask(c)
    elif valid.shape != m.shape:
        raise BadInput("valid mask is %s, the cloud %s" % (valid.shape, m.shape))
    return c[m & valid].reshape(-1, 3)


def opengl_view_matrix(T_world_optical: np.ndarray) -> List[float]:
    """OpenGL view matrix (16 floats, column-major, as pybullet takes it) of a camera whose
    optical frame has pose ``T_world_optical`` (4x4, world frame, m)."""
    T = np.asarray(T_world_optical, dtype=float)
    if T.shape != (4, 4) or not np.all(np.isfinite(T)):
        raise BadInput("T_world_optical must be a finite 4x4 matrix")
    T_world_gl = T.copy()
    T_world_gl[:3, :3] = T[:3, :3] @ R_OPTICAL_OPENGL
    view = np.linalg.inv(T_world_gl)
    return [float(v) for v in view.T.reshape(-1)]


def opengl_projection_matrix(intrinsics: CameraIntrinsics, near_m: float,
                             far_m: float) -> List[float]:
    """OpenGL projection matrix (16 floats, column-major) rendering exactly ``intrinsics``.

    Uses the ROS pixel convention of ``CameraIntrinsics`` (pixel centres at integers), so a
    cloud built from the rendered depth with ``cloud_from_depth`` lands on the rendered surfaces.
    """
    if not (0.0 < near_m < far_m):
        raise BadInput("need 0 < near < far, got near=%s far=%s m" % (near_m, far_m))
    W, H = float(intrinsics.width), float(intrinsics.height)
    # NDC x = 2 (u + 0.5) / W - 1 with u = fx x/z + cx and z = -z_gl; y flips (rows go down).
    P = np.zeros((4, 4))
    P[0, 0] = 2.0 * intrinsics.fx / W
    P[0, 2] = 1.0 - 2.0 * (intrinsics.cx + 0.5) / W
    P[1, 1] = 2.0 * intrinsics.fy / H
    P[1, 2] = 2.0 * (intrinsics.cy + 0.5) / H - 1.0
    P[2, 2] = -(far_m + near_m) / (far_m - near_m)
    P[2, 3] = -2.0 * far_m * near_m / (far_m - near_m)
    P[3, 2] = -1.0
    return [float(v) for v in P.T.reshape(-1)]
