"""Read point clouds from files: .npy ((N, 3) or (N, >=3) array), .ply and .pcd (Open3D,
through ``safe_teleop.cloud_files``)."""

import os

import numpy as np

from safe_teleop.cloud_files import read_points
from safe_teleop.errors import BadInput

SUFFIXES = (".npy", ".ply", ".pcd")


def read_cloud(path: str) -> np.ndarray:
    """(N, 3) float64 points of the file at ``path`` (frame and units as stored)."""
    if not os.path.isfile(path):
        raise BadInput("no such file: %s" % path)
    suffix = os.path.splitext(path)[1].lower()
    if suffix == ".npy":
        try:
            data = np.load(path, allow_pickle=False)
        except (ValueError, OSError) as exc:
            raise BadInput("cannot read %s as .npy: %s" % (path, exc)) from None
        if data.dtype.names:  # structured array with x, y, z fields
            if not {"x", "y", "z"} <= set(data.dtype.names):
                raise BadInput("%s: structured array without x, y, z fields" % path)
            data = np.stack([data["x"], data["y"], data["z"]], axis=-1)
        if data.ndim != 2 or data.shape[1] < 3:
            raise BadInput("%s: expected an (N, 3) array, got shape %s" % (path, data.shape))
        return np.asarray(data[:, :3], dtype=np.float64)
    if suffix in (".ply", ".pcd"):
        return read_points(path).astype(np.float64)
    raise BadInput("%s: unsupported cloud format %r (use %s)" % (path, suffix, ", ".join(SUFFIXES)))
