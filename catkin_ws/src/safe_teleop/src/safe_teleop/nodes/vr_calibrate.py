"""vr_calibrate: sweep the controllers, get the workspace box (YAML) for vr_node.

    rosrun safe_teleop vr_calibrate _duration_s:=30 _out:=$HOME/.ros/safe_teleop_workspace.yaml

Runs the same backend and core as vr_node (without a box): hold the clutch and sweep both
controllers over the region the hands should reach; every engaged reference position (world
frame) is kept, and at the end (after ~duration_s, at the end of a replayed stream, or on
Ctrl-C) the convex hull of those positions is fitted with an axis-aligned box, grown by
~padding_m, and written to ~out. Nothing is published: the robot does not move.
Private parameters: the keys of config/vr.yaml, plus duration_s (s), out (path), padding_m (m).
"""

import os
import sys

import rospy

from safe_teleop.errors import BadInput
from safe_teleop.nodes.vr_node import ToolPoses, read_params
from safe_teleop.vr.backends import make_backend
from safe_teleop.vr.backends.openvr_backend import VrRuntimeUnavailable
from safe_teleop.vr.buttons import load_mapping
from safe_teleop.vr.calibration import Calibrator
from safe_teleop.vr.core import VrCore
from safe_teleop.vr.params import ARMS
from safe_teleop.vr.workspace import save_box

OWN = ("duration_s", "out", "padding_m")


def main() -> None:
    rospy.init_node("vr_calibrate")
    duration_s = float(rospy.get_param("~duration_s", 30.0))
    out = os.path.expanduser(str(rospy.get_param(
        "~out", os.path.join("~", ".ros", "safe_teleop_workspace.yaml"))))
    padding_m = float(rospy.get_param("~padding_m", 0.0))
    try:
        params = read_params(exclude=OWN)
        params.workspace = ""
        mapping = load_mapping(params.mapping or None)
        core = VrCore(params, mapping, None)
        backend = make_backend(params, mapping)
    except (BadInput, VrRuntimeUnavailable) as exc:
        rospy.logfatal("vr_calibrate cannot start: %s" % exc)
        sys.exit(1)
    tools = ToolPoses(params)
    if params.wait_for_tf_s > 0:
        tools.wait(params.wait_for_tf_s)
    cal = Calibrator(params.world_frame, padding_m)
    backend.start(rospy.get_time())
    t_end = rospy.get_time() + duration_s
    rospy.loginfo("vr_calibrate: hold the clutch and sweep both controllers for %.0f s"
                  % duration_s)
    rate = rospy.Rate(params.rate_hz)
    next_log = rospy.get_time() + 1.0
    while not rospy.is_shutdown() and rospy.get_time() < t_end:
        now = rospy.get_time()
        ee = {a: tools.get(a) for a in ARMS}
        for sample in backend.poll(now):
            try:
                r = core.update(sample, ee.get(sample.device)).reference
            except BadInput as exc:
                rospy.logwarn_throttle(2.0, "vr_calibrate: dropped a sample: %s" % exc)
                continue
            cal.add(r)
        for arm_out in core.tick(backend.clock(now)).values():
            for pulse in arm_out.haptics:
                backend.vibrate(pulse)
        if now >= next_log:
            rospy.loginfo("vr_calibrate: %d positions, %.0f s left" % (cal.count, t_end - now))
            next_log = now + 1.0
        if getattr(backend, "finished", False):
            break
        try:
            rate.sleep()
        except rospy.ROSInterruptException:
            break
    backend.close()
    try:
        box = cal.fit()
    except BadInput as exc:
        rospy.logfatal("vr_calibrate: no workspace: %s" % exc)
        sys.exit(2)
    save_box(box, out)
    rospy.loginfo("vr_calibrate: wrote %s: min %s max %s (m, %s), %d positions, hull %.4f m^3"
                  % (out, [round(float(v), 3) for v in box.lo],
                     [round(float(v), 3) for v in box.hi],
                     box.frame, box.samples, box.hull_volume_m3))


if __name__ == "__main__":
    main()
