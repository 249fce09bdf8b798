"""OpenVR backend: two HTC Vive controllers through pyopenvr (SteamVR, with or without HMD).

pyopenvr is imported only when the backend is built, and every way it can fail to start (the
package missing, no VR runtime installed, SteamVR not running, no HMD and no null driver) is
raised as ``VrRuntimeUnavailable`` with what to do about it (docs/vr.md).

Poses come from ``getDeviceToAbsoluteTrackingPose`` in the standing universe (the VR tracking
frame: y up, metres); buttons and axes from the legacy ``getControllerState`` (works with
SteamVR's legacy bindings); haptics with ``triggerHapticPulse`` (at most 3999 us, one pulse per
5 ms per controller).
"""

from typing import Dict, List, Optional

import numpy as np

from safe_teleop import rotations
from safe_teleop.vr.buttons import ButtonMapping
from safe_teleop.vr.data import ControllerSample, HapticPulse
from safe_teleop.vr.params import ARMS

DOCS = "see docs/vr.md (SteamVR setup, null driver for monitor-only operation)"


class VrRuntimeUnavailable(RuntimeError):
    """The OpenVR runtime cannot be used here; the message says why and what to do."""


def import_openvr():
    """The pyopenvr module, or VrRuntimeUnavailable when it is not installed."""
    try:
        import openvr
    except ImportError as exc:
        raise VrRuntimeUnavailable(
            "the openvr backend needs pyopenvr (pip install -r requirements/vr.txt): %s" % exc
        ) from None
    except OSError as exc:  # the bundled libopenvr_api failed to load
        raise VrRuntimeUnavailable(
            "pyopenvr could not load libopenvr_api: %s; %s" % (exc, DOCS)) from None
    return openvr


def _read_input(openvr, state, source: str) -> float:
    pressed, touched = int(state.ulButtonPressed), int(state.ulButtonTouched)
    bit = lambda b: float((pressed >> b) & 1)  # noqa: E731
    if source == "trigger":
        return float(state.rAxis[1].x)
    if source == "grip":
        return bit(openvr.k_EButton_Grip)
    if source == "menu":
        return bit(openvr.k_EButton_ApplicationMenu)
    if source == "trackpad":
        return bit(openvr.k_EButton_SteamVR_Touchpad)
    if source == "trackpad_touch":
        return float((touched >> openvr.k_EButton_SteamVR_Touchpad) & 1)
    if source == "trackpad_x":
        return float(state.rAxis[0].x)
    if source == "trackpad_y":
        return float(state.rAxis[0].y)
    if source == "a_button":
        return bit(openvr.k_EButton_A)
    raise ValueError("unknown OpenVR input source %r" % source)


class OpenVrBackend:
    """Reads both controllers each poll; the samples are stamped with the caller's clock."""

    def __init__(self, mapping: ButtonMapping, application: str = "background"):
        openvr = import_openvr()
        self.openvr = openvr
        self.mapping = mapping
        self.pulses: List[HapticPulse] = []
        self._start: Optional[float] = None
        try:
            installed = bool(openvr.isRuntimeInstalled())
        except Exception as exc:  # noqa: BLE001 - any failure of the probe means "not usable"
            raise VrRuntimeUnavailable(
                "cannot probe for an OpenVR runtime: %s; %s" % (exc, DOCS)) from None
        if not installed:
            raise VrRuntimeUnavailable(
                "no OpenVR runtime is installed (install SteamVR, start it once so that "
                "~/.config/openvr/openvrpaths.vrpath exists); %s" % DOCS)
        kind = (openvr.VRApplication_Background if application == "background"
                else openvr.VRApplication_Other)
        try:
            self.system = openvr.init(kind)
        except openvr.OpenVRError as exc:
            raise VrRuntimeUnavailable(
                "OpenVR did not start (%s): is SteamVR running? Without a headset enable the "
                "null driver; %s" % (exc, DOCS)) from None
        self._poses = (openvr.TrackedDevicePose_t * openvr.k_unMaxTrackedDeviceCount)()
        self._roles = {"left": openvr.TrackedControllerRole_LeftHand,
                       "right": openvr.TrackedControllerRole_RightHand}

    def start(self, now_s: float) -> None:
        self._start = now_s

    def clock(self, now_s: float) -> float:
        return now_s

    def _index(self, device: str) -> Optional[int]:
        idx = self.system.getTrackedDeviceIndexForControllerRole(self._roles[device])
        return None if idx == self.openvr.k_unTrackedDeviceIndexInvalid else int(idx)

    def poll(self, now_s: float) -> List[ControllerSample]:
        openvr = self.openvr
        self.system.getDeviceToAbsoluteTrackingPose(openvr.TrackingUniverseStanding, 0.0,
                                                    self._poses)
        out = []
        for device in ARMS:
            idx = self._index(device)
            inputs: Dict[str, float] = {n: 0.0 for n in self.mapping.inputs}
            if idx is None:
                out.append(ControllerSample(now_s, device, np.full(3, np.nan),
                                            rotations.IDENTITY.copy(), False, inputs))
                continue
            pose = self._poses[idx]
            m = np.array([[pose.mDeviceToAbsoluteTracking.m[r][c] for c in range(4)]
                          for r in range(3)])
            valid = bool(pose.bPoseIsValid) and bool(pose.bDeviceIsConnected) and (
                pose.eTrackingResult == openvr.TrackingResult_Running_OK)
            try:
                q = rotations.from_matrix(m[:, :3])
            except ValueError:
                q, valid = rotations.IDENTITY.copy(), False
            ok, state = self.system.getControllerState(idx)
            if ok:
                for name, spec in self.mapping.inputs.items():
                    inputs[name] = _read_input(openvr, state, spec.openvr)
            out.append(ControllerSample(now_s, device, m[:, 3].copy(), q, valid, inputs))
        return out

    def vibrate(self, pulse: HapticPulse) -> None:
        idx = self._index(pulse.arm)
        if idx is not None:
            self.system.triggerHapticPulse(idx, 0, int(min(3999, max(1, pulse.duration_us))))
        self.pulses.append(pulse)

    def close(self) -> None:
        try:
            self.openvr.shutdown()
        except Exception:  # noqa: BLE001 - shutting down a half-started runtime
            pass
