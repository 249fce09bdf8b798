"""vr_node: the operator's VR controllers -> Cartesian references for both arms.

Publishes ``/safe_teleop/{left,right}/reference`` (safe_teleop_msgs/CartesianReference,
header.frame_id = ~world_frame) at ~rate_hz from a fixed-rate loop, ``/safe_teleop/{left,right}/
gripper`` and ``/safe_teleop/ptt`` (std_msgs/Bool, latched, on change) and
``/safe_teleop/vr/events`` (std_msgs/String, one JSON event each). Reads the end-effector poses
for re-engagement from tf (~world_frame -> ~tool_frames/<arm>). The backend (~backend: openvr |
replay | scripted) and everything else come from the private parameters, the keys of
config/vr.yaml. All work happens in the loop; there are no subscriber callbacks.
"""

import json
import sys
from typing import Dict, Optional

import numpy as np
import rospy
import tf2_ros
from std_msgs.msg import Bool, String

from safe_teleop.errors import BadInput
from safe_teleop.frames import world_frame
from safe_teleop.vr.backends import make_backend
from safe_teleop.vr.backends.openvr_backend import VrRuntimeUnavailable
from safe_teleop.vr.buttons import load_mapping
from safe_teleop.vr.core import Pose, StepOutput, VrCore, outgoing_reference
from safe_teleop.vr.data import Reference
from safe_teleop.vr.params import ARMS, VrParams
from safe_teleop.vr.ros_codec import cartesian_reference
from safe_teleop.vr.workspace import load_box
from safe_teleop_msgs.msg import CartesianReference


def read_params(exclude=()) -> VrParams:
    """VrParams from the node's private parameters (keys of config/vr.yaml)."""
    raw = rospy.get_param("~", {}) or {}
    raw = {k: v for k, v in raw.items() if k not in exclude}
    # ~world_frame, else the shared /safe_teleop/world_frame, else world (safe_teleop.frames).
    raw["world_frame"] = world_frame(rospy.get_param)
    return VrParams.from_dict(raw)


class ToolPoses:
    """End-effector poses from tf: world_frame -> tool frame, latest available."""

    def __init__(self, params: VrParams):
        self.world = params.world_frame
        self.frames = dict(params.tool_frames)
        self.buffer = tf2_ros.Buffer(rospy.Duration(5.0))
        self.listener = tf2_ros.TransformListener(self.buffer)

    def get(self, arm: str) -> Optional[Pose]:
        try:
            tf = self.buffer.lookup_transform(self.world, self.frames[arm], rospy.Time(0))
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException,
                tf2_ros.ExtrapolationException):
            return None
        t, r = tf.transform.translation, tf.transform.rotation
        return np.array([t.x, t.y, t.z]), np.array([r.x, r.y, r.z, r.w])

    def wait(self, timeout_s: float) -> bool:
        """Wait up to timeout_s for both tool frames; True when both are there."""
        deadline = rospy.get_time() + timeout_s
        while not rospy.is_shutdown():
            if all(self.get(a) is not None for a in ARMS):
                return True
            if rospy.get_time() >= deadline:
                return False
            rospy.sleep(0.05)
        return False


def reference_msg(ref: Reference, frame: str, stamp) -> CartesianReference:
    """The core's Reference of one arm as a CartesianReference in ``frame``."""
    return cartesian_reference(ref.arm, ref.position, ref.orientation, ref.engaged, frame,
                               stamp, linear=ref.linear, angular=ref.angular)


