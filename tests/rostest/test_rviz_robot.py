#!/usr/bin/env python3
"""rostest: real rviz renders the TIAGo++ model (meshes via file:// URIs) on a live graph."""

import os
import sys
import unittest

import rospy
import rostest
from sensor_msgs.msg import JointState

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from screenshot import count_color, grab  # noqa: E402

from safe_teleop import robot_model  # noqa: E402

BASE_ORANGE = (238, 122, 11)  # the PMB2 base's orange band as rviz shades it
MIN_PIXELS = 150


class RvizRobotTest(unittest.TestCase):
    def test_robot_visible(self):
        names = [j.name for j in
                 robot_model.joint_limits_from_urdf(rospy.get_param("/robot_description"))]
        pub = rospy.Publisher("/joint_states", JointState, queue_size=1)
        out_dir = os.environ.get("SAFE_TELEOP_TEST_RESULTS", "/tmp")
        shot = os.path.join(out_dir, "rviz_robot.png")
        deadline = rospy.Time.now() + rospy.Duration(90.0)
        orange = 0
        while not rospy.is_shutdown() and rospy.Time.now() < deadline:
            for _ in range(20):
                msg = JointState(name=names, position=[0.0] * len(names))
                msg.header.stamp = rospy.Time.now()
                pub.publish(msg)
                rospy.sleep(0.1)
            orange = count_color(grab(shot), BASE_ORANGE, tol=30)
            if orange >= MIN_PIXELS:
                break
        self.assertGreaterEqual(orange, MIN_PIXELS,
                                "robot base not visible in rviz (see %s)" % shot)


if __name__ == "__main__":
    rospy.init_node("test_rviz_robot")
    rostest.rosrun("safe_teleop", "rviz_robot", RvizRobotTest, sys.argv)
