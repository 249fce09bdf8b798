"""Tracking-loss detection for one controller.

A controller is lost on an invalid pose (the tracker's flag, a non-finite value, a quaternion
far from unit length), on a jump between two samples beyond ``max_jump_m`` / ``max_jump_rad``,
or when no sample came for ``timeout_s``. It is tracked again after ``recover_samples``
consecutive good samples; the core then still waits for a fresh clutch press.
"""

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np

from safe_teleop import rotations
from safe_teleop.vr.data import ControllerSample
from safe_teleop.vr.params import TrackingParams


@dataclass
class TrackingChange:
    """A change of tracking state: kind is "tracking_lost" or "tracking_ok"."""

    kind: str
    message: str


def sample_problem(sample: ControllerSample) -> Optional[str]:
    """Why a sample's pose cannot be used, or None when it can."""
    if not sample.valid:
        return "the tracker flags the pose invalid"
    p = np.asarray(sample.position, dtype=float)
    q = np.asarray(sample.orientation, dtype=float)
    if p.shape != (3,) or q.shape != (4,):
        return "pose has the wrong shape"
    if not (np.all(np.isfinite(p)) and np.all(np.isfinite(q))):
        return "pose is not finite"
    n = float(np.linalg.norm(q))
    if abs(n - 1.0) > 0.1:
        return "quaternion norm %.3f is not 1" % n
    return None


class TrackingMonitor:
    """Tracking state of one controller, updated sample by sample."""

    def __init__(self, params: TrackingParams):
        self.params = params
        self.ok = False
        self.good = 0
        self.last_t: Optional[float] = None
        self.last_p: Optional[np.ndarray] = None
        self.last_q: Optional[np.ndarray] = None

    def update(self, sample: ControllerSample) -> Optional[TrackingChange]:
        """Account for one sample; a TrackingChange when the state changes."""
        problem = sample_problem(sample)
        self.last_t = sample.t
        if problem is not None:
            self.last_p = self.last_q = None
            return self._lose(problem)
        p = np.asarray(sample.position, dtype=float)
        q = rotations.normalize(sample.orientation)
        jump = None
        if self.last_p is not None:
            d = float(np.linalg.norm(p - self.last_p))
            a = rotations.angle_between(q, self.last_q)
            if d > self.params.max_jump_m:
                jump = "position jumped %.3f m in one sample (bound %.3f m)" % (
                    d, self.params.max_jump_m)
            elif a > self.params.max_jump_rad:
                jump = "orientation jumped %.2f rad in one sample (bound %.2f rad)" % (
                    a, self.params.max_jump_rad)
        self.last_p, self.last_q = p, q
        if jump is not None:
            return self._lose(jump)
        self.good += 1
        if not self.ok and self.good >= self.params.recover_samples:
            self.ok = True
            return TrackingChange("tracking_ok", "tracked (%d good samples)" % self.good)
        return None

    def check_timeout(self, t: float) -> Optional[TrackingChange]:
        """Lose the controller when its last sample is older than timeout_s at time t (s)."""
        if self.last_t is None or not math.isfinite(t):
            return None
        age = t - self.last_t
        if age > self.params.timeout_s:
            self.last_p = self.last_q = None
            return self._lose("no sample for %.3f s (timeout %.3f s)"
                              % (age, self.params.timeout_s))
        return None

    def _lose(self, why: str) -> Optional[TrackingChange]:
        self.good = 0
        if not self.ok:
            return None
        self.ok = False
        return TrackingChange("tracking_lost", why)
