"""The operator workspace: an axis-aligned box in the robot world frame.

Calibration (``fit_box``): the operator sweeps the controllers; the reference positions they
produce are gathered, their convex hull is built (scipy/qhull) and the hull's axis-aligned
bounding box is the workspace, saved as YAML::

    frame: world          # frame of the box
    min: [x, y, z]        # m
    max: [x, y, z]        # m
    samples: 1234         # positions the hull was built from
    hull_volume_m3: 0.05  # volume of the swept hull (m^3)

At run time references are clamped into the box (``WorkspaceClamp``; a clamped pose keeps
being published) and the haptic intensity grows from 0, ``margin_m`` inside a face, to 1 at
the face and beyond (``haptic_intensity``).
"""

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, Optional, Tuple

import numpy as np
import yaml

from safe_teleop.errors import BadInput
from safe_teleop.yaml_file import read_yaml


@dataclass
class Box:
    """Axis-aligned box [lo, hi] (m) in ``frame``."""

    lo: np.ndarray
    hi: np.ndarray
    frame: str = "world"
    samples: int = 0
    hull_volume_m3: float = 0.0

    def __post_init__(self) -> None:
        self.lo = np.asarray(self.lo, dtype=float).reshape(3)
        self.hi = np.asarray(self.hi, dtype=float).reshape(3)
        if not (np.all(np.isfinite(self.lo)) and np.all(np.isfinite(self.hi))):
            raise BadInput("workspace box corners must be finite")
        if not np.all(self.hi > self.lo):
            raise BadInput("workspace box needs max > min on every axis, got min %s max %s"
                           % (self.lo.tolist(), self.hi.tolist()))

    def distance_inside(self, p) -> float:
        """Distance (m) from p to the nearest face: positive inside, negative outside."""
        p = np.asarray(p, dtype=float)
        inside = np.minimum(p - self.lo, self.hi - p)
        if np.all(inside >= 0.0):
            return float(np.min(inside))
        outside = np.maximum(0.0, np.maximum(self.lo - p, p - self.hi))
        return -float(np.linalg.norm(outside))

    def clamp(self, p) -> np.ndarray:
        return np.clip(np.asarray(p, dtype=float), self.lo, self.hi)

    def as_dict(self) -> Dict[str, Any]:
        return {"frame": self.frame, "min": [float(v) for v in self.lo],
                "max": [float(v) for v in self.hi], "samples": int(self.samples),
                "hull_volume_m3": float(self.hull_volume_m3)}


def fit_box(points, frame: str = "world", min_extent_m: float = 0.02) -> Box:
    """Box around the convex hull of swept positions (N x 3, m).

    BadInput when there are too few finite points or they span no volume (every side of the
    box must be at least ``min_extent_m``: a sweep along a line or in a plane is not a workspace).
    """
    from scipy.spatial import ConvexHull

    try:
        from scipy.spatial import QhullError
    except ImportError:  # scipy < 1.8 (Noetic's Python 3.8 wheels may be older)
        from scipy.spatial.qhull import QhullError

    pts = np.asarray(points, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise BadInput("workspace calibration needs N x 3 positions, got shape %s" % (pts.shape,))
    pts = pts[np.all(np.isfinite(pts), axis=1)]
    if len(pts) < 4:
        raise BadInput("workspace calibration needs at least 4 valid positions, got %d" % len(pts))
    extent = pts.max(axis=0) - pts.min(axis=0)
    if np.any(extent < min_extent_m):
        raise BadInput("the sweep spans only %s m per axis; sweep the controllers over the whole "
                       "workspace (each side >= %.3f m)"
                       % (np.round(extent, 4).tolist(), min_extent_m))
    try:
        hull = ConvexHull(pts)
    except QhullError as exc:
        raise BadInput("the sweep spans no volume: %s" % str(exc).splitlines()[0]) from None
    vertices = pts[hull.vertices]
    return Box(vertices.min(axis=0), vertices.max(axis=0), frame, len(pts), float(hull.volume))


def save_box(box: Box, path: str) -> Path:
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    text = ("# Workspace box from safe_teleop vr_calibrate: axis-aligned, metres, in frame.\n"
            + yaml.safe_dump(box.as_dict(), sort_keys=False, default_flow_style=None))
    p.write_text(text)
    return p


def box_from_dict(data: Any, where: str = "workspace") -> Box:
    if not isinstance(data, dict) or "min" not in data or "max" not in data:
        raise BadInput("%s must have 'min' and 'max' ([x, y, z], m)" % where)
    try:
        lo = [float(v) for v in data["min"]]
        hi = [float(v) for v in data["max"]]
    except (TypeError, ValueError):
        raise BadInput("%s min/max must be lists of 3 numbers" % where) from None
    if len(lo) != 3 or len(hi) != 3:
        raise BadInput("%s min/max must be lists of 3 numbers" % where)
    return Box(np.array(lo), np.array(hi), str(data.get("frame", "world")),
               int(data.get("samples", 0)), float(data.get("hull_volume_m3", 0.0)))


def load_box(path: str) -> Box:
    return box_from_dict(read_yaml(path, "workspace file"), "workspace file %s" % path)


def haptic_intensity(distance_inside_m: float, margin_m: float) -> float:
    """Vibration intensity in [0, 1]: 0 at margin_m or more inside, growing linearly to 1 at
    the face, 1 outside. Non-increasing in the distance."""
    if distance_inside_m != distance_inside_m:
        return 1.0
    return float(min(1.0, max(0.0, (margin_m - distance_inside_m) / margin_m)))


class WorkspaceClamp:
    """Clamps one arm's reference positions into the box without a jump at engagement.

    If an arm engages outside the box (its end effector is there), the allowed region first
    stretches to include that point and then shrinks back to the box, axis by axis, as the
    reference moves inward: the reference never jumps and never moves further out.
    """

    def __init__(self, box: Optional[Box]):
        self.box = box
        self.lo = None if box is None else box.lo.copy()
        self.hi = None if box is None else box.hi.copy()

    def reset(self, anchor) -> bool:
        """New engagement at ``anchor`` (m); True when the anchor lies outside the box."""
        if self.box is None:
            return False
        a = np.asarray(anchor, dtype=float)
        self.lo = np.minimum(self.box.lo, a)
        self.hi = np.maximum(self.box.hi, a)
        return bool(np.any(a < self.box.lo) or np.any(a > self.box.hi))

    def __call__(self, p) -> Tuple[np.ndarray, np.ndarray]:
        """(clamped position, per-axis bool: the axis was clamped)."""
        p = np.asarray(p, dtype=float)
        if self.box is None:
            return p.copy(), np.zeros(3, dtype=bool)
        clamped = np.clip(p, self.lo, self.hi)
        self.lo = np.minimum(self.box.lo, clamped)
        self.hi = np.maximum(self.box.hi, clamped)
        return clamped, clamped != p
