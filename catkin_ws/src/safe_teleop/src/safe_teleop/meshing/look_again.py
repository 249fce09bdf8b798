"""Look again: where to point the head to see a held obstacle from other angles (no rospy).

``mesher_node`` serves ``/safe_teleop/look_again``: it turns the head so that the obstacle's
centre is in the middle of the image, then pans ``pan_rad`` to each side, takes one cloud at
each pose, keeps the points near the held hull (``crop``), meshes each with the pipeline
"complete" and fuses them with the views it already holds (``fusion.fuse``). The head is the
TIAGo's: ``head_1_joint`` pans about the torso's vertical axis (positive: to the left),
``head_2_joint`` tilts (negative: down). Angles are radians, points metres.
"""

import math
from typing import List, Tuple

import numpy as np
from scipy.spatial import ConvexHull

HEAD_JOINTS = ("head_1_joint", "head_2_joint")
PAN_LIMITS = (-1.24, 1.24)  # rad, TIAGo head_1_joint
TILT_LIMITS = (-0.98, 0.72)  # rad, TIAGo head_2_joint


def centre_head(target_world: np.ndarray, T_world_camera: np.ndarray,
                head_now: Tuple[float, float]) -> Tuple[float, float]:
    """(pan, tilt) that bring ``target_world`` near the image centre of the optical frame
    ``T_world_camera`` (x right, y down, z forward), from the head's current (pan, tilt):
    a first-order step (the camera sits off the pan and tilt axes, a few cm: the object ends
    up within a few degrees of the centre, which is all a look needs)."""
    rel = (np.asarray(target_world, float) - T_world_camera[:3, 3]) @ T_world_camera[:3, :3]
    if rel[2] <= 1e-6:
        raise ValueError("the object is behind the camera")
    pan = head_now[0] - math.atan2(rel[0], rel[2])
    tilt = head_now[1] - math.atan2(rel[1], math.hypot(rel[0], rel[2]))
    return clamp_head(pan, tilt)


def clamp_head(pan: float, tilt: float) -> Tuple[float, float]:
    """(pan, tilt) within the head's joint limits."""
    return (float(np.clip(pan, *PAN_LIMITS)), float(np.clip(tilt, *TILT_LIMITS)))


def pan_poses(centre: Tuple[float, float], pan_rad: float) -> List[Tuple[float, float]]:
    """The head poses of one look: the object to the right of the centre, then to the
    left (pan_rad each way), within the joint limits; duplicates dropped."""
    out: List[Tuple[float, float]] = []
    for offset in (-pan_rad, pan_rad):
        pose = clamp_head(centre[0] + offset, centre[1])
        if all(abs(pose[0] - p[0]) > 1e-3 for p in out):
            out.append(pose)
    return out


def crop(points_world: np.ndarray, hull_vertices: np.ndarray, margin_m: float) -> np.ndarray:
    """(N,) bool: finite points within ``margin_m`` of the convex hull of ``hull_vertices``
    (its facets pushed out by the margin: a slightly larger region near the edges)."""
    finite = np.isfinite(points_world).all(axis=1)
    out = np.zeros(len(points_world), dtype=bool)
    if not finite.any():
        return out
    eq = ConvexHull(hull_vertices).equations
    idx = np.flatnonzero(finite)
    signed = points_world[idx] @ eq[:, :3].T + eq[:, 3]
    out[idx] = signed.max(axis=1) <= margin_m
    return out
