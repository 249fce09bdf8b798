"""Rotations and rigid transforms of the package: the one module every caller uses.

Quaternions are (x, y, z, w), the order of geometry_msgs, pybullet, OpenVR-to-ROS code and
scipy's default (scalar last). Rotations are active (q * v * q^-1); a 4x4 ``T_a_b`` maps
points of frame b into frame a (m). Every function takes array-likes and returns numpy
arrays; a zero or non-finite quaternion raises ``BadInput``.

scipy's ``Rotation`` is the reference: ``from_yaw`` and ``yaw_of`` use it, ``rotation(q)``
hands a caller one, and tests/core/test_rotations.py checks every closed form here against
it. The per-sample functions (product, inverse, matrix <-> quaternion, rotation vector,
slerp) are closed-form numpy: vr_node runs them at 100 Hz per arm and replays at 500 Hz, where
scipy's 8-80 us a call (scipy 1.17) made the VR orientation path 9x slower (47 -> 415 us a
tick), vr_node miss its rate under load and a replay's CPU grow by about a quarter.
"""

import math
from typing import Any, Sequence

import numpy as np

from safe_teleop.errors import BadInput

IDENTITY = np.array([0.0, 0.0, 0.0, 1.0])


def normalize(q) -> np.ndarray:
    """Unit quaternion from ``q`` (4 values, x y z w); BadInput for a zero or non-finite one."""
    q = np.asarray(q, dtype=float).reshape(4)
    n = float(np.linalg.norm(q))
    if not math.isfinite(n) or n < 1e-9:
        raise BadInput("quaternion %s has no direction (norm %g)" % (q.tolist(), n))
    return q / n


def _scipy_rotation():
    # imported on first use: the per-sample functions need no scipy
    from scipy.spatial.transform import Rotation

    return Rotation


def rotation(q) -> Any:
    """scipy Rotation of a quaternion (x y z w, normalized here)."""
    return _scipy_rotation().from_quat(normalize(q))


def multiply(a, b) -> np.ndarray:
    """Hamilton product a * b: the rotation b first, then a (scipy: ``R(a) * R(b)``)."""
    ax, ay, az, aw = (float(v) for v in a)
    bx, by, bz, bw = (float(v) for v in b)
    return np.array([aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw,
                     aw * bw - ax * bx - ay * by - az * bz])


def conjugate(q) -> np.ndarray:
    """Inverse of a unit quaternion (the vector part negated)."""
    return np.array([-float(q[0]), -float(q[1]), -float(q[2]), float(q[3])])


def to_matrix(q) -> np.ndarray:
    """3x3 rotation matrix of a quaternion (x y z w; normalized here)."""
    x, y, z, w = normalize(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def from_matrix(m) -> np.ndarray:
    """Unit quaternion (x y z w) of a 3x3 rotation matrix (Shepperd's method: the largest of
    w, x, y, z first, so no division by a small number)."""
    m = np.asarray(m, dtype=float)
    if m.shape != (3, 3) or not np.isfinite(m).all():
        raise BadInput("rotation matrix must be a finite 3x3, got shape %s" % (m.shape,))
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    if tr > 0.0:
        s = 2.0 * math.sqrt(tr + 1.0)
        q = [(m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, 0.25 * s]
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        q = [0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s, (m[2, 1] - m[1, 2]) / s]
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        q = [(m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s, (m[0, 2] - m[2, 0]) / s]
    else:
        s = 2.0 * math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        q = [(m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s, (m[1, 0] - m[0, 1]) / s]
    return normalize(np.array(q))


def to_rotvec(q) -> np.ndarray:
    """Rotation vector (axis * angle, rad) of a quaternion, angle in [0, pi]."""
    q = normalize(q)
    if q[3] < 0.0:
        q = -q
    s = float(np.linalg.norm(q[:3]))
    if s < 1e-12:
        return 2.0 * q[:3]
    return q[:3] / s * (2.0 * math.atan2(s, q[3]))


def from_rotvec(v) -> np.ndarray:
    """Unit quaternion of a rotation vector (axis * angle, rad)."""
    v = np.asarray(v, dtype=float).reshape(3)
    angle = float(np.linalg.norm(v))
    if angle < 1e-12:
        return normalize(np.array([0.5 * v[0], 0.5 * v[1], 0.5 * v[2], 1.0]))
    s = math.sin(0.5 * angle) / angle
    return np.array([v[0] * s, v[1] * s, v[2] * s, math.cos(0.5 * angle)])


def from_yaw(yaw: float) -> np.ndarray:
    """Quaternion of a rotation by ``yaw`` (rad) about z: (0, 0, sin(yaw/2), cos(yaw/2))."""
    return _scipy_rotation().from_euler("z", float(yaw)).as_quat()


def yaw_of(q) -> float:
    """Heading (rad, in [-pi, pi]) of a quaternion: the yaw of its intrinsic Z-Y-X (ROS
    roll-pitch-yaw) angles, atan2(2 (w z + x y), 1 - 2 (y^2 + z^2))."""
    return float(rotation(q).as_euler("ZYX")[0])


def angle_between(a, b) -> float:
    """Angle (rad, in [0, pi]) of the rotation taking quaternion a to b."""
    d = multiply(normalize(b), conjugate(normalize(a)))
    return 2.0 * math.atan2(float(np.linalg.norm(d[:3])), abs(float(d[3])))


def slerp(a, b, t: float) -> np.ndarray:
    """Spherical interpolation from a (t=0) to b (t=1), along the shorter arc (exact: the
    rotation vector of b a^-1, scaled by t; no linear shortcut for close quaternions)."""
    a = normalize(a)
    delta = multiply(normalize(b), conjugate(a))
    return normalize(multiply(from_rotvec(float(t) * to_rotvec(delta)), a))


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
