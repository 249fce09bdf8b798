"""sensor_msgs <-> numpy for the grounding node, without rospy or cv_bridge.

Decoding reads the message fields only (duck typing), so it is unit-tested without a ROS
master; encoding imports ``sensor_msgs`` when called.

* ``image_to_rgb(msg)``: rgb8, bgr8, rgba8, bgra8, mono8 -> (H, W, 3) uint8.
* ``image_to_array(msg)``: single-channel images (32SC1 segmentation, 32FC1 depth in m,
  16UC1 depth in mm, ...) -> (H, W) array of the native dtype.
* ``cloud_to_organized(msg)``: organized PointCloud2 (height > 1, float x, y, z fields)
  -> (H, W, 3) float32 (NaN points kept: they are the invalid pixels), through the package's
  one PointCloud2 codec, ``safe_teleop.ros_codecs.pointcloud2`` (which also encodes clouds).
* ``array_to_image(array, header, encoding)``: numpy -> sensor_msgs/Image.
"""

from typing import Any

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.ros_codecs import pointcloud2

_CHANNELS = {"rgb8": 3, "bgr8": 3, "rgba8": 4, "bgra8": 4, "mono8": 1}
_SINGLE = {"32SC1": np.int32, "32FC1": np.float32, "16UC1": np.uint16, "16SC1": np.int16,
           "8UC1": np.uint8, "mono16": np.uint16, "64FC1": np.float64, "32UC1": np.uint32}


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
    if int(msg.height) <= 1:
        raise BadInput("the point cloud is not organized (height %d): the node needs the "
                       "registered organized cloud (e.g. /xtion/depth_registered/points) or "
                       "depth + camera info" % int(msg.height))
    return pointcloud2.cloud_to_xyz(msg, organized=True, dtype=np.float32)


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