class VrNode:
    """Publishers, the backend and the core; ``spin`` is the fixed-rate loop."""

    def __init__(self, params: VrParams):
        self.params = params
        self.mapping = load_mapping(params.mapping or None)
        box = load_box(params.workspace) if params.workspace else None
        self.core = VrCore(params, self.mapping, box)
        self.backend = make_backend(params, self.mapping)
        self.tools = ToolPoses(params)
        self.ref_pub = {a: rospy.Publisher("/safe_teleop/%s/reference" % a, CartesianReference,
                                           queue_size=10) for a in ARMS}
        self.grip_pub = {a: rospy.Publisher("/safe_teleop/%s/gripper" % a, Bool, queue_size=10,
                                            latch=True) for a in ARMS}
        self.ptt_pub = rospy.Publisher("/safe_teleop/ptt", Bool, queue_size=10, latch=True)
        self.event_pub = rospy.Publisher("/safe_teleop/vr/events", String, queue_size=100)
        self.errors = 0

    def handle(self, out: StepOutput, arm: str) -> None:
        for e in out.events:
            text = "vr %s %s: %s" % (e.arm or "both", e.kind, e.message)
            if e.kind in ("tracking_lost", "engaged_outside_workspace"):
                rospy.logwarn(text)
            else:
                rospy.loginfo(text)
            self.event_pub.publish(String(data=json.dumps(e.as_dict())))
        for pulse in out.haptics:
            try:
                self.backend.vibrate(pulse)
            except Exception as exc:  # noqa: BLE001 - haptics must never stop the references
                rospy.logwarn_throttle(5.0, "vr haptic pulse failed: %s" % exc)
        if out.gripper_closed is not None:
            self.grip_pub[arm].publish(Bool(data=out.gripper_closed))
        if out.ptt is not None:
            self.ptt_pub.publish(Bool(data=out.ptt))

    def step(self, now: float) -> None:
        """One loop iteration: feed the due samples, check timeouts, publish both references."""
        ee: Dict[str, Optional[Pose]] = {a: self.tools.get(a) for a in ARMS}
        for sample in self.backend.poll(now):
            try:
                self.handle(self.core.update(sample, ee.get(sample.device)), sample.device)
            except BadInput as exc:
                self.errors += 1
                rospy.logwarn_throttle(2.0, "vr: dropped a %s sample: %s" % (sample.device, exc))
        for arm, out in self.core.tick(self.backend.clock(now)).items():
            self.handle(out, arm)
        stamp = rospy.Time.now()
        for arm, ref in self.core.references().items():
            # released clutch: the current end-effector pose, never the last engaged one
            out = outgoing_reference(ref, self.tools.get(arm))
            self.ref_pub[arm].publish(reference_msg(out, self.params.world_frame, stamp))

    def spin(self) -> None:
        if self.params.wait_for_tf_s > 0 and not self.tools.wait(self.params.wait_for_tf_s):
            rospy.logwarn("vr_node: no tf %s -> %s after %.1f s; engagements start from the held "
                          "reference until it comes" % (self.params.world_frame,
                                                        list(self.params.tool_frames.values()),
                                                        self.params.wait_for_tf_s))
        for a in ARMS:
            self.grip_pub[a].publish(Bool(data=False))
        self.ptt_pub.publish(Bool(data=False))
        self.backend.start(rospy.get_time())
        rospy.loginfo("vr_node: backend %s, %.0f Hz, frame %s" % (
            self.params.backend, self.params.rate_hz, self.params.world_frame))
        rate = rospy.Rate(self.params.rate_hz)
        finished_logged = False
        while not rospy.is_shutdown():
            try:
                self.step(rospy.get_time())
            except Exception as exc:  # noqa: BLE001 - rule 5: log, keep the last valid state
                self.errors += 1
                rospy.logerr_throttle(2.0, "vr_node loop error (kept the last references): %r"
                                      % exc)
            if getattr(self.backend, "finished", False) and not finished_logged:
                rospy.loginfo("vr_node: the replay stream has ended; holding the references")
                finished_logged = True
            try:
                rate.sleep()
            except rospy.ROSInterruptException:
                break
        self.backend.close()


def main() -> None:
    rospy.init_node("vr_node")
    try:
        node = VrNode(read_params())
    except (BadInput, VrRuntimeUnavailable) as exc:
        rospy.logfatal("vr_node cannot start: %s" % exc)
        sys.exit(1)
    node.spin()


if __name__ == "__main__":
    main()
