"""Organized clouds on disk: ``.npy`` (H, W, 3) float arrays and organized ``.pcd`` files.

PCD: ``DATA ascii`` and ``DATA binary`` with fields x, y, z (others ignored); the cloud must be
organized (HEIGHT x WIDTH = the image size: an unorganized ``HEIGHT 1`` cloud cannot be
registered to the image). ``binary_compressed`` is not read: convert it with
``pcl_convert_pcd_ascii_binary`` first.
"""

from pathlib import Path
from typing import Dict, List, Tuple, Union

import numpy as np

from safe_teleop.errors import BadInput

_PCD_TYPES = {("F", 4): "f4", ("F", 8): "f8", ("I", 1): "i1", ("I", 2): "i2", ("I", 4): "i4",
              ("U", 1): "u1", ("U", 2): "u2", ("U", 4): "u4", ("I", 8): "i8", ("U", 8): "u8"}


def _read_pcd_header(raw: bytes) -> Tuple[Dict[str, List[str]], int]:
    header: Dict[str, List[str]] = {}
    pos = 0
    while True:
        end = raw.find(b"\n", pos)
        if end < 0:
            raise BadInput("PCD header has no DATA line")
        line = raw[pos:end].decode("ascii", "replace").strip()
        pos = end + 1
        if not line or line.startswith("#"):
            continue
        key, _, rest = line.partition(" ")
        header[key.upper()] = rest.split()
        if key.upper() == "DATA":
            return header, pos


def load_pcd(path: Union[str, Path]) -> np.ndarray:
    """An organized PCD file -> (HEIGHT, WIDTH, 3) float32 (x, y, z; NaN kept)."""
    raw = Path(path).read_bytes()
    h, start = _read_pcd_header(raw)
    try:
        fields = h["FIELDS"]
        sizes = [int(s) for s in h["SIZE"]]
        types = h["TYPE"]
        counts = [int(c) for c in h.get("COUNT", ["1"] * len(fields))]
        width, height = int(h["WIDTH"][0]), int(h["HEIGHT"][0])
        data = h["DATA"][0].lower()
    except (KeyError, IndexError, ValueError) as exc:
        raise BadInput("malformed PCD header in %s: %s" % (path, exc)) from exc
    if not {"x", "y", "z"} <= set(fields):
        raise BadInput("PCD %s has no x, y, z fields (has %s)" % (path, ", ".join(fields)))
    n = width * height
    if data == "ascii":
        cols: List[str] = []
        for f, c in zip(fields, counts):
            cols += [f] if c == 1 else ["%s_%d" % (f, i) for i in range(c)]
        text = raw[start:].decode("ascii", "replace").split()
        values = np.array([float(v) for v in text], dtype=np.float64)
        if values.size != n * len(cols):
            raise BadInput("PCD %s: %d values for %d points of %d columns"
                           % (path, values.size, n, len(cols)))
        table = values.reshape(n, len(cols))
        xyz = np.stack([table[:, cols.index(k)] for k in ("x", "y", "z")], axis=1)
    elif data == "binary":
        try:
            dtype = np.dtype([(f, "<" + _PCD_TYPES[(t.upper(), s)], (c,) if c > 1 else ())
                              for f, s, t, c in zip(fields, sizes, types, counts)])
        except KeyError as exc:
            raise BadInput("PCD %s: unsupported field type %s" % (path, exc)) from exc
        if len(raw) - start < n * dtype.itemsize:
            raise BadInput("PCD %s is truncated: %d bytes for %d points of %d bytes"
                           % (path, len(raw) - start, n, dtype.itemsize))
        rec = np.frombuffer(raw, dtype=dtype, count=n, offset=start)
        xyz = np.stack([rec["x"], rec["y"], rec["z"]], axis=1)
    else:
        raise BadInput("PCD %s: DATA %s is not supported (ascii or binary only)" % (path, data))
    return xyz.astype(np.float32).reshape(height, width, 3)


def save_pcd(path: Union[str, Path], cloud: np.ndarray) -> None:
    """Write an organized (H, W, 3) cloud as a binary PCD (x y z float32, NaN kept)."""
    c = np.ascontiguousarray(np.asarray(cloud, dtype="<f4"))
    if c.ndim != 3 or c.shape[2] != 3:
        raise BadInput("organized cloud must be (H, W, 3), got %s" % (c.shape,))
    height, width = c.shape[:2]
    header = ("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\n"
              "SIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH %d\nHEIGHT %d\n"
              "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA binary\n" % (width, height, width * height))
    Path(path).write_bytes(header.encode("ascii") + c.tobytes())


def load_cloud(path: Union[str, Path]) -> np.ndarray:
    """``.npy`` (H, W, 3) or organized ``.pcd`` -> (H, W, 3) float32, camera frame, m."""
    p = Path(path)
    if not p.is_file():
        raise BadInput("cloud file %s does not exist" % p)
    if p.suffix.lower() == ".npy":
        try:
            arr = np.load(str(p), allow_pickle=False)
        except (ValueError, OSError) as exc:
            raise BadInput("cannot read %s as a numpy array: %s" % (p, exc)) from exc
        if arr.ndim != 3 or arr.shape[2] != 3 or not np.issubdtype(arr.dtype, np.floating):
            raise BadInput("%s must hold an organized (H, W, 3) float cloud, got %s %s"
                           % (p, arr.shape, arr.dtype))
        return arr.astype(np.float32)
    if p.suffix.lower() == ".pcd":
        return load_pcd(p)
    raise BadInput("cloud %s: expected .npy or .pcd" % p)
