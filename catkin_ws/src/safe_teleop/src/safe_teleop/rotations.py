"""Rotations and rigid transforms of the package, through scipy's ``Rotation``.

Quaternions are (x, y, z, w), the order of geometry_msgs, pybullet, OpenVR-to-ROS code and
scipy's default (scalar last). Rotations are active (q * v * q^-1); a 4x4 ``T_a_b`` maps
points of frame b into frame a (m). Every function takes array-likes and returns numpy
arrays; a zero or non-finite quaternion raises ``BadInput``.
"""

import math
from typing import Sequence

import numpy as np
from scipy.spatial.transform import Rotation

from safe_teleop.errors import BadInput

IDENTITY = np.array([0.0, 0.0, 0.0, 1.0])


def normalize(q) -> np.ndarray:
    """Unit quaternion from ``q`` (4 values, x y z w); BadInput for a zero or non-finite one."""
    q = np.asarray(q, dtype=float).reshape(4)
    n = float(np.linalg.norm(q))
    if not math.isfinite(n) or n < 1e-9:
        raise BadInput("quaternion %s has no direction (norm %g)" % (q.tolist(), n))
    return q / n


def rotation(q) -> Rotation:
    """scipy Rotation of a quaternion (x y z w, normalized here)."""
    return Rotation.from_quat(normalize(q))


def multiply(a, b) -> np.ndarray:
    """Quaternion of the composition a * b (apply b first, then a)."""
    return (rotation(a) * rotation(b)).as_quat()


def conjugate(q) -> np.ndarray:
    """Inverse of a unit quaternion (the vector part negated)."""
    return rotation(q).inv().as_quat()


def to_matrix(q) -> np.ndarray:
    """3x3 rotation matrix of a quaternion (x y z w)."""
    return rotation(q).as_matrix()


def from_matrix(m) -> np.ndarray:
    """Unit quaternion (x y z w) of a 3x3 rotation matrix."""
    m = np.asarray(m, dtype=float)
    if m.shape != (3, 3) or not np.isfinite(m).all():
        raise BadInput("rotation matrix must be a finite 3x3, got shape %s" % (m.shape,))
    return Rotation.from_matrix(m).as_quat()


def to_rotvec(q) -> np.ndarray:
    """Rotation vector (axis * angle, rad) of a quaternion, angle in [0, pi]."""
    return rotation(q).as_rotvec()


def from_rotvec(v) -> np.ndarray:
    """Unit quaternion of a rotation vector (axis * angle, rad)."""
    return Rotation.from_rotvec(np.asarray(v, dtype=float).reshape(3)).as_quat()


def from_yaw(yaw: float) -> np.ndarray:
    """Quaternion of a rotation by ``yaw`` (rad) about z: (0, 0, sin(yaw/2), cos(yaw/2))."""
    return Rotation.from_euler("z", float(yaw)).as_quat()


def yaw_of(q) -> float:
    """Heading (rad, in [-pi, pi]) of a quaternion: the yaw of its intrinsic Z-Y-X (ROS
    roll-pitch-yaw) angles, atan2(2 (w z + x y), 1 - 2 (y^2 + z^2))."""
    return float(rotation(q).as_euler("ZYX")[0])


def angle_between(a, b) -> float:
    """Angle (rad, in [0, pi]) of the rotation taking quaternion a to b."""
    return float((rotation(b) * rotation(a).inv()).magnitude())


def slerp(a, b, t: float) -> np.ndarray:
    """Spherical interpolation from a (t=0) to b (t=1), along the shorter arc."""
    ra = rotation(a)
    delta = (rotation(b) * ra.inv()).as_rotvec()   # angle <= pi: the shorter arc
    return (Rotation.from_rotvec(float(t) * delta) * ra).as_quat()


def same_hemisphere(q, reference) -> np.ndarray:
    """q or -q, whichever is closer to ``reference`` (same rotation, continuous sign)."""
    q = np.asarray(q, dtype=float)
    return q if float(np.dot(q, reference)) >= 0.0 else -q


def pose_matrix(position: Sequence[float], quaternion: Sequence[float]) -> np.ndarray:
    """4x4 homogeneous transform of a position (m) and a quaternion (x y z w)."""
    p = np.asarray(position, dtype=float).reshape(3)
    if not np.isfinite(p).all():
        raise BadInput("position %s must be finite" % p.tolist())
    T = np.eye(4)
    T[:3, :3] = to_matrix(quaternion)
    T[:3, 3] = p
    return T
