"""Parameters of the VR interface: one dataclass tree, validated once (``VrParams.from_dict``).

The YAML form is ``config/vr.yaml`` (every value commented with its unit); the node reads the
same keys from its private ``~`` namespace. Unknown keys are errors, so a typo never silently
falls back to a default.
"""

import math
from dataclasses import asdict, dataclass, field, fields
from typing import Any, Dict, List, Optional

from safe_teleop.errors import BadInput
from safe_teleop.yaml_file import read_yaml

ARMS = ("left", "right")
BACKENDS = ("openvr", "replay", "scripted")


def _check(cond: bool, message: str) -> None:
    if not cond:
        raise BadInput(message)


def _finite(name: str, value: Any) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise BadInput("%s must be a number, got %r" % (name, value)) from None
    _check(math.isfinite(v), "%s must be finite, got %r" % (name, value))
    return v


def _vector(name: str, value: Any, n: int) -> List[float]:
    _check(isinstance(value, (list, tuple)) and len(value) == n,
           "%s must be a list of %d numbers, got %r" % (name, n, value))
    return [_finite("%s[%d]" % (name, i), v) for i, v in enumerate(value)]


def _unit_quat(name: str, value: Any) -> List[float]:
    q = _vector(name, value, 4)
    norm = math.sqrt(sum(v * v for v in q))
    _check(abs(norm - 1.0) < 1e-3,
           "%s must be a unit quaternion (x y z w), norm is %g" % (name, norm))
    return [v / norm for v in q]


def _from_dict(cls, data: Optional[Dict[str, Any]], where: str):
    """Build dataclass ``cls`` from a dict, refusing unknown keys; nested dataclasses recurse."""
    if data is None:
        data = {}
    _check(isinstance(data, dict), "%s must be a mapping, got %r" % (where, data))
    known = {f.name: f for f in fields(cls)}
    unknown = sorted(set(data) - set(known))
    _check(not unknown, "%s: unknown key(s) %s (known: %s)" % (where, unknown, sorted(known)))
    kwargs = {}
    for name, value in data.items():
        sub = known[name].metadata.get("section")
        kwargs[name] = _from_dict(sub, value, where + "." + name) if sub else value
    obj = cls(**kwargs)
    obj.validate(where)
    return obj


@dataclass
class OneEuroParams:
    """One-Euro filter of one signal (position in m, orientation in rad).

    cutoff_hz = min_cutoff_hz + beta * |speed|, speed in m/s (position) or rad/s (orientation),
    so beta is in Hz per (m/s) or Hz per (rad/s). The time lag of a ramp is at most
    1 / (2 pi min_cutoff_hz) seconds.
    """

    min_cutoff_hz: float = 3.0
    beta: float = 10.0
    d_cutoff_hz: float = 5.0

    def validate(self, where: str) -> None:
        for name in ("min_cutoff_hz", "beta", "d_cutoff_hz"):
            setattr(self, name, _finite(where + "." + name, getattr(self, name)))
        _check(self.min_cutoff_hz > 0.0, where + ".min_cutoff_hz must be > 0")
        _check(self.d_cutoff_hz > 0.0, where + ".d_cutoff_hz must be > 0")
        _check(self.beta >= 0.0, where + ".beta must be >= 0")

    @property
    def max_lag_s(self) -> float:
        """Upper bound of the filter's time lag (s): the time constant at the minimum cutoff."""
        return 1.0 / (2.0 * math.pi * self.min_cutoff_hz)


@dataclass
class FilterParams:
    """Filters of the controller pose, and the lag bound they must respect (s)."""

    position: OneEuroParams = field(default_factory=OneEuroParams,
                                    metadata={"section": OneEuroParams})
    orientation: OneEuroParams = field(
        default_factory=lambda: OneEuroParams(min_cutoff_hz=3.0, beta=1.0, d_cutoff_hz=5.0),
        metadata={"section": OneEuroParams})
    max_lag_s: float = 0.06

    def validate(self, where: str) -> None:
        self.max_lag_s = _finite(where + ".max_lag_s", self.max_lag_s)
        for name in ("position", "orientation"):
            lag = getattr(self, name).max_lag_s
            _check(lag <= self.max_lag_s + 1e-12,
                   "%s.%s.min_cutoff_hz gives a lag up to %.3f s, over max_lag_s %.3f s"
                   % (where, name, lag, self.max_lag_s))


@dataclass
class TrackingParams:
    """When a controller counts as lost: invalid pose, a jump per sample, no sample for a while."""

    max_jump_m: float = 0.10        # position change between two samples (m)
    max_jump_rad: float = 0.8       # orientation change between two samples (rad)
    timeout_s: float = 0.2          # no sample for this long (s) = lost
    recover_samples: int = 5        # consecutive good samples before tracking counts as back

    def validate(self, where: str) -> None:
        for name in ("max_jump_m", "max_jump_rad", "timeout_s"):
            setattr(self, name, _finite(where + "." + name, getattr(self, name)))
            _check(getattr(self, name) > 0.0, "%s.%s must be > 0" % (where, name))
        _check(isinstance(self.recover_samples, int) and self.recover_samples >= 1,
               where + ".recover_samples must be an integer >= 1")


@dataclass
class HapticParams:
    """Vibration: workspace warning near the box faces, and the tracking-loss alarm."""

    margin_m: float = 0.08          # pulses start this far inside a face (m); full at the face
    rate_hz: float = 20.0           # pulses per second per controller (Hz)
    max_pulse_us: int = 3000        # pulse length at intensity 1 (us; OpenVR takes <= 3999)
    loss_vibrate_s: float = 0.5     # how long a tracking loss vibrates (s)

    def validate(self, where: str) -> None:
        for name in ("margin_m", "rate_hz", "loss_vibrate_s"):
            setattr(self, name, _finite(where + "." + name, getattr(self, name)))
            _check(getattr(self, name) > 0.0, "%s.%s must be > 0" % (where, name))
        _check(isinstance(self.max_pulse_us, int) and 0 < self.max_pulse_us <= 3999,
               where + ".max_pulse_us must be an integer in 1..3999")


