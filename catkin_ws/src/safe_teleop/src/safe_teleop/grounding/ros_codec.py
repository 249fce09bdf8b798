"""sensor_msgs <-> numpy for the grounding node, without rospy or cv_bridge.

Decoding reads the message fields only (duck typing), so it is unit-tested without a ROS
master; encoding imports ``sensor_msgs`` when called.

* ``image_to_rgb(msg)``: rgb8, bgr8, rgba8, bgra8, mono8 -> (H, W, 3) uint8.
* ``image_to_array(msg)``: single-channel images (32SC1 segmentation, 32FC1 depth in m,
  16UC1 depth in mm, ...) -> (H, W) array of the native dtype.
* ``cloud_to_organized(msg)``: organized PointCloud2 (height > 1, float x, y, z fields)
  -> (H, W, 3) float32 (NaN points kept: they are the invalid pixels).
* ``points_to_cloud(points, header)``: (N, 3) -> unorganized PointCloud2 (x, y, z float32).
"""

from typing import Any

import numpy as np

from safe_teleop.errors import BadInput

_CHANNELS = {"rgb8": 3, "bgr8": 3, "rgba8": 4, "bgra8": 4, "mono8": 1}
_SINGLE = {"32SC1": np.int32, "32FC1": np.float32, "16UC1": np.uint16, "16SC1": np.int16,
           "8UC1": np.uint8, "mono16": np.uint16, "64FC1": np.float64, "32UC1": np.uint32}
_PF_DTYPES = {1: "i1", 2: "u1", 3: "i2", 4: "u2", 5: "i4", 6: "u4", 7: "f4", 8: "f8"}


def _rows(msg: Any, bytes_per_pixel: int) -> np.ndarray:
    height, width, step = int(msg.height), int(msg.width), int(msg.step)
    if height <= 0 or width <= 0:
        raise BadInput("empty image (%dx%d)" % (width, height))
    if step < width * bytes_per_pixel:
        raise BadInput("image step %d < width %d x %d bytes" % (step, width, bytes_per_pixel))
    data = np.frombuffer(bytes(msg.data), dtype=np.uint8)
    if data.size < step * height:
        raise BadInput("image data has %d bytes, expected %d (%d rows of %d)"
                       % (data.size, step * height, height, step))
    return data[:step * height].reshape(height, step)[:, :width * bytes_per_pixel]


def image_to_rgb(msg: Any) -> np.ndarray:
    """sensor_msgs/Image (8-bit colour or mono) -> (H, W, 3) uint8 RGB."""
    enc = str(msg.encoding).lower()
    if enc not in _CHANNELS:
        raise BadInput("unsupported colour encoding %r (rgb8, bgr8, rgba8, bgra8, mono8)"
                       % msg.encoding)
    ch = _CHANNELS[enc]
    img = _rows(msg, ch).reshape(int(msg.height), int(msg.width), ch)
    if ch == 1:
        return np.repeat(img, 3, axis=2)
    if enc.startswith("bgr"):
        img = img[:, :, [2, 1, 0]]
    return np.ascontiguousarray(img[:, :, :3])


def image_to_array(msg: Any) -> np.ndarray:
    """Single-channel sensor_msgs/Image -> (H, W) array of its dtype (honours is_bigendian)."""
    enc = str(msg.encoding)
    if enc not in _SINGLE:
        raise BadInput("unsupported single-channel encoding %r (%s)"
                       % (enc, ", ".join(sorted(_SINGLE))))
    dtype = np.dtype(_SINGLE[enc]).newbyteorder(">" if msg.is_bigendian else "<")
    rows = _rows(msg, dtype.itemsize)
    return rows.copy().view(dtype).reshape(int(msg.height), int(msg.width)).astype(
        dtype.newbyteorder("="))


