"""Scripted backend: a synthetic operator for the twin, the tests and the demo.

Two controllers move smoothly around rest points in the VR tracking frame (OpenVR standing
universe: y up, the operator looking along -z) and press buttons on a fixed script. Scenarios
(``ScriptedParams.scenario``; D = duration_s):

* ``sweep``: clutch held from 1 s to 0.45 D, released until 0.5 D (the hands keep moving),
  held again until D - 1 s; the gripper toggles closed at 0.3 D and open at 0.7 D; the left
  controller holds push-to-talk from 0.6 D for 1.5 s.
* ``clutch_cycles``: ratcheting: stroke forward with the clutch held (1 s), come back with it
  released (0.5 s), again and again.
* ``tracking_loss``: ``sweep`` with the right controller invalid for 0.2 s at 0.4 D and its
  pose jumping by 0.3 m for 0.1 s at 0.55 D.
* ``idle``: still controllers, no buttons.

Everything is a pure function of time, so a run is reproducible.
"""

import math
from typing import List, Optional

import numpy as np

from safe_teleop import rotations
from safe_teleop.errors import BadInput
from safe_teleop.vr.buttons import ButtonMapping
from safe_teleop.vr.data import ControllerSample, HapticPulse
from safe_teleop.vr.params import ARMS, ScriptedParams

SCENARIOS = ("sweep", "clutch_cycles", "tracking_loss", "idle")
#: Rest points of the controllers (VR frame, m): shoulder-wide, chest high, in front.
REST_VR = {"left": np.array([-0.2, 1.1, -0.35]), "right": np.array([0.2, 1.1, -0.35])}


def _between(t: float, a: float, b: float) -> bool:
    return a <= t < b


class ScriptedOperator:
    """Controller samples as a function of time for one scenario."""

    def __init__(self, params: ScriptedParams, mapping: ButtonMapping):
        if params.scenario not in SCENARIOS:
            raise BadInput("scripted scenario must be one of %s, got %r"
                           % (SCENARIOS, params.scenario))
        self.params = params
        self.mapping = mapping
        a = mapping.actions
        self.clutch_input, self.gripper_input, self.ptt_input = (
            a["clutch"].input, a["gripper"].input, a["ptt"].input)

    def _motion(self, device: str, t: float):
        p = self.params
        w = 2.0 * math.pi / p.period_s
        sign = -1.0 if device == "left" else 1.0
        if p.scenario == "idle":
            return REST_VR[device].copy(), rotations.IDENTITY.copy()
        if p.scenario == "clutch_cycles":
            phase = t % 1.5
            s = phase / 1.0 if phase < 1.0 else 1.0 - (phase - 1.0) / 0.5
            pos = REST_VR[device] + np.array([0.0, 0.0, -p.amplitude_m * s])
            return pos, rotations.IDENTITY.copy()
        pos = REST_VR[device] + p.amplitude_m * np.array([
            math.sin(w * t), 0.5 * math.sin(2.0 * w * t), sign * 0.3 * (1.0 - math.cos(w * t))])
        q = rotations.from_rotvec([0.0, 0.3 * math.sin(w * t), 0.1 * sign * math.sin(w * t)])
        return pos, q

    def _buttons(self, device: str, t: float) -> dict:
        p = self.params
        d = p.duration_s
        clutch = gripper = ptt = 0.0
        if p.scenario in ("sweep", "tracking_loss"):
            clutch = float(_between(t, 1.0, 0.45 * d) or _between(t, 0.5 * d, d - 1.0))
            gripper = float(_between(t, 0.3 * d, 0.3 * d + 0.2)
                            or _between(t, 0.7 * d, 0.7 * d + 0.2))
            ptt = float(device == "left" and _between(t, 0.6 * d, 0.6 * d + 1.5))
        elif p.scenario == "clutch_cycles":
            clutch = float(t >= 0.5 and (t % 1.5) < 1.0)
        inputs = {name: 0.0 for name in self.mapping.inputs}
        inputs[self.clutch_input] = max(inputs[self.clutch_input], clutch)
        inputs[self.gripper_input] = max(inputs[self.gripper_input], gripper)
        inputs[self.ptt_input] = max(inputs[self.ptt_input], ptt)
        return inputs

    def sample(self, device: str, t: float) -> ControllerSample:
        """The sample of ``device`` at time t (s); the script repeats every duration_s."""
        local = t % self.params.duration_s
        pos, q = self._motion(device, local)
        valid = True
        if self.params.scenario == "tracking_loss" and device == "right":
            d = self.params.duration_s
            if _between(local, 0.4 * d, 0.4 * d + 0.2):
                valid = False
                pos = np.full(3, np.nan)
            elif _between(local, 0.55 * d, 0.55 * d + 0.1):
                pos = pos + np.array([0.3, 0.0, 0.0])
        return ControllerSample(t, device, pos, q, valid, self._buttons(device, local))

    def generate(self, rate_hz: float,
                 duration_s: Optional[float] = None) -> List[ControllerSample]:
        """Both controllers sampled at rate_hz for duration_s (default: one run of the script)."""
        duration = self.params.duration_s if duration_s is None else duration_s
        n = int(round(duration * rate_hz))
        return [self.sample(dev, k / rate_hz) for k in range(n) for dev in ARMS]


class ScriptedBackend:
    """The scripted operator sampled at ``rate_hz`` on the caller's clock."""

    def __init__(self, operator: ScriptedOperator, rate_hz: float = 100.0):
        self.operator = operator
        self.rate_hz = float(rate_hz)
        self.pulses: List[HapticPulse] = []
        self._start: Optional[float] = None
        self._k = 0

    def start(self, now_s: float) -> None:
        self._start = now_s
        self._k = 0

    def clock(self, now_s: float) -> float:
        if self._start is None:
            raise RuntimeError("ScriptedBackend.start() was not called")
        return now_s - self._start

    def poll(self, now_s: float) -> List[ControllerSample]:
        out: List[ControllerSample] = []
        t_now = self.clock(now_s)
        # After a long stall, skip ahead instead of replaying a burst of old samples.
        k_now = int(math.floor(t_now * self.rate_hz))
        self._k = max(self._k, k_now - int(self.rate_hz))
        while self._k <= k_now:
            t = self._k / self.rate_hz
            out.extend(self.operator.sample(dev, t) for dev in ARMS)
            self._k += 1
        return out

    def vibrate(self, pulse: HapticPulse) -> None:
        self.pulses.append(pulse)

    def close(self) -> None:
        pass
