#!/usr/bin/env python3
"""rostest: sim_node publishes the robot's topics at rate and obeys the robot's command topics."""

import json
import math
import sys
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
import yaml
from geometry_msgs.msg import Twist
from sensor_msgs.msg import CameraInfo, Image, JointState, PointCloud2
from std_msgs.msg import String
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint


class Recorder:
    """Keeps the last message and the arrival times of a topic."""

    def __init__(self, topic, msg_type):
        self.times = []
        self.last = None
        self.lock = threading.Lock()
        rospy.Subscriber(topic, msg_type, self._cb, queue_size=20)

    def _cb(self, msg):
        with self.lock:
            self.times.append(time.monotonic())
            self.last = msg

    def rate_hz(self, window_s):
        with self.lock:
            recent = [t for t in self.times if t > time.monotonic() - window_s]
        return (len(recent) - 1) / (recent[-1] - recent[0]) if len(recent) > 2 else 0.0


def wait_for(predicate, timeout_s=30.0):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline and not rospy.is_shutdown():
        if predicate():
            return True
        time.sleep(0.05)
    return False


def joint(msg, name):
    return msg.position[list(msg.name).index(name)]


class SimNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.joints = Recorder("/joint_states", JointState)
        cls.rgb = Recorder("/xtion/rgb/image_raw", Image)
        cls.info = Recorder("/xtion/rgb/camera_info", CameraInfo)
        cls.points = Recorder("/xtion/depth_registered/points", PointCloud2)
        cls.seg = Recorder("/sim/segmentation", Image)
        cls.objects = Recorder("/sim/objects", String)
        cls.contacts = Recorder("/sim/contacts", String)
        assert wait_for(lambda: cls.points.last is not None and cls.joints.last is not None,
                        90.0), "sim_node published nothing"

    def test_1_rates(self):
        # camera topics: the mean rate over 8 s (a loaded machine delays single frames; the
        # bar stays 5 Hz)
        time.sleep(9.0)
        self.assertGreaterEqual(self.joints.rate_hz(3.0), 20.0)
        for rec in (self.rgb, self.info, self.points, self.seg):
            self.assertGreaterEqual(rec.rate_hz(8.0), 5.0)
        self.assertGreaterEqual(self.contacts.rate_hz(3.0), 5.0)

    def test_2_cloud_is_organized_and_registered(self):
        cloud, image, info = self.points.last, self.rgb.last, self.info.last
        self.assertEqual(cloud.header.frame_id, "xtion_rgb_optical_frame")
        self.assertEqual(image.header.frame_id, "xtion_rgb_optical_frame")
        self.assertEqual((cloud.height, cloud.width), (image.height, image.width))
        self.assertGreater(cloud.height, 1)
        self.assertEqual([f.name for f in cloud.fields], ["x", "y", "z", "rgb"])
        data = np.frombuffer(cloud.data, dtype=[("x", "<f4"), ("y", "<f4"), ("z", "<f4"),
                                                ("rgb", "<u4")]).reshape(cloud.height,
                                                                         cloud.width)
        valid = np.isfinite(data["z"])
        self.assertGreater(valid.mean(), 0.3)
        K = np.array(info.K).reshape(3, 3)
        v, u = np.nonzero(valid)
        x, y, z = data["x"][valid], data["y"][valid], data["z"][valid]
        np.testing.assert_allclose(K[0, 0] * x / z + K[0, 2], u, atol=0.01)
        np.testing.assert_allclose(K[1, 1] * y / z + K[1, 2], v, atol=0.01)
        seg = np.frombuffer(self.seg.last.data, dtype=np.int32).reshape(cloud.height,
                                                                        cloud.width)
        self.assertEqual(self.seg.last.encoding, "32SC1")
        table = json.loads(self.objects.last.data)
        names = {e["id"]: e["name"] for e in table}
        self.assertIn("table", names.values())
        # Every object the scene file declares is in the twin's object table (names from the
        # scene, not from the twin).
        with open(rospy.get_param("~scene")) as f:
            declared = {o["name"] for o in yaml.safe_load(f)["objects"]}
        self.assertEqual(declared - set(names.values()), set())
        seen = {names[i] for i in np.unique(seg) if i in names}
        self.assertIn("table", seen)
        self.assertGreaterEqual(len(seen - {"table", "robot"}), 2)

    def test_3_trajectory_moves_the_arm(self):
        start = joint(self.joints.last, "arm_right_1_joint")
        target = start + 0.3
        pub = rospy.Publisher("/arm_right_controller/command", JointTrajectory, queue_size=1)
        names = ["arm_right_%d_joint" % i for i in range(1, 8)]
        current = [joint(self.joints.last, n) for n in names]
        msg = JointTrajectory(joint_names=names, points=[JointTrajectoryPoint(
            positions=[target] + current[1:], time_from_start=rospy.Duration(0.1))])

        def reached():
            pub.publish(msg)
            return abs(joint(self.joints.last, "arm_right_1_joint") - target) < 1e-3

        self.assertTrue(wait_for(reached, 20.0), "arm_right_1_joint did not reach the target")
        # a NaN trajectory is dropped and the arm stays put
        bad = JointTrajectory(joint_names=names, points=[JointTrajectoryPoint(
            positions=[float("nan")] * 7)])
        for _ in range(5):
            pub.publish(bad)
            time.sleep(0.05)
        time.sleep(0.3)
        self.assertAlmostEqual(joint(self.joints.last, "arm_right_1_joint"), target, places=3)

    def test_4_joint_command_and_base_twist(self):
        pub = rospy.Publisher("/safe_teleop/joint_command", JointState, queue_size=1)
        goal = joint(self.joints.last, "torso_lift_joint") - 0.05

        def reached():
            pub.publish(JointState(name=["torso_lift_joint"], position=[goal]))
            return abs(joint(self.joints.last, "torso_lift_joint") - goal) < 1e-3

        self.assertTrue(wait_for(reached, 20.0), "torso did not follow /safe_teleop/joint_command")
        buf = tf2_ros.Buffer()
        tf2_ros.TransformListener(buf)
        self.assertTrue(wait_for(lambda: buf.can_transform("world", "arm_right_tool_link",
                                                           rospy.Time(0)), 20.0))
        x0 = buf.lookup_transform("world", "base_footprint", rospy.Time(0)).transform.translation.x
        twist = rospy.Publisher("/mobile_base_controller/cmd_vel", Twist, queue_size=1)
        cmd = Twist()
        cmd.linear.x = -0.2

        def moved():
            twist.publish(cmd)
            t = buf.lookup_transform("world", "base_footprint", rospy.Time(0))
            return t.transform.translation.x < x0 - 0.05

        self.assertTrue(wait_for(moved, 20.0), "the base did not move")
        time.sleep(1.0)  # the twist times out: the base stops
        a = buf.lookup_transform("world", "base_footprint", rospy.Time(0)).transform.translation.x
        time.sleep(0.5)
        b = buf.lookup_transform("world", "base_footprint", rospy.Time(0)).transform.translation.x
        self.assertTrue(math.isclose(a, b, abs_tol=1e-6))


if __name__ == "__main__":
    rospy.init_node("test_sim")
    rostest.rosrun("safe_teleop", "sim", SimNodeTest, sys.argv)
