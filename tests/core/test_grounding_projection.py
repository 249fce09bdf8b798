"""Camera geometry of the grounding stage: depth -> organized cloud, mask -> points."""

import math

import numpy as np
import pytest

from safe_teleop.errors import BadInput
from safe_teleop.grounding.projection import (
    CameraIntrinsics,
    cloud_from_depth,
    depth_from_opengl_buffer,
    opengl_projection_matrix,
    opengl_view_matrix,
    points_from_mask,
)


def synthetic_cloud(h=6, w=8):
    """An organized cloud whose point at (v, u) is (u, v, 1 + 0.1 u) with a few NaN holes."""
    v, u = np.indices((h, w), dtype=np.float32)
    cloud = np.stack([u, v, 1.0 + 0.1 * u], axis=-1)
    cloud[1, 2] = np.nan          # invalid inside the mask
    cloud[2, 3, 2] = -0.5         # behind the camera: invalid
    cloud[3, 4, 0] = np.inf
    return cloud


def test_points_from_mask_selects_pixels_and_drops_invalid():
    cloud = synthetic_cloud()
    mask = np.zeros((6, 8), dtype=bool)
    mask[1:4, 2:5] = True         # 9 pixels, 3 of them invalid
    pts = points_from_mask(cloud, mask)
    assert pts.shape == (6, 3) and pts.dtype == np.float32
    expected = {(float(u), float(v)) for v in range(1, 4) for u in range(2, 5)} - {
        (2.0, 1.0), (3.0, 2.0), (4.0, 3.0)}
    assert {(float(x), float(y)) for x, y, _ in pts} == expected
    np.testing.assert_allclose(pts[:, 2], 1.0 + 0.1 * pts[:, 0], rtol=1e-6)


def test_points_from_mask_accepts_int_masks_and_empty():
    cloud = synthetic_cloud()
    assert points_from_mask(cloud, np.zeros((6, 8), dtype=np.uint8)).shape == (0, 3)
    m = np.zeros((6, 8), dtype=np.uint8)
    m[0, 0] = 255
    np.testing.assert_allclose(points_from_mask(cloud, m), [[0.0, 0.0, 1.0]])


@pytest.mark.parametrize("cloud,mask", [
    (np.zeros((6, 8, 3), np.float32), np.zeros((6, 7), bool)),     # not registered
    (np.zeros((6, 8), np.float32), np.zeros((6, 8), bool)),        # not organized
    (np.zeros((6, 8, 3), np.int32), np.zeros((6, 8), bool)),       # not metric
])
def test_points_from_mask_rejects_bad_input(cloud, mask):
    with pytest.raises(BadInput):
        points_from_mask(cloud, mask)


def test_cloud_from_depth_inverts_the_pinhole_model():
    K = CameraIntrinsics(fx=500.0, fy=480.0, cx=3.5, cy=2.0, width=8, height=5)
    rng = np.random.default_rng(0)
    depth = rng.uniform(0.5, 3.0, size=(5, 8)).astype(np.float32)
    depth[0, 0], depth[1, 1], depth[2, 2] = 0.0, np.nan, np.inf
    cloud = cloud_from_depth(depth, K)
    assert cloud.shape == (5, 8, 3) and cloud.dtype == np.float32
    assert np.all(np.isnan(cloud[0, 0])) and np.all(np.isnan(cloud[1, 1]))
    assert np.all(np.isnan(cloud[2, 2]))
    ok = np.isfinite(cloud[:, :, 2])
    uv = K.project(cloud[ok])
    v, u = np.indices((5, 8))
    np.testing.assert_allclose(uv[:, 0], u[ok], atol=1e-4)
    np.testing.assert_allclose(uv[:, 1], v[ok], atol=1e-4)
    np.testing.assert_allclose(cloud[ok][:, 2], depth[ok], rtol=1e-6)
    # 16UC1 in millimetres
    mm = np.full((5, 8), 1500, dtype=np.uint16)
    np.testing.assert_allclose(cloud_from_depth(mm, K, depth_scale=0.001)[:, :, 2], 1.5)


def test_intrinsics_from_camera_info_and_fov():
    K = CameraIntrinsics.from_camera_info([522.2, 0, 320.5, 0, 522.2, 240.5, 0, 0, 1], 640, 480)
    assert (K.fx, K.fy, K.cx, K.cy) == (522.2, 522.2, 320.5, 240.5)
    F = CameraIntrinsics.from_vertical_fov(640, 480, 60.0)
    assert math.isclose(F.fy, 240.0 / math.tan(math.radians(30.0)))
    assert (F.cx, F.cy) == (319.5, 239.5)
    for bad in ([1, 2, 3], [0, 0, 1, 0, 1, 1, 0, 0, 1], [np.nan] * 9):
        with pytest.raises(BadInput):
            CameraIntrinsics.from_camera_info(bad, 640, 480)
    with pytest.raises(BadInput):
        cloud_from_depth(np.ones((4, 4)), F)    # size disagrees with the camera info


