"""Data passed between backends, the core and its users (plain dataclasses, numpy arrays)."""

from dataclasses import dataclass, field
from typing import Dict, List

import numpy as np


@dataclass
class ControllerSample:
    """One tracked controller reading.

    t: seconds on the backend's clock; device: "left" or "right";
    position: (3,) metres and orientation: (4,) unit quaternion x y z w, both of the controller
    in the VR tracking frame; valid: the tracker's own validity flag;
    inputs: button (0/1) and axis (-1..1 or 0..1) values by the names of the mapping file.
    """

    t: float
    device: str
    position: np.ndarray
    orientation: np.ndarray
    valid: bool = True
    inputs: Dict[str, float] = field(default_factory=dict)


@dataclass
class Reference:
    """What the core makes of one arm at one instant (a CartesianReference without ROS).

    position (m) and orientation (x y z w) are T_r in the robot world frame; linear (m/s) and
    angular (rad/s) are the feedforward twist in the world frame; engaged is the clutch;
    clamped tells that the workspace box limited the position.
    """

    t: float
    arm: str
    position: np.ndarray
    orientation: np.ndarray
    linear: np.ndarray
    angular: np.ndarray
    engaged: bool
    clamped: bool = False

    def pose_list(self) -> List[float]:
        """[x, y, z, qx, qy, qz, qw] as plain floats."""
        return [float(v) for v in self.position] + [float(v) for v in self.orientation]


@dataclass
class HapticPulse:
    """One vibration command: intensity in [0, 1], duration_us of the pulse (microseconds)."""

    t: float
    arm: str
    intensity: float
    duration_us: int
    reason: str  # "workspace" | "tracking_loss"


@dataclass
class Event:
    """Something the operator or the log should know (engaged, tracking_lost, ...)."""

    t: float
    arm: str  # "left", "right" or "" (both / none)
    kind: str
    message: str

    def as_dict(self) -> Dict[str, object]:
        return {"t": self.t, "arm": self.arm, "kind": self.kind, "message": self.message}
