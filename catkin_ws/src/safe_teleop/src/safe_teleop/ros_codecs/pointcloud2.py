"""sensor_msgs/PointCloud2 <-> numpy, the one codec of the package.

Decoding reads the message's fields only (duck typing: no rospy, no ROS master needed);
encoding imports ``sensor_msgs`` when it builds a message.

* ``cloud_to_structured(msg)``: every field -> numpy structured array of shape
  (height, width), native byte order (a big-endian message is converted), padded rows and
  points honoured. An organized cloud (height > 1) stays organized.
* ``cloud_to_xyz(msg, organized=False, dtype=float64, remove_nans=False)``: x, y, z in the
  message's frame (m): (N, 3), or (height, width, 3) with ``organized=True``. Invalid points
  are NaN in ROS clouds; they are kept unless ``remove_nans`` (flat output only).
* ``cloud_to_rgb(msg)``: the packed ``rgb`` / ``rgba`` field -> (height, width, 3) uint8.
* ``structured_to_cloud(array, header)``: (N,) or (H, W) structured array -> PointCloud2,
  one PointField per field (little-endian, ``is_dense`` from x, y, z).
* ``xyz_to_cloud(points, header, rgb=None)``: (N, 3) or (H, W, 3) points -> PointCloud2
  with FLOAT32 x, y, z and, with ``rgb`` ((..., 3) uint8), the PCL-style packed ``rgb``
  field (FLOAT32 holding 0x00RRGGBB).
* ``pack_rgb`` / ``unpack_rgb``: (..., 3) uint8 <-> packed float32.

Bad layouts (missing or non-float x/y/z, unknown datatypes, fields outside the point, short
data, row_step < width * point_step) raise ``BadInput`` naming what is wrong.
"""

from typing import Any, Dict, List, Optional

import numpy as np

from safe_teleop.errors import BadInput

# sensor_msgs/PointField datatype -> numpy type (byte order added per message)
DATATYPES: Dict[int, str] = {1: "i1", 2: "u1", 3: "i2", 4: "u2", 5: "i4", 6: "u4", 7: "f4",
                             8: "f8"}
_NAMES = {1: "INT8", 2: "UINT8", 3: "INT16", 4: "UINT16", 5: "INT32", 6: "UINT32",
          7: "FLOAT32", 8: "FLOAT64"}
_BY_TYPE = {np.dtype(v).newbyteorder("<").str: k for k, v in DATATYPES.items()}


def _data(msg: Any) -> memoryview:
    data = msg.data
    if not isinstance(data, (bytes, bytearray, memoryview)):
        data = bytes(data)  # a list of ints (some message builders)
    return memoryview(data)


def _wire_dtype(msg: Any) -> np.dtype:
    """The point's dtype as it lies in the message (offsets, byte order, point_step)."""
    order = ">" if msg.is_bigendian else "<"
    step = int(msg.point_step)
    names: List[str] = []
    formats: List[Any] = []
    offsets: List[int] = []
    for f in msg.fields:
        name = str(f.name)
        if name in names:
            raise BadInput("PointCloud2 field %r appears twice" % name)
        if f.datatype not in DATATYPES:
            raise BadInput("PointCloud2 field %r has unknown datatype %d (1..8)"
                           % (name, f.datatype))
        count = max(1, int(f.count))
        base = np.dtype(order + DATATYPES[f.datatype])
        if int(f.offset) < 0 or int(f.offset) + base.itemsize * count > step:
            raise BadInput("PointCloud2 field %r (offset %d, %d x %d bytes) lies outside the "
                           "point (point_step %d)" % (name, f.offset, count, base.itemsize,
                                                      step))
        names.append(name)
        formats.append(base if count == 1 else (base, (count,)))
        offsets.append(int(f.offset))
    if not names:
        raise BadInput("PointCloud2 has no fields")
    return np.dtype({"names": names, "formats": formats, "offsets": offsets,
                     "itemsize": step})


