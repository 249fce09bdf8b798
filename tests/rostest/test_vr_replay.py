#!/usr/bin/env python3
"""rostest: vr_node (replay backend) publishes what the VR core makes of the CSV stream.

The test publishes static tf world -> hand_{left,right}_grasping_frame (the "robot"), which vr_node
waits for before it starts the replay; then it records every reference, gripper and PTT message.
"""

import sys
import threading
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import TransformStamped
from std_msgs.msg import Bool

from safe_teleop import rotations
from safe_teleop.vr.backends.replay_backend import read_csv
from safe_teleop.vr.buttons import load_mapping
from safe_teleop.vr.core import VrCore
from safe_teleop.vr.offline import run_stream
from safe_teleop.vr.params import VrParams
from safe_teleop_msgs.msg import CartesianReference

TOOL = {"left": (np.array([0.6, 0.3, 0.9]), np.array([0.0, 0.0, 0.0, 1.0])),
        "right": (np.array([0.6, -0.3, 0.9]), rotations.from_rotvec([0.0, 0.0, 0.3]))}
RECORD_S = 9.5  # the stream lasts 8 s


class Recorder:
    def __init__(self):
        self.lock = threading.Lock()
        self.refs = {"left": [], "right": []}
        self.gripper = {"left": [], "right": []}
        self.ptt = []
        for arm in ("left", "right"):
            rospy.Subscriber("/safe_teleop/%s/reference" % arm, CartesianReference,
                             self._ref, callback_args=arm, queue_size=1000)
            rospy.Subscriber("/safe_teleop/%s/gripper" % arm, Bool,
                             lambda m, a=arm: self.gripper[a].append(m.data), queue_size=100)
        rospy.Subscriber("/safe_teleop/ptt", Bool, lambda m: self.ptt.append(m.data),
                         queue_size=100)

    def _ref(self, msg, arm):
        with self.lock:
            self.refs[arm].append(msg)


def publish_tools():
    br = tf2_ros.StaticTransformBroadcaster()
    msgs = []
    for arm, (p, q) in TOOL.items():
        t = TransformStamped()
        t.header.stamp = rospy.Time.now()
        t.header.frame_id = "world"
        t.child_frame_id = "hand_%s_grasping_frame" % arm
        t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = p
        (t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z,
         t.transform.rotation.w) = q
        msgs.append(t)
    br.sendTransform(msgs)
    return br


def pos(msg):
    return np.array([msg.pose.position.x, msg.pose.position.y, msg.pose.position.z])


class VrReplayTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.rec = Recorder()
        rospy.sleep(0.5)
        cls.br = publish_tools()
        rospy.sleep(RECORD_S)
        params = VrParams.from_dict(rospy.get_param("/vr_node"))
        mapping = load_mapping(params.mapping or None)
        samples = read_csv(params.replay.file, mapping)
        cls.expected = run_stream(VrCore(params, mapping, None), samples, TOOL)

    def test_rate_frame_and_arm(self):
        for arm in ("left", "right"):
            msgs = self.rec.refs[arm]
            self.assertGreater(len(msgs), 500, arm)
            span = (msgs[-1].header.stamp - msgs[0].header.stamp).to_sec()
            rate = (len(msgs) - 1) / span
            print("%s references: %d messages at %.1f Hz" % (arm, len(msgs), rate))
            self.assertGreaterEqual(rate, 90.0, "%s references at %.1f Hz" % (arm, rate))
            self.assertTrue(all(m.header.frame_id == "world" for m in msgs))
            self.assertTrue(all(m.arm == arm for m in msgs))

    def test_clutch_engages_from_tf_pose_and_releases(self):
        for arm in ("left", "right"):
            msgs = self.rec.refs[arm]
            flags = [m.engaged for m in msgs]
            self.assertFalse(flags[0], "%s engaged before the clutch press" % arm)
            # engaged segments: starts of runs of True
            starts = [i for i in range(1, len(flags)) if flags[i] and not flags[i - 1]]
            ends = [i for i in range(1, len(flags)) if not flags[i] and flags[i - 1]]
            self.assertEqual(len(starts), 2,
                             "%s: expected two engagements, got %d" % (arm, len(starts)))
            self.assertGreaterEqual(len(ends), 2)
            p_tool, q_tool = TOOL[arm]
            for i in starts:
                jump = np.linalg.norm(pos(msgs[i]) - p_tool)
                self.assertLess(jump, 1e-3,
                                "%s re-engaged %.4f m from the end effector" % (arm, jump))
                o = msgs[i].pose.orientation
                self.assertLess(rotations.angle_between([o.x, o.y, o.z, o.w], q_tool), 1e-3)
            # while disengaged the reference holds still
            held = [pos(m) for m in msgs[ends[0]:starts[1]]]
            self.assertLess(np.ptp(np.array(held), axis=0).max(), 1e-9)
            # it moves while engaged
            moving = np.array([pos(m) for m in msgs[starts[0]:ends[0]]])
            self.assertGreater(np.ptp(moving, axis=0).max(), 0.02)

    def test_poses_follow_the_csv(self):
        for arm in ("left", "right"):
            exp = np.array([r["pose"][:3] for r in self.expected["references"][arm]
                            if r["engaged"]])
            got = [pos(m) for m in self.rec.refs[arm] if m.engaged]
            self.assertGreater(len(got), 300)
            worst = max(float(np.min(np.linalg.norm(exp - g, axis=1))) for g in got)
            self.assertLess(worst, 1e-6,
                            "%s: a published pose is %.2e m from the core's" % (arm, worst))

    def test_gripper_toggles_and_ptt(self):
        expected = {arm: [g["closed"] for g in self.expected["gripper"] if g["arm"] == arm]
                    for arm in ("left", "right")}
        for arm in ("left", "right"):
            self.assertEqual(expected[arm], [True, False])
            self.assertEqual(self.rec.gripper[arm], [False, True, False], arm)
        self.assertEqual(self.rec.ptt, [False, True, False])


if __name__ == "__main__":
    rospy.init_node("test_vr_replay")
    rostest.rosrun("safe_teleop", "vr_replay", VrReplayTest, sys.argv)
