"""One-Euro filters (Casiez et al. 2012) for controller position and orientation, bounded lag.

The cutoff adapts to the speed: cutoff_hz = min_cutoff_hz + beta * |filtered speed|. Each
step is a first-order low-pass with alpha = 1 / (1 + tau / dt), tau = 1 / (2 pi cutoff_hz),
so the time lag on a ramp is tau <= 1 / (2 pi min_cutoff_hz) (``OneEuroParams.max_lag_s``).
The filtered derivative is the velocity estimate used for the feedforward twist.
"""

import math
from typing import Optional

import numpy as np

from safe_teleop import rotations
from safe_teleop.errors import BadInput
from safe_teleop.vr.params import OneEuroParams


def smoothing_factor(dt_s: float, cutoff_hz: float) -> float:
    """alpha of a first-order low-pass with this cutoff for a step of dt_s seconds."""
    tau = 1.0 / (2.0 * math.pi * cutoff_hz)
    return 1.0 / (1.0 + tau / dt_s)


def _check_sample(t: float, last_t: Optional[float]) -> float:
    if not math.isfinite(t):
        raise BadInput("filter time must be finite, got %r" % t)
    if last_t is None:
        return 0.0
    dt = t - last_t
    if dt < 0.0:
        raise BadInput("filter time goes backwards (%.6f s after %.6f s)" % (t, last_t))
    return dt


class PositionFilter:
    """One-Euro filter of a 3-vector (m) with its velocity estimate (m/s)."""

    def __init__(self, params: OneEuroParams):
        self.params = params
        self.reset()

    def reset(self) -> None:
        """Forget the history; the next sample passes through unchanged."""
        self.t: Optional[float] = None
        self.value: Optional[np.ndarray] = None
        self.raw: Optional[np.ndarray] = None
        self.velocity = np.zeros(3)

    def __call__(self, t: float, x) -> np.ndarray:
        """Filtered value at time t (s) of the raw sample x (3 values, m)."""
        x = np.asarray(x, dtype=float).reshape(3)
        if not np.all(np.isfinite(x)):
            raise BadInput("position sample %s is not finite" % x.tolist())
        dt = _check_sample(t, self.t)
        if self.value is None:
            self.value, self.raw, self.t = x.copy(), x.copy(), t
            return self.value.copy()
        if dt <= 0.0:
            return self.value.copy()
        a_d = smoothing_factor(dt, self.params.d_cutoff_hz)
        self.velocity = self.velocity + a_d * ((x - self.raw) / dt - self.velocity)
        cutoff = self.params.min_cutoff_hz + self.params.beta * float(np.linalg.norm(self.velocity))
        a = smoothing_factor(dt, cutoff)
        self.value = self.value + a * (x - self.value)
        self.raw, self.t = x, t
        return self.value.copy()


class OrientationFilter:
    """One-Euro filter of a unit quaternion (x y z w) with its angular velocity (rad/s).

    The angular velocity is spatial (expressed in the frame of the quaternions): the raw one is
    the rotation vector of q_k * q_{k-1}^-1 over dt. Smoothing is a slerp by alpha.
    """

    def __init__(self, params: OneEuroParams):
        self.params = params
        self.reset()

    def reset(self) -> None:
        """Forget the history; the next sample passes through unchanged."""
        self.t: Optional[float] = None
        self.value: Optional[np.ndarray] = None
        self.raw: Optional[np.ndarray] = None
        self.angular_velocity = np.zeros(3)

    def __call__(self, t: float, q) -> np.ndarray:
        """Filtered orientation at time t (s) of the raw unit quaternion q."""
        q = rotations.normalize(q)
        dt = _check_sample(t, self.t)
        if self.value is None:
            self.value, self.raw, self.t = q.copy(), q.copy(), t
            return self.value.copy()
        q = rotations.same_hemisphere(q, self.raw)
        if dt <= 0.0:
            return self.value.copy()
        raw_w = rotations.to_rotvec(rotations.multiply(q, rotations.conjugate(self.raw))) / dt
        a_d = smoothing_factor(dt, self.params.d_cutoff_hz)
        self.angular_velocity = self.angular_velocity + a_d * (raw_w - self.angular_velocity)
        cutoff = (self.params.min_cutoff_hz
                  + self.params.beta * float(np.linalg.norm(self.angular_velocity)))
        a = smoothing_factor(dt, cutoff)
        self.value = rotations.slerp(self.value, q, a)
        self.raw, self.t = q, t
        return self.value.copy()