def cloud_to_structured(msg: Any) -> np.ndarray:
    """PointCloud2 -> structured array of shape (height, width), every field, native order."""
    height, width = int(msg.height), int(msg.width)
    if height < 0 or width < 0:
        raise BadInput("PointCloud2 has a negative size (%d x %d)" % (width, height))
    step = int(msg.point_step)
    if step <= 0:
        raise BadInput("PointCloud2 point_step must be > 0, got %d" % step)
    wire = _wire_dtype(msg)
    native = np.dtype([(n, wire.fields[n][0].newbyteorder("=")) for n in wire.names])
    if height * width == 0:
        return np.zeros((height, width), dtype=native)
    row = int(msg.row_step) or step * width
    if row < step * width:
        raise BadInput("PointCloud2 row_step %d < width %d x point_step %d"
                       % (row, width, step))
    data = _data(msg)
    need = row * (height - 1) + step * width
    if len(data) < need:
        raise BadInput("PointCloud2 data has %d bytes, too few for %d x %d points "
                       "(need %d)" % (len(data), width, height, need))
    view = np.ndarray((height, width), dtype=wire, buffer=data, strides=(row, step))
    out = np.empty((height, width), dtype=native)
    for name in wire.names:
        out[name] = view[name]
    return out


def _float_field(msg: Any, name: str) -> None:
    fields = {f.name: f for f in msg.fields}
    f = fields[name]
    if f.datatype not in (7, 8) or int(f.count) > 1:
        raise BadInput("PointCloud2 field %s must be one FLOAT32 or FLOAT64, got %s x %d"
                       % (name, _NAMES.get(f.datatype, str(f.datatype)), f.count))


def cloud_to_xyz(msg: Any, organized: bool = False, dtype: Any = np.float64,
                 remove_nans: bool = False) -> np.ndarray:
    """x, y, z (m, the message's frame): (N, 3), or (height, width, 3) if ``organized``.

    NaN / inf points (invalid pixels) are kept, so an organized cloud keeps its grid; with
    ``remove_nans`` (flat output only) the points with any non-finite coordinate are dropped.
    """
    if organized and remove_nans:
        raise BadInput("remove_nans would break the organized grid")
    names = [f.name for f in msg.fields]
    for name in ("x", "y", "z"):
        if name not in names:
            raise BadInput("PointCloud2 has no %s field (has: %s)"
                           % (name, ", ".join(sorted(names)) or "none"))
    rec = cloud_to_structured(msg)
    for name in ("x", "y", "z"):
        _float_field(msg, name)
    xyz = np.stack([rec["x"], rec["y"], rec["z"]], axis=-1).astype(dtype, copy=False)
    if organized:
        return xyz
    xyz = xyz.reshape(-1, 3)
    if remove_nans:
        xyz = xyz[np.all(np.isfinite(xyz), axis=1)]
    return xyz


def pack_rgb(rgb: np.ndarray) -> np.ndarray:
    """(..., 3) uint8 colours -> (...) float32 whose bits are 0x00RRGGBB (PCL's ``rgb``)."""
    c = np.asarray(rgb)
    if c.shape[-1:] != (3,):
        raise BadInput("rgb must have shape (..., 3), got %s" % (c.shape,))
    c = c.astype(np.uint32)
    return ((c[..., 0] << 16) | (c[..., 1] << 8) | c[..., 2]).astype("<u4").view("<f4")


def unpack_rgb(packed: np.ndarray) -> np.ndarray:
    """Packed ``rgb`` values (float32 bits or uint32) -> (..., 3) uint8."""
    p = np.ascontiguousarray(packed)
    if p.dtype.itemsize != 4:
        raise BadInput("packed rgb must be 4 bytes a point, got %s" % p.dtype)
    native = p.astype(p.dtype.newbyteorder("="))
    u = native.view(np.uint32) if p.dtype.kind == "f" else native.astype(np.uint32)
    return np.stack([(u >> 16) & 255, (u >> 8) & 255, u & 255], axis=-1).astype(np.uint8)


