#!/usr/bin/env python3
"""rostest: robot_state_publisher turns our /joint_states into the /tf pinocchio computes."""

import sys
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from sensor_msgs.msg import JointState

from safe_teleop import robot_model

FRAMES = ("arm_left_tool_link", "arm_right_tool_link", "xtion_rgb_optical_frame")


def pinocchio_pose(q_by_name, frame):
    import pinocchio

    model = pinocchio.buildModelFromUrdf(str(robot_model.urdf_path()))
    data = model.createData()
    q = pinocchio.neutral(model)
    for name, value in q_by_name.items():
        j = model.joints[model.getJointId(name)]
        q[j.idx_q] = value
    pinocchio.framesForwardKinematics(model, data, q)
    base = data.oMf[model.getFrameId("base_footprint")]
    return base.actInv(data.oMf[model.getFrameId(frame)])


class DescriptionTest(unittest.TestCase):
    def test_robot_description_param(self):
        urdf = rospy.get_param("/robot_description")
        limits = robot_model.joint_limits_from_urdf(urdf)
        self.assertEqual(len([j for j in limits if j.name.startswith("arm_")]), 14)
        self.assertNotIn("package://example-robot-data", urdf)
        self.assertIn("file://", urdf)

    def test_tf_matches_pinocchio(self):
        limits = robot_model.joint_limits_from_urdf(rospy.get_param("/robot_description"))
        q = {j.name: 0.0 for j in limits}
        q.update({"torso_lift_joint": 0.15, "arm_left_1_joint": 0.5, "arm_left_4_joint": 1.2,
                  "arm_right_2_joint": -0.3, "arm_right_6_joint": 0.7, "head_2_joint": -0.4})
        pub = rospy.Publisher("/joint_states", JointState, queue_size=1)
        buf = tf2_ros.Buffer()
        tf2_ros.TransformListener(buf)
        deadline = rospy.Time.now() + rospy.Duration(60.0)
        found = {}
        while not rospy.is_shutdown() and rospy.Time.now() < deadline and len(found) < len(FRAMES):
            msg = JointState(name=list(q), position=list(q.values()))
            msg.header.stamp = rospy.Time.now()
            pub.publish(msg)
            rospy.sleep(0.1)
            for frame in FRAMES:
                try:
                    t = buf.lookup_transform("base_footprint", frame, rospy.Time(0))
                except tf2_ros.TransformException:
                    continue
                found[frame] = t.transform.translation
        self.assertEqual(sorted(found), sorted(FRAMES), "no /tf from robot_state_publisher")
        for frame, trans in found.items():
            expected = pinocchio_pose(q, frame).translation
            np.testing.assert_allclose([trans.x, trans.y, trans.z], expected, atol=1e-5,
                                       err_msg=frame)


if __name__ == "__main__":
    rospy.init_node("test_description")
    rostest.rosrun("safe_teleop", "description", DescriptionTest, sys.argv)