@dataclass
class ReplayParams:
    """Replay backend: a CSV stream (or rosbag) played against the wall clock."""

    file: str = ""                  # STREAM.csv or .bag
    speed: float = 1.0              # playback speed (1 = real time)
    loop: bool = False              # start again at the end

    def validate(self, where: str) -> None:
        self.speed = _finite(where + ".speed", self.speed)
        _check(self.speed > 0.0, where + ".speed must be > 0")
        _check(isinstance(self.loop, bool), where + ".loop must be true or false")


@dataclass
class ScriptedParams:
    """Scripted backend: the twin's synthetic operator (see backends.scripted_backend)."""

    scenario: str = "sweep"         # sweep | clutch_cycles | idle
    amplitude_m: float = 0.10       # controller motion amplitude (m)
    period_s: float = 4.0           # motion period (s)
    duration_s: float = 20.0        # length of one run of the script (s); it then repeats

    def validate(self, where: str) -> None:
        for name in ("amplitude_m", "period_s", "duration_s"):
            setattr(self, name, _finite(where + "." + name, getattr(self, name)))
        _check(self.amplitude_m >= 0.0, where + ".amplitude_m must be >= 0")
        _check(self.period_s > 0.0 and self.duration_s > 0.0,
               where + ".period_s and duration_s must be > 0")


@dataclass
class VrParams:
    """Everything the VR core and node need (frames: VR tracking frame -> robot world frame)."""

    rate_hz: float = 100.0                      # reference publishing rate (Hz), >= 90
    world_frame: str = "world"                  # frame of the published references
    tool_frames: Dict[str, str] = field(default_factory=lambda: {
        "left": "hand_left_grasping_frame", "right": "hand_right_grasping_frame"})
    position_scale: float = 0.7                 # robot m per controller m, in [0.5, 1.0]
    q_world_vr: List[float] = field(default_factory=lambda: [0.5, -0.5, -0.5, 0.5])
    home: Dict[str, List[float]] = field(default_factory=lambda: {
        "left": [0.55, 0.25, 0.85, 0.0, 0.0, 0.0, 1.0],
        "right": [0.55, -0.25, 0.85, 0.0, 0.0, 0.0, 1.0]})
    backend: str = "openvr"                     # openvr | replay | scripted
    mapping: str = ""                           # buttons YAML ("" = config/vr_buttons.yaml)
    workspace: str = ""                         # workspace box YAML ("" = no box)
    wait_for_tf_s: float = 5.0                  # wait this long (s) for the tool frames at start
    filter: FilterParams = field(default_factory=FilterParams, metadata={"section": FilterParams})
    tracking: TrackingParams = field(default_factory=TrackingParams,
                                     metadata={"section": TrackingParams})
    haptics: HapticParams = field(default_factory=HapticParams, metadata={"section": HapticParams})
    replay: ReplayParams = field(default_factory=ReplayParams, metadata={"section": ReplayParams})
    scripted: ScriptedParams = field(default_factory=ScriptedParams,
                                     metadata={"section": ScriptedParams})

    def validate(self, where: str = "vr") -> None:
        self.rate_hz = _finite(where + ".rate_hz", self.rate_hz)
        _check(self.rate_hz >= 90.0, "%s.rate_hz must be >= 90 Hz, got %g" % (where, self.rate_hz))
        _check(isinstance(self.world_frame, str) and self.world_frame,
               where + ".world_frame must be a frame name")
        _check(isinstance(self.tool_frames, dict) and set(self.tool_frames) == set(ARMS)
               and all(isinstance(v, str) and v for v in self.tool_frames.values()),
               where + ".tool_frames must name a frame for left and right")
        self.position_scale = _finite(where + ".position_scale", self.position_scale)
        _check(0.5 <= self.position_scale <= 1.0,
               "%s.position_scale must be in [0.5, 1.0], got %g" % (where, self.position_scale))
        self.q_world_vr = _unit_quat(where + ".q_world_vr", self.q_world_vr)
        _check(isinstance(self.home, dict) and set(self.home) == set(ARMS),
               where + ".home must give a pose for left and right")
        self.home = {arm: _vector(where + ".home." + arm, self.home[arm], 7) for arm in ARMS}
        for arm in ARMS:
            self.home[arm][3:] = _unit_quat(where + ".home.%s quaternion" % arm, self.home[arm][3:])
        _check(self.backend in BACKENDS,
               "%s.backend must be one of %s, got %r" % (where, BACKENDS, self.backend))
        _check(isinstance(self.mapping, str) and isinstance(self.workspace, str),
               where + ".mapping and .workspace must be file paths (or empty)")
        self.wait_for_tf_s = _finite(where + ".wait_for_tf_s", self.wait_for_tf_s)
        _check(self.wait_for_tf_s >= 0.0, where + ".wait_for_tf_s must be >= 0")

    @classmethod
    def from_dict(cls, data: Optional[Dict[str, Any]]) -> "VrParams":
        """Validated parameters from a (possibly partial) dict; BadInput names the bad key."""
        return _from_dict(cls, data, "vr")

    def as_dict(self) -> Dict[str, Any]:
        return asdict(self)


def load_params(path: Optional[str] = None) -> VrParams:
    """Parameters from a YAML file (None: the defaults)."""
    if not path:
        return VrParams.from_dict({})
    return VrParams.from_dict(read_yaml(path, "VR parameter file") or {})
