"""Input checks for ``mesh_object``: clear ``BadInput`` messages, never a NaN downstream."""

from typing import Tuple

import numpy as np

from safe_teleop.errors import BadInput


def check_transform(T_world_camera: np.ndarray) -> np.ndarray:
    """Return T_world_camera as a (4, 4) float64 rigid transform or raise BadInput."""
    try:
        T = np.asarray(T_world_camera, dtype=np.float64)
    except (TypeError, ValueError):
        raise BadInput("T_world_camera is not a numeric 4x4 matrix") from None
    if T.shape != (4, 4):
        raise BadInput("T_world_camera must be 4x4, got shape %s" % (T.shape,))
    if not np.isfinite(T).all():
        raise BadInput("T_world_camera contains NaN or inf")
    R = T[:3, :3]
    if (np.abs(R @ R.T - np.eye(3)).max() > 1e-4 or abs(np.linalg.det(R) - 1.0) > 1e-4
            or np.abs(T[3] - [0, 0, 0, 1]).max() > 1e-9):
        raise BadInput("T_world_camera is not a rigid transform (rotation not orthonormal "
                       "or last row not [0 0 0 1])")
    return T


def finite_points(points_camera: np.ndarray, max_points: int) -> Tuple[np.ndarray, int]:
    """The finite rows of an (N, 3) array as float64, and how many rows were dropped.

    Raises BadInput for a wrong shape, a non-numeric array, more than ``max_points`` rows, or
    no finite row at all.
    """
    try:
        P = np.asarray(points_camera)
    except (TypeError, ValueError):
        raise BadInput("points are not a numeric array") from None
    if P.dtype.kind not in "fiu":
        raise BadInput("points must be a numeric (N, 3) array, got dtype %s" % P.dtype)
    if P.ndim != 2 or P.shape[1] != 3:
        raise BadInput("points must have shape (N, 3), got %s" % (P.shape,))
    if P.shape[0] == 0:
        raise BadInput("empty cloud: no points")
    if P.shape[0] > max_points:
        raise BadInput("cloud has %d points, more than max_points=%d"
                       % (P.shape[0], max_points))
    P = P.astype(np.float64, copy=False)
    # NaN and inf survive a row sum (a fast product); only then find the rows exactly
    with np.errstate(over="ignore", invalid="ignore"):
        row_sums = P @ np.ones(3)
    if np.isfinite(row_sums).all():
        keep, n_bad = None, 0
    else:
        keep = np.isfinite(P).all(axis=1)
        n_bad = int(P.shape[0] - np.count_nonzero(keep))
    if n_bad == P.shape[0]:
        raise BadInput("no finite point: all %d points are NaN or inf" % P.shape[0])
    if keep is not None and n_bad:
        P = P[keep]
    if np.abs(P).max() > 1e4:
        raise BadInput("points farther than 10 km from the camera: not metres?")
    return P, n_bad


def to_world(points_camera: np.ndarray, T_world_camera: np.ndarray) -> np.ndarray:
    """(N, 3) camera-frame points -> world frame."""
    out = points_camera @ T_world_camera[:3, :3].T
    out += T_world_camera[:3, 3]  # in place: the same sums, one (N, 3) array fewer
    return out
