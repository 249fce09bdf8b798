"""Point-cloud files (.pcd, .ply) read with Open3D, for every stage that reads one.

* ``read_points(path)``: (N, 3) x, y, z as stored (float32 or float64; NaN / inf points
  kept, so an organized PCD keeps its HEIGHT x WIDTH order). Open3D's tensor reader is used:
  it reads FLOAT64 fields, ascii, binary and binary_compressed PCDs.
* ``pcd_header(path)``: the PCD header's keys (FIELDS, WIDTH, HEIGHT, DATA, ...) as lists of
  words, for what Open3D does not keep (the organized layout).

A file that cannot be read (missing, garbage, truncated, no x, y, z) raises ``BadInput``.
"""

from pathlib import Path
from typing import Dict, List, Union

import numpy as np

from safe_teleop.errors import BadInput

SUFFIXES = (".pcd", ".ply")


def pcd_header(path: Union[str, Path]) -> Dict[str, List[str]]:
    """The header of a PCD file up to and including its DATA line (keys upper-case)."""
    header: Dict[str, List[str]] = {}
    with open(path, "rb") as f:
        for raw in f:
            line = raw.decode("ascii", "replace").strip()
            if not line or line.startswith("#"):
                continue
            key, _, rest = line.partition(" ")
            header[key.upper()] = rest.split()
            if key.upper() == "DATA":
                return header
    raise BadInput("PCD %s: the header has no DATA line" % path)


def read_points(path: Union[str, Path]) -> np.ndarray:
    """(N, 3) points of a .pcd / .ply file (frame and units as stored; NaN points kept)."""
    p = Path(path)
    if not p.is_file():
        raise BadInput("cloud file %s does not exist" % p)
    if p.suffix.lower() not in SUFFIXES:
        raise BadInput("%s: not a point-cloud file (%s)" % (p, ", ".join(SUFFIXES)))
    import open3d as o3d

    with o3d.utility.VerbosityContextManager(o3d.utility.VerbosityLevel.Error):
        cloud = o3d.t.io.read_point_cloud(str(p), remove_nan_points=False,
                                          remove_infinite_points=False)
    if "positions" not in cloud.point or cloud.is_empty():
        raise BadInput("%s: no points read (empty, truncated, no x, y, z fields, or not a "
                       "point cloud)" % p)
    return cloud.point.positions.numpy()
