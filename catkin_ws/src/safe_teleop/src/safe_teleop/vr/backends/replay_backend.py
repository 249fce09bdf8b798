"""Replay backend: a recorded controller stream (CSV, or a rosbag) played back.

CSV columns (docs/architecture.md, "STREAM.csv"): ``t`` (s), ``device`` (left|right),
``x y z`` (m) and
``qx qy qz qw`` of the controller in the VR tracking frame, ``valid`` (1/0), then one column
per input, named as in the button mapping (``inputs``). Columns of inputs that no action uses
may be left out (read as 0); unknown extra columns are ignored. A pose may be ``nan`` (a
tracking drop-out): that is data, not bad input.

Rosbag layout (optional): ``/vr/<device>/pose`` (geometry_msgs/PoseStamped, VR frame) and
``/vr/<device>/joy`` (sensor_msgs/Joy: ``buttons`` then ``axes`` in the mapping's input order,
buttons first by kind); header stamps give t. Reading bags needs the rosbag Python package.
"""

import csv
import math
from pathlib import Path
from typing import Dict, List, Optional

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.vr.buttons import ButtonMapping
from safe_teleop.vr.data import ControllerSample, HapticPulse
from safe_teleop.vr.params import ARMS

POSE_COLUMNS = ("t", "device", "x", "y", "z", "qx", "qy", "qz", "qw", "valid")
_TRUE = {"1", "true", "yes", "1.0"}
_FALSE = {"0", "false", "no", "0.0"}


def _number(text: str, column: str, line: int) -> float:
    try:
        return float(text)
    except (TypeError, ValueError):
        raise BadInput("line %d: column %s is not a number: %r" % (line, column, text)) from None


def read_csv(path: str, mapping: ButtonMapping) -> List[ControllerSample]:
    """All samples of a CSV stream, in file order (which must not go back in time)."""
    p = Path(path)
    if not p.is_file():
        raise BadInput("stream file %s does not exist" % p)
    with p.open(newline="") as f:
        reader = csv.reader(f)
        try:
            header = [h.strip() for h in next(reader)]
        except StopIteration:
            raise BadInput("stream file %s is empty" % p) from None
        except csv.Error as exc:
            raise BadInput("stream file %s is not CSV: %s" % (p, exc)) from None
        missing = [c for c in POSE_COLUMNS + tuple(mapping.action_inputs()) if c not in header]
        if missing:
            raise BadInput("stream %s lacks column(s) %s (has %s)" % (p, missing, header))
        col = {name: header.index(name) for name in header}
        inputs = [n for n in mapping.inputs if n in col]
        samples: List[ControllerSample] = []
        last_t = -math.inf
        try:
            for line, row in enumerate(reader, start=2):
                if not row or all(not c.strip() for c in row):
                    continue
                if len(row) < len(header):
                    raise BadInput("line %d has %d fields, the header has %d"
                                   % (line, len(row), len(header)))
                t = _number(row[col["t"]], "t", line)
                if not math.isfinite(t):
                    raise BadInput("line %d: t is not finite" % line)
                if t < last_t:
                    raise BadInput("line %d: t=%g goes back in time (previous %g)"
                                   % (line, t, last_t))
                last_t = t
                device = row[col["device"]].strip()
                if device not in ARMS:
                    raise BadInput("line %d: device must be left or right, got %r" % (line, device))
                pos = np.array([_number(row[col[c]], c, line) for c in ("x", "y", "z")])
                quat = np.array([_number(row[col[c]], c, line) for c in ("qx", "qy", "qz", "qw")])
                flag = row[col["valid"]].strip().lower()
                if flag not in _TRUE | _FALSE:
                    raise BadInput("line %d: valid must be 1 or 0, got %r" % (line, flag))
                values = {n: _number(row[col[n]], n, line) for n in inputs}
                samples.append(ControllerSample(t, device, pos, quat, flag in _TRUE, values))
        except csv.Error as exc:
            raise BadInput("stream file %s is not CSV: %s" % (p, exc)) from None
    if not samples:
        raise BadInput("stream file %s has a header but no samples" % p)
    return samples


