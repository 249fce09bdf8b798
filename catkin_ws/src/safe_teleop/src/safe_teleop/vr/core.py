"""The per-arm VR pipeline and the two-arm core every backend feeds (no rospy).

For each controller sample: tracking check -> One-Euro filter (VR frame) -> buttons (clutch,
gripper toggle, push-to-talk) -> clutch mapping to the world frame -> workspace clamp ->
``data.Reference`` (T_r, feedforward twist, engaged), plus haptic pulses and events.

While an arm is disengaged its reference holds the last engaged pose (before the first
engagement: the end-effector pose when known, else the ``home`` parameter); on engagement the
reference starts from the current end-effector pose passed in (from tf on the robot), or
from the held pose when none is known.
"""

from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple

import numpy as np

from safe_teleop import rotations
from safe_teleop.errors import BadInput
from safe_teleop.vr.buttons import ArmButtons, ButtonMapping
from safe_teleop.vr.clutch import Clutch
from safe_teleop.vr.data import ControllerSample, Event, HapticPulse, Reference
from safe_teleop.vr.filters import OrientationFilter, PositionFilter
from safe_teleop.vr.params import ARMS, VrParams
from safe_teleop.vr.tracking import TrackingMonitor, sample_problem
from safe_teleop.vr.workspace import Box, WorkspaceClamp, haptic_intensity

#: An end-effector pose in the world frame: (position (3,) m, quaternion (4,) x y z w).
Pose = Tuple[np.ndarray, np.ndarray]


@dataclass
class StepOutput:
    """What one sample (or one clock tick) produced for one arm."""

    reference: Reference
    events: List[Event] = field(default_factory=list)
    haptics: List[HapticPulse] = field(default_factory=list)
    gripper_closed: Optional[bool] = None   # the new state when the gripper toggled
    ptt: Optional[bool] = None              # the new push-to-talk state when it changed


def _check_pose(pose: Optional[Pose], what: str) -> Optional[Pose]:
    if pose is None:
        return None
    p = np.asarray(pose[0], dtype=float).reshape(3)
    if not np.all(np.isfinite(p)):
        raise BadInput("%s position %s is not finite" % (what, p.tolist()))
    return p, rotations.normalize(pose[1])


def outgoing_reference(ref: Reference, ee_pose: Optional[Pose]) -> Reference:
    """The reference to publish for ``ref``: while the clutch is released, never the held pose.

    An engaged reference goes out as it is. A disengaged one goes out with the end effector's
    current pose (world, when known) and a zero twist, so it never points back to where the
    arm was last engaged; the bridge holds a released arm where it was released whatever pose
    a disengaged message carries (docs/controller.md, "Hold"), and this keeps every message on
    the wire consistent with that. Without an end-effector pose the held pose is sent (it is
    flagged disengaged).
    """
    if ref.engaged or ee_pose is None:
        return ref
    return Reference(ref.t, ref.arm, np.asarray(ee_pose[0], float).copy(),
                     rotations.normalize(np.asarray(ee_pose[1], float)), np.zeros(3),
                     np.zeros(3), False, False)


