#!/usr/bin/env python3
"""rostest (robot_launch.test): launch/robot.launch prepares the bridge for the robot's own
URDF and becomes the bridge node.

Expected from the launch file's intent: the profile (config/robot.yaml, loaded by the launch
file) is in /safe_teleop/robot; the bridge tracks the profile's end-effector links; its
capsules are those fitted to /robot_description (one per collision element, every link the
URDF has collision geometry for); its pairs are the list given (pairs:=), names all capsules;
the node called safe_teleop_bridge is the C++ bridge (it publishes ControllerStatus and
leaves WAITING_FOR_STATE on the stand-in robot's joint states)."""

import os
import sys
import time
import unittest

import rospy
import rostest
import yaml

from safe_teleop import controller as C
from safe_teleop_msgs.msg import ControllerStatus

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from bridge_robot import EchoRobot, publish_world_base  # noqa: E402

WAITING_FOR_STATE = 2


class RobotLaunchTest(unittest.TestCase):
    def test_robot_launch_prepares_and_runs_the_bridge(self):
        self.tf = publish_world_base("odom")  # kept: the static tf lives with its broadcaster
        ctl = C.make_controller()
        echo = EchoRobot(ctl.joint_names(), C.nominal_q(ctl))
        statuses = []
        rospy.Subscriber("/safe_teleop/controller_status", ControllerStatus, statuses.append)
        deadline = time.monotonic() + 200.0
        while not rospy.is_shutdown() and time.monotonic() < deadline:
            if any(s.state != WAITING_FOR_STATE for s in statuses[-5:]) and len(statuses) > 20:
                break
            rospy.sleep(0.5)
        self.assertTrue(statuses, "no /safe_teleop/controller_status: the bridge never started")
        self.assertNotEqual(statuses[-1].state, WAITING_FOR_STATE, statuses[-1].message)
        self.assertGreater(echo.commands, 0, "the bridge sent no joint command")
        profile = rospy.get_param("/safe_teleop/robot")
        self.assertEqual(profile["end_effector"], "hey5")
        self.assertEqual(rospy.get_param("/safe_teleop/world_frame"), "odom")
        for arm in ("left", "right"):
            self.assertEqual(rospy.get_param("/safe_teleop_bridge/controller/%s_ee_link" % arm),
                             profile["ee_links"][arm])
        caps = rospy.get_param("/safe_teleop_bridge/capsules")
        names = {c["name"] for c in caps}
        links = {c["link"] for c in caps}
        want = {"arm_%s_%d_link" % (arm, i) for arm in ("left", "right") for i in range(1, 7)}
        want |= {"hand_left_safety_box", "hand_right_safety_box", "torso_lift_link",
                 "torso_fixed_column_link", "head_2_link", "base_link"}
        self.assertLessEqual(want, links)
        pairs = rospy.get_param("/safe_teleop_bridge/collision_pairs")
        shipped = yaml.safe_load(open(os.path.join(C.PAIRS_YAML)).read())
        self.assertEqual([list(p) for p in pairs["pairs"]], [list(p) for p in shipped["pairs"]])
        self.assertLessEqual({n for p in pairs["pairs"] for n in p}, names)


if __name__ == "__main__":
    rospy.init_node("test_robot_launch")
    rostest.rosrun("safe_teleop", "robot_launch", RobotLaunchTest, sys.argv)