def write_csv(samples: List[ControllerSample], path: str, mapping: ButtonMapping) -> Path:
    """Write samples as a CSV stream (the inverse of read_csv)."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    names = list(mapping.inputs)
    with p.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(list(POSE_COLUMNS) + names)
        for s in samples:
            w.writerow(["%.6f" % s.t, s.device] + ["%.6f" % v for v in s.position]
                       + ["%.7f" % v for v in s.orientation] + [1 if s.valid else 0]
                       + ["%g" % s.inputs.get(n, 0.0) for n in names])
    return p


def read_bag(path: str, mapping: ButtonMapping) -> List[ControllerSample]:
    """Samples from a rosbag with /vr/<device>/pose and /vr/<device>/joy (see module doc)."""
    try:
        import rosbag
    except ImportError:
        raise BadInput("reading %s needs the rosbag Python package (ROS)" % path) from None
    buttons = [n for n, s in mapping.inputs.items() if s.kind == "button"]
    axes = [n for n, s in mapping.inputs.items() if s.kind == "axis"]
    latest: Dict[str, Dict[str, float]] = {a: {} for a in ARMS}
    samples: List[ControllerSample] = []
    topics = ["/vr/%s/%s" % (a, k) for a in ARMS for k in ("pose", "joy")]
    try:
        bag = rosbag.Bag(str(path))
    except Exception as exc:  # rosbag raises its own exception types
        raise BadInput("cannot open bag %s: %s" % (path, exc)) from None
    with bag:
        for topic, msg, stamp in bag.read_messages(topics=topics):
            device, kind = topic.split("/")[2:4]
            if kind == "joy":
                values = dict(zip(buttons, [float(b) for b in msg.buttons]))
                values.update(zip(axes, [float(a) for a in msg.axes]))
                latest[device] = values
                continue
            t = msg.header.stamp.to_sec() or stamp.to_sec()
            p, q = msg.pose.position, msg.pose.orientation
            samples.append(ControllerSample(t, device, np.array([p.x, p.y, p.z]),
                                            np.array([q.x, q.y, q.z, q.w]), True,
                                            dict(latest[device])))
    if not samples:
        raise BadInput("bag %s has no /vr/<left|right>/pose messages" % path)
    samples.sort(key=lambda s: s.t)
    return samples


def read_stream(path: str, mapping: ButtonMapping) -> List[ControllerSample]:
    """A stream from a .csv or .bag file."""
    if str(path).endswith(".bag"):
        return read_bag(path, mapping)
    return read_csv(path, mapping)


class ReplayBackend:
    """Plays samples against the caller's clock, ``speed`` times real time, optionally looping.

    Sample times are shifted so that the first sample falls at ``start`` and each loop follows
    the previous one (the samples' clock never goes back).
    """

    def __init__(self, samples: List[ControllerSample], speed: float = 1.0, loop: bool = False):
        if not samples:
            raise BadInput("replay needs at least one sample")
        self.samples = samples
        self.speed = float(speed)
        self.loop = bool(loop)
        self.t_first = samples[0].t
        span = samples[-1].t - samples[0].t
        self.period = span + (span / max(1, len(samples) - 1) if len(samples) > 1 else 0.01)
        self.pulses: List[HapticPulse] = []
        self._start: Optional[float] = None
        self._index = 0
        self._lap = 0

    def start(self, now_s: float) -> None:
        self._start = now_s
        self._index = 0
        self._lap = 0

    def clock(self, now_s: float) -> float:
        """The stream time (s) at the caller's time now_s."""
        if self._start is None:
            raise RuntimeError("ReplayBackend.start() was not called")
        return self.t_first + (now_s - self._start) * self.speed

    @property
    def finished(self) -> bool:
        return not self.loop and self._index >= len(self.samples)

    def poll(self, now_s: float) -> List[ControllerSample]:
        out: List[ControllerSample] = []
        t_now = self.clock(now_s)
        while True:
            if self._index >= len(self.samples):
                if not self.loop:
                    return out
                self._index = 0
                self._lap += 1
            s = self.samples[self._index]
            t = s.t + self._lap * self.period
            if t > t_now:
                return out
            out.append(ControllerSample(t, s.device, s.position, s.orientation, s.valid,
                                        s.inputs))
            self._index += 1

    def vibrate(self, pulse: HapticPulse) -> None:
        self.pulses.append(pulse)

    def close(self) -> None:
        pass
