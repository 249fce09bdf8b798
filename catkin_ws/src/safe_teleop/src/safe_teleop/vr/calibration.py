"""Workspace calibration: gather the reference positions a sweep produces, fit the box.

The operator holds the clutch and sweeps both controllers over the region the hands should
reach; every engaged reference position (world frame, both arms) goes into one point set,
whose convex hull gives the axis-aligned box (``workspace.fit_box``).
"""

from typing import List

import numpy as np

from safe_teleop.vr.data import Reference
from safe_teleop.vr.workspace import Box, fit_box


class Calibrator:
    """Collects engaged reference positions (m, world frame) and fits the workspace box."""

    def __init__(self, frame: str = "world", padding_m: float = 0.0):
        self.frame = frame
        self.padding_m = float(padding_m)
        self.points: List[np.ndarray] = []

    def add(self, reference: Reference) -> bool:
        """Keep the reference's position when the arm is engaged; True when kept."""
        if not reference.engaged or not np.all(np.isfinite(reference.position)):
            return False
        self.points.append(np.asarray(reference.position, dtype=float).copy())
        return True

    def fit(self, min_extent_m: float = 0.02) -> Box:
        """The box around the hull of the kept positions, grown by padding_m on every side."""
        pts = np.array(self.points) if self.points else np.zeros((0, 3))
        box = fit_box(pts, self.frame, min_extent_m)
        if self.padding_m:
            box = Box(box.lo - self.padding_m, box.hi + self.padding_m, box.frame, box.samples,
                      box.hull_volume_m3)
        return box

    @property
    def count(self) -> int:
        return len(self.points)