def cloud_to_rgb(msg: Any) -> np.ndarray:
    """The packed ``rgb`` (or ``rgba``) field -> (height, width, 3) uint8."""
    rec = cloud_to_structured(msg)
    for name in ("rgb", "rgba"):
        if name in (rec.dtype.names or ()):
            if rec.dtype.fields[name][0].itemsize != 4:
                raise BadInput("PointCloud2 field %s must be 4 bytes (FLOAT32 / UINT32)" % name)
            return unpack_rgb(rec[name])
    raise BadInput("PointCloud2 has no rgb field (has: %s)" % ", ".join(rec.dtype.names))


def structured_to_cloud(array: np.ndarray, header: Any) -> Any:
    """(N,) or (H, W) structured array -> sensor_msgs/PointCloud2 (little-endian).

    Each field of the array becomes a PointField (a sub-array field, count > 1); height 1 for
    a flat array. ``is_dense`` is true when x, y and z (if present) are all finite.
    """
    from sensor_msgs.msg import PointCloud2, PointField

    arr = np.asarray(array)
    if arr.dtype.names is None:
        raise BadInput("structured_to_cloud needs a structured array, got %s" % arr.dtype)
    if arr.ndim == 1:
        arr = arr.reshape(1, -1)
    if arr.ndim != 2:
        raise BadInput("structured_to_cloud needs shape (N,) or (H, W), got %s"
                       % (arr.shape,))
    fields, formats, offset = [], [], 0
    for name in arr.dtype.names:
        sub = arr.dtype.fields[name][0]
        base, shape = (sub.subdtype if sub.subdtype is not None else (sub, ()))
        le = base.newbyteorder("<").str
        if le not in _BY_TYPE:
            raise BadInput("field %r has type %s: no PointField datatype" % (name, base))
        count = int(np.prod(shape)) if shape else 1
        fields.append(PointField(name=name, offset=offset, datatype=_BY_TYPE[le], count=count))
        formats.append((name, le, shape) if shape else (name, le))
        offset += base.itemsize * count
    packed_dtype = np.dtype(formats)
    if arr.dtype == packed_dtype:  # already packed little-endian: no copy field by field
        packed = np.ascontiguousarray(arr)
    else:
        packed = np.empty(arr.shape, dtype=packed_dtype)
        for name in arr.dtype.names:
            packed[name] = arr[name]
    msg = PointCloud2()
    msg.header = header
    msg.height, msg.width = int(arr.shape[0]), int(arr.shape[1])
    msg.fields = fields
    msg.is_bigendian = False
    msg.point_step = packed.dtype.itemsize
    msg.row_step = packed.dtype.itemsize * int(arr.shape[1])
    xyz = [packed[n] for n in ("x", "y", "z") if n in arr.dtype.names]
    msg.is_dense = bool(all(np.isfinite(c).all() for c in xyz))
    msg.data = packed.tobytes()
    return msg


def xyz_to_cloud(points: np.ndarray, header: Any, rgb: Optional[np.ndarray] = None) -> Any:
    """(N, 3) or (H, W, 3) points (m) -> PointCloud2 with FLOAT32 x, y, z (+ packed rgb).

    (H, W, 3) gives an organized cloud (NaN points kept, ``is_dense`` false if any).
    """
    pts = np.asarray(points)
    if pts.ndim not in (2, 3) or pts.shape[-1] != 3:
        raise BadInput("points must have shape (N, 3) or (H, W, 3), got %s" % (pts.shape,))
    if pts.ndim == 2:
        pts = pts.reshape(1, -1, 3)
    names = [("x", "<f4"), ("y", "<f4"), ("z", "<f4")]
    if rgb is not None:
        colours = np.asarray(rgb)
        if colours.shape[-1:] != (3,) or colours.size != pts.size:
            raise BadInput("rgb must have one (r, g, b) a point: %s for points %s"
                           % (colours.shape, np.shape(points)))
        names.append(("rgb", "<f4"))
    rec = np.empty(pts.shape[:2], dtype=names)
    rec["x"], rec["y"], rec["z"] = pts[..., 0], pts[..., 1], pts[..., 2]
    if rgb is not None:
        rec["rgb"] = pack_rgb(np.asarray(rgb).reshape(pts.shape))
    return structured_to_cloud(rec, header)
