#!/usr/bin/env python3
"""rostest (robot_launch.test, robot_launch_variant.test): launch/robot.launch prepares the
bridge for the robot's own URDF and becomes the bridge node.

Expected from the launch file's intent: the profile the .test names (``~end_effector``) is in
/safe_teleop/robot; the bridge tracks the profile's end-effector links; its capsules are those
fitted to /robot_description (the arms, torso, head, base and both hands, named by that URDF's
links: ``hand_`` or ``gripper_``); its pairs (``~pairs``) are the shipped list given with
pairs:= or, when none is given, a list generated from those capsules (every name a capsule of
this URDF, none of the other end effector's); the node called safe_teleop_bridge is the C++
bridge (it publishes ControllerStatus and leaves WAITING_FOR_STATE on the stand-in robot's
joint states)."""

import os
import sys
import time
import unittest

import rospy
import rostest
import yaml

from safe_teleop import controller as C
from safe_teleop import robot_model
from safe_teleop_msgs.msg import ControllerStatus

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from bridge_robot import EchoRobot, publish_world_base  # noqa: E402

WAITING_FOR_STATE = 2


class RobotLaunchTest(unittest.TestCase):
    def test_robot_launch_prepares_and_runs_the_bridge(self):
        self.tf = publish_world_base("odom")  # kept: the static tf lives with its broadcaster
        # the stand-in robot's joints: the shipped URDF's, which the variant shares (the
        # variant renames links only; the master's description would not fit the shipped capsules)
        ctl = C.make_controller(urdf_xml=robot_model.urdf_text(uri_style="package",
                                                               source="wheel"))
        echo = EchoRobot(ctl.joint_names(), C.nominal_q(ctl))
        statuses = []
        rospy.Subscriber("/safe_teleop/controller_status", ControllerStatus, statuses.append)
        end_effector = rospy.get_param("~end_effector")
        hand = {"hey5": "hand_", "pal-gripper": "gripper_"}[end_effector]
        other = {"hey5": "gripper_", "pal-gripper": "hand_"}[end_effector]
        deadline = time.monotonic() + 380.0  # the variant's pairs are generated first
        while not rospy.is_shutdown() and time.monotonic() < deadline:
            if any(s.state != WAITING_FOR_STATE for s in statuses[-5:]) and len(statuses) > 20:
                break
            rospy.sleep(0.5)
        self.assertTrue(statuses, "no /safe_teleop/controller_status: the bridge never started")
        self.assertNotEqual(statuses[-1].state, WAITING_FOR_STATE, statuses[-1].message)
        self.assertGreater(echo.commands, 0, "the bridge sent no joint command")
        profile = rospy.get_param("/safe_teleop/robot")
        self.assertEqual(profile["end_effector"], end_effector)
        self.assertEqual(rospy.get_param("/safe_teleop/world_frame"), "odom")
        for arm in ("left", "right"):
            self.assertEqual(rospy.get_param("/safe_teleop_bridge/controller/%s_ee_link" % arm),
                             profile["ee_links"][arm])
        caps = rospy.get_param("/safe_teleop_bridge/capsules")
        names = {c["name"] for c in caps}
        links = {c["link"] for c in caps}
        want = {"arm_%s_%d_link" % (arm, i) for arm in ("left", "right") for i in range(1, 7)}
        want |= {hand + "left_safety_box", hand + "right_safety_box", "torso_lift_link",
                 "torso_fixed_column_link", "head_2_link", "base_link"}
        self.assertLessEqual(want, links)
        self.assertFalse([n for n in names if n.startswith(other)])
        pairs = rospy.get_param("/safe_teleop_bridge/collision_pairs")
        in_pairs = {n for p in pairs["pairs"] for n in p}
        self.assertLessEqual(in_pairs, names)
        if rospy.get_param("~pairs") == "shipped":
            shipped = yaml.safe_load(open(os.path.join(C.PAIRS_YAML)).read())
            self.assertEqual([list(p) for p in pairs["pairs"]],
                             [list(p) for p in shipped["pairs"]])
        else:
            self.assertGreater(len(pairs["pairs"]), 100)
            self.assertIn(hand + "left_safety_box", in_pairs)
            self.assertIn(hand + "right_safety_box", in_pairs)


if __name__ == "__main__":
    rospy.init_node("test_robot_launch")
    rostest.rosrun("safe_teleop", "robot_launch", RobotLaunchTest, sys.argv)
