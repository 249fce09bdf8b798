"""Organized clouds on disk: ``.npy`` (H, W, 3) float arrays and organized ``.pcd`` files.

PCD files are read with Open3D (``safe_teleop.cloud_files``: ascii, binary and
binary_compressed, FLOAT32 or FLOAT64 x, y, z; other fields ignored); the cloud must be
organized (HEIGHT x WIDTH = the image size: an unorganized ``HEIGHT 1`` cloud cannot be
registered to the image). ``save_pcd`` writes the organized binary PCD itself: Open3D's writer
keeps no HEIGHT x WIDTH layout.
"""

from pathlib import Path
from typing import Union

import numpy as np

from safe_teleop.cloud_files import pcd_header, read_points
from safe_teleop.errors import BadInput


def load_pcd(path: Union[str, Path]) -> np.ndarray:
    """An organized PCD file -> (HEIGHT, WIDTH, 3) float32 (x, y, z; NaN kept), read with
    Open3D (``safe_teleop.cloud_files``); the layout comes from the header."""
    xyz = read_points(path)
    header = pcd_header(path)
    try:
        width, height = int(header["WIDTH"][0]), int(header["HEIGHT"][0])
    except (KeyError, IndexError, ValueError) as exc:
        raise BadInput("malformed PCD header in %s: %s" % (path, exc)) from exc
    if xyz.shape[0] != width * height:
        raise BadInput("PCD %s: %d points read for WIDTH %d x HEIGHT %d"
                       % (path, xyz.shape[0], width, height))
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