def cloud_to_organized(msg: Any) -> np.ndarray:
    """Organized sensor_msgs/PointCloud2 -> (H, W, 3) float32 in its frame (m), NaN kept."""
    height, width = int(msg.height), int(msg.width)
    if height <= 1:
        raise BadInput("the point cloud is not organized (height %d): the node needs the "
                       "registered organized cloud (e.g. /xtion/depth_registered/points) or "
                       "depth + camera info" % height)
    fields = {f.name: f for f in msg.fields}
    missing = [n for n in ("x", "y", "z") if n not in fields]
    if missing:
        raise BadInput("point cloud has no %s field(s)" % ", ".join(missing))
    order = ">" if msg.is_bigendian else "<"
    dtypes = []
    for n in ("x", "y", "z"):
        f = fields[n]
        if f.datatype not in _PF_DTYPES or _PF_DTYPES[f.datatype][0] != "f":
            raise BadInput("point cloud field %s must be float32/float64, datatype %d"
                           % (n, f.datatype))
        dtypes.append(order + _PF_DTYPES[f.datatype])
    point_step, row_step = int(msg.point_step), int(msg.row_step)
    if point_step <= 0 or row_step < width * point_step:
        raise BadInput("bad point cloud layout: point_step %d, row_step %d, width %d"
                       % (point_step, row_step, width))
    data = np.frombuffer(bytes(msg.data), dtype=np.uint8)
    if data.size < row_step * height:
        raise BadInput("point cloud data has %d bytes, expected %d" % (data.size,
                                                                       row_step * height))
    dt = np.dtype({"names": ["x", "y", "z"], "formats": dtypes,
                   "offsets": [int(fields[n].offset) for n in ("x", "y", "z")],
                   "itemsize": point_step})
    rows = data[:row_step * height].reshape(height, row_step)[:, :width * point_step]
    rec = np.ascontiguousarray(rows).view(dt).reshape(height, width)
    return np.stack([rec["x"], rec["y"], rec["z"]], axis=-1).astype(np.float32)


def points_to_cloud(points: np.ndarray, header: Any) -> Any:
    """(N, 3) float points -> sensor_msgs/PointCloud2 (height 1, x y z float32, dense)."""
    from sensor_msgs.msg import PointCloud2, PointField

    pts = np.ascontiguousarray(np.asarray(points, dtype="<f4").reshape(-1, 3))
    msg = PointCloud2()
    msg.header = header
    msg.height, msg.width = 1, int(pts.shape[0])
    msg.fields = [PointField(name=n, offset=4 * i, datatype=PointField.FLOAT32, count=1)
                  for i, n in enumerate("xyz")]
    msg.is_bigendian = False
    msg.point_step, msg.row_step = 12, 12 * int(pts.shape[0])
    msg.is_dense = bool(np.all(np.isfinite(pts)))
    msg.data = pts.tobytes()
    return msg


def organized_to_cloud(cloud: np.ndarray, header: Any) -> Any:
    """(H, W, 3) organized cloud -> organized PointCloud2 (x y z float32, NaN kept)."""
    msg = points_to_cloud(np.asarray(cloud).reshape(-1, 3), header)
    msg.height, msg.width = int(cloud.shape[0]), int(cloud.shape[1])
    msg.row_step = 12 * int(cloud.shape[1])
    return msg


def array_to_image(array: np.ndarray, header: Any, encoding: str) -> Any:
    """(H, W[, C]) array -> sensor_msgs/Image with ``encoding`` (rgb8, 32SC1, 32FC1, ...)."""
    from sensor_msgs.msg import Image

    a = np.ascontiguousarray(array)
    if a.dtype.byteorder == ">":
        a = a.astype(a.dtype.newbyteorder("<"))
    msg = Image()
    msg.header = header
    msg.height, msg.width = int(a.shape[0]), int(a.shape[1])
    msg.encoding = encoding
    msg.is_bigendian = 0
    msg.step = int(a.strides[0])
    msg.data = a.tobytes()
    return msg