def test_opengl_matrices_project_like_the_intrinsics():
    """A world point through pybullet-style view + projection matrices lands on the pixel the
    intrinsics give, and its depth-buffer value decodes to its optical z."""
    K = CameraIntrinsics(fx=300.0, fy=310.0, cx=150.0, cy=110.0, width=320, height=240)
    near, far = 0.1, 4.0
    T = np.eye(4)
    T[:3, :3] = [[0, 0, 1], [-1, 0, 0], [0, -1, 0]]   # optical z = world x, optical x = -world y
    T[:3, 3] = [0.2, 0.1, 1.0]
    view = np.asarray(opengl_view_matrix(T)).reshape(4, 4).T
    proj = np.asarray(opengl_projection_matrix(K, near, far)).reshape(4, 4).T
    p_cam = np.array([0.1, -0.05, 1.3])
    p_world = T[:3, :3] @ p_cam + T[:3, 3]
    clip = proj @ view @ np.append(p_world, 1.0)
    ndc = clip[:3] / clip[3]
    u = (ndc[0] + 1.0) / 2.0 * K.width - 0.5
    v = (1.0 - ndc[1]) / 2.0 * K.height - 0.5
    np.testing.assert_allclose([u, v], K.project(p_cam[None])[0], atol=1e-9)
    buf = (ndc[2] + 1.0) / 2.0
    np.testing.assert_allclose(depth_from_opengl_buffer(np.array([[buf]]), near, far), 1.3,
                               rtol=1e-5)
    assert np.isnan(depth_from_opengl_buffer(np.array([[1.0]]), near, far)[0, 0])


def test_ros_codec_round_trips():
    """Image / PointCloud2 <-> numpy (sensor_msgs classes, no ROS master)."""
    pytest.importorskip("sensor_msgs")
    from std_msgs.msg import Header

    from safe_teleop.grounding import ros_codec
    from safe_teleop.ros_codecs.pointcloud2 import xyz_to_cloud

    rng = np.random.default_rng(1)
    rgb = rng.integers(0, 255, size=(4, 5, 3), dtype=np.uint8)
    msg = ros_codec.array_to_image(rgb, Header(), "rgb8")
    np.testing.assert_array_equal(ros_codec.image_to_rgb(msg), rgb)
    bgr = ros_codec.array_to_image(rgb[:, :, ::-1], Header(), "bgr8")
    np.testing.assert_array_equal(ros_codec.image_to_rgb(bgr), rgb)
    seg = rng.integers(-1, 5, size=(4, 5)).astype(np.int32)
    out = ros_codec.image_to_array(ros_codec.array_to_image(seg, Header(), "32SC1"))
    assert out.dtype == np.int32
    np.testing.assert_array_equal(out, seg)
    # big-endian and row padding
    msg = ros_codec.array_to_image(seg, Header(), "32SC1")
    padded = np.zeros((4, 24), np.uint8)
    padded[:, :20] = seg.astype(">i4").view(np.uint8).reshape(4, 20)
    msg.data, msg.step, msg.is_bigendian = padded.tobytes(), 24, 1
    np.testing.assert_array_equal(ros_codec.image_to_array(msg), seg)
    cloud = synthetic_cloud()
    back = ros_codec.cloud_to_organized(xyz_to_cloud(cloud, Header()))
    np.testing.assert_array_equal(back, cloud)
    pts = xyz_to_cloud(cloud[0], Header())
    assert (pts.height, pts.width, pts.point_step) == (1, 8, 12)
    for bad in (pts,):   # not organized
        with pytest.raises(BadInput, match="not organized"):
            ros_codec.cloud_to_organized(bad)
    short = ros_codec.array_to_image(rgb, Header(), "rgb8")
    short.data = short.data[:10]
    with pytest.raises(BadInput, match="bytes"):
        ros_codec.image_to_rgb(short)
    with pytest.raises(BadInput, match="encoding"):
        ros_codec.image_to_rgb(ros_codec.array_to_image(seg, Header(), "32SC1"))


def test_matrices_agree_with_pybullets_own():
    """from_vertical_fov + opengl_projection_matrix == pybullet.computeProjectionMatrixFOV, and
    opengl_view_matrix(look_at) == pybullet.computeViewMatrix: clouds made with these
    intrinsics from a twin that uses pybullet's helpers land where they should."""
    from safe_teleop.native_output import import_quietly
    from safe_teleop_eval.grounding.synthetic_scene import look_at

    p = import_quietly("pybullet")
    K = CameraIntrinsics.from_vertical_fov(320, 240, 50.0)
    np.testing.assert_allclose(opengl_projection_matrix(K, 0.05, 5.0),
                               p.computeProjectionMatrixFOV(50.0, 320 / 240.0, 0.05, 5.0),
                               atol=1e-6)
    eye, target = (0.1, 0.2, 1.4), (0.8, -0.1, 0.8)
    np.testing.assert_allclose(opengl_view_matrix(look_at(eye, target)),
                               p.computeViewMatrix(eye, target, (0.0, 0.0, 1.0)), atol=1e-6)