class ArmPipeline:
    """Everything about one arm: tracking, filters, buttons, clutch, clamp, haptics."""

    def __init__(self, arm: str, params: VrParams, mapping: ButtonMapping, box: Optional[Box]):
        self.arm = arm
        self.params = params
        self.box = box
        self.tracking = TrackingMonitor(params.tracking)
        self.position_filter = PositionFilter(params.filter.position)
        self.orientation_filter = OrientationFilter(params.filter.orientation)
        self.buttons = ArmButtons(mapping, arm)
        self.clutch = Clutch(params.position_scale, params.q_world_vr)
        self.clamp = WorkspaceClamp(box)
        home = params.home[arm]
        self.hold: Pose = (np.array(home[:3]), rotations.normalize(home[3:]))
        self.ever_engaged = False
        self.ptt_held = False
        self.clamped = False
        self.t = -np.inf
        self.intensity = 0.0
        self.alarm_until = -np.inf
        self.last_pulse_t = -np.inf
        self.filtered: Optional[Pose] = None
        self.reference = self._held_reference(0.0)  # t = 0 until the first sample

    # -- outputs ------------------------------------------------------------------------
    def _held_reference(self, t: float) -> Reference:
        return Reference(t, self.arm, self.hold[0].copy(), self.hold[1].copy(), np.zeros(3),
                         np.zeros(3), False, False)

    def _pulses(self, t: float) -> List[HapticPulse]:
        """Haptic pulses due at t: the loss alarm first, else the workspace warning."""
        if t - self.last_pulse_t < 1.0 / self.params.haptics.rate_hz:
            return []
        if t < self.alarm_until:
            intensity, reason = 1.0, "tracking_loss"
        elif self.intensity > 0.0:
            intensity, reason = self.intensity, "workspace"
        else:
            return []
        self.last_pulse_t = t
        us = max(1, int(round(intensity * self.params.haptics.max_pulse_us)))
        return [HapticPulse(t, self.arm, float(intensity), us, reason)]

    def _disengage(self, t: float, why: str, events: List[Event]) -> None:
        if self.clutch.engaged:
            self.clutch.disengage()
            events.append(Event(t, self.arm, "disengaged", why))
        self.intensity = 0.0
        self.reference = self._held_reference(t)

    def _lose(self, t: float, why: str, events: List[Event]) -> None:
        events.append(Event(t, self.arm, "tracking_lost", why))
        self._disengage(t, "tracking lost: " + why, events)
        self.buttons.clutch.force_release()
        self.alarm_until = t + self.params.haptics.loss_vibrate_s
        self.last_pulse_t = -np.inf

    # -- per sample -----------------------------------------------------------------------
    def update(self, sample: ControllerSample, ee_pose: Optional[Pose] = None) -> StepOutput:
        """Process one sample of this arm's controller; ee_pose: the end effector now (world)."""
        t = float(sample.t)
        if t < self.t:
            raise BadInput("%s samples go back in time (%.6f s after %.6f s)"
                           % (self.arm, t, self.t))
        self.t = t
        ee_pose = _check_pose(ee_pose, "%s end-effector" % self.arm)
        events: List[Event] = []
        out = StepOutput(self.reference)

        change = self.tracking.update(sample)
        if change is not None and change.kind == "tracking_lost":
            self._lose(t, change.message, events)
        elif change is not None:
            events.append(Event(t, self.arm, change.kind, change.message))

        # Filters: restart after anything that broke the stream, so nothing is smoothed across it.
        if sample_problem(sample) is not None:
            self.position_filter.reset()
            self.orientation_filter.reset()
            self.filtered = None
        else:
            if self.tracking.good == 0:  # a jump: this sample starts a new history
                self.position_filter.reset()
                self.orientation_filter.reset()
            self.filtered = (self.position_filter(t, sample.position),
                             self.orientation_filter(t, sample.orientation))

        frame = self.buttons.update(sample.inputs)
        if frame.gripper_toggled:
            out.gripper_closed = frame.gripper_closed
            events.append(Event(t, self.arm, "gripper",
                                "closed" if frame.gripper_closed else "open"))
        self.ptt_held = frame.ptt_held

        if not self.ever_engaged and ee_pose is not None:
            self.hold = ee_pose
        wants = frame.clutch_wants and self.tracking.ok and self.filtered is not None
        if wants and not self.clutch.engaged:
            anchor = ee_pose if ee_pose is not None else self.hold
            self.clutch.engage(anchor[0], anchor[1], self.filtered[0], self.filtered[1])
            self.ever_engaged = True
            source = "end-effector pose" if ee_pose is not None else "held reference"
            events.append(Event(t, self.arm, "engaged", "from the current %s" % source))
            if self.clamp.reset(anchor[0]):
                events.append(Event(t, self.arm, "engaged_outside_workspace",
                                    "end effector at %s is outside the workspace box; the limit "
                                    "follows it inward" % np.round(anchor[0], 3).tolist()))
        elif not wants and self.clutch.engaged:
            why = "clutch released" if not frame.clutch_wants else "tracking not ready"
            self._disengage(t, why, events)

        if self.clutch.engaged:
            p, q = self.clutch.map_pose(*self.filtered)
            p_c, axes = self.clamp(p)
            v, w = self.clutch.map_twist(self.position_filter.velocity,
                                         self.orientation_filter.angular_velocity)
            v = np.where(axes, 0.0, v)
            clamped = bool(np.any(axes))
            if clamped != self.clamped:
                events.append(Event(t, self.arm, "clamped" if clamped else "unclamped",
                                    "reference %s the workspace box" %
                                    ("held at a face of" if clamped else "back inside")))
            self.clamped = clamped
            self.intensity = (haptic_intensity(self.box.distance_inside(p),
                                               self.params.haptics.margin_m)
                              if self.box is not None else 0.0)
            self.hold = (p_c, q)
            self.reference = Reference(t, self.arm, p_c.copy(), q.copy(), v, w, True, clamped)
        else:
            self.clamped = False
            self.intensity = 0.0
            self.reference = self._held_reference(t)
        out.reference = self.reference
        out.events = events
        out.haptics = self._pulses(t)
        return out

    def tick(self, t: float) -> StepOutput:
        """Clock tick at t (s, the samples' clock) with no new sample: timeouts, alarm pulses."""
        events: List[Event] = []
        change = self.tracking.check_timeout(t)
        if change is not None:
            self._lose(t, change.message, events)
            self.ptt_held = False
            self.filtered = None
            self.position_filter.reset()
            self.orientation_filter.reset()
        return StepOutput(self.reference, events, self._pulses(t))


class VrCore:
    """Both arms and the push-to-talk state; feed it samples in time order."""

    def __init__(self, params: VrParams, mapping: ButtonMapping, box: Optional[Box] = None):
        if box is not None and box.frame != params.world_frame:
            raise BadInput("workspace box is in frame %r, references are in %r"
                           % (box.frame, params.world_frame))
        self.params = params
        self.mapping = mapping
        self.box = box
        self.arms: Dict[str, ArmPipeline] = {a: ArmPipeline(a, params, mapping, box) for a in ARMS}
        self.ptt = False

    def _ptt_change(self, out: StepOutput) -> StepOutput:
        ptt = any(a.ptt_held for a in self.arms.values())
        if ptt != self.ptt:
            self.ptt = ptt
            out.ptt = ptt
            out.events.append(Event(out.reference.t, "", "ptt", "pressed" if ptt else "released"))
        return out

    def update(self, sample: ControllerSample, ee_pose: Optional[Pose] = None) -> StepOutput:
        """One sample of one controller (device "left" or "right")."""
        if sample.device not in self.arms:
            raise BadInput("unknown device %r (left or right)" % sample.device)
        return self._ptt_change(self.arms[sample.device].update(sample, ee_pose))

    def tick(self, t: float) -> Dict[str, StepOutput]:
        """Timeouts and alarm pulses of both arms at time t (s)."""
        return {arm: self._ptt_change(pipe.tick(t)) for arm, pipe in self.arms.items()}

    def references(self) -> Dict[str, Reference]:
        return {arm: pipe.reference for arm, pipe in self.arms.items()}

    def gripper_closed(self, arm: str) -> bool:
        return self.arms[arm].buttons.gripper_closed
