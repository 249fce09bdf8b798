#!/usr/bin/env python3
"""rostest: an obstacle arriving around a link no longer stops the bridge (issue 3 follow-up).

The configuration and the table box are those of the live failure (see
tests/core/test_controller_infeasible.py): at 500 Hz the damping row asked 11 m/s of
separation and the node commanded zero velocity forever. Now the demanded separation is capped
(max_separation_velocity_mps) and the node keeps RUNNING while the hand leaves the box.
"""

import os
import sys
import time
import unittest

import numpy as np
import rospy
import rostest
from geometry_msgs.msg import Point
from moveit_msgs.msg import CollisionObject
from shape_msgs.msg import Mesh, MeshTriangle

from safe_teleop import controller as C
from safe_teleop_msgs.msg import CartesianReference, ControllerStatus

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "core"))
from test_controller_infeasible import Q_LIVE_FAIL, TABLE_HI, TABLE_LO, box_mesh  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from bridge_robot import EchoRobot, publish_world_base  # noqa: E402
from bridge_robot import pose_msg as _pose  # noqa: E402


class BridgeRecoveryTest(unittest.TestCase):
    def setUp(self):
        rospy.init_node("test_bridge_recovery")
        self.tf_broadcaster = publish_world_base()
        self.ctl = C.make_controller()
        self.names = self.ctl.joint_names()
        self.q = np.array(Q_LIVE_FAIL)
        self.statuses = []
        rospy.Subscriber("/safe_teleop/controller_status", ControllerStatus,
                         lambda m: self.statuses.append(m))
        self.obj_pub = rospy.Publisher("/collision_object", CollisionObject, queue_size=10,
                                       latch=True)
        self.ref_pub = {arm: rospy.Publisher("/safe_teleop/%s/reference" % arm,
                                             CartesianReference, queue_size=10)
                        for arm in ("left", "right")}
        # The robot: /joint_states at 100 Hz follow /safe_teleop/joint_command (closed loop).
        self.echo = EchoRobot(self.names, self.q)

    def _wait(self, predicate, timeout, what):
        deadline = time.time() + timeout
        while time.time() < deadline and not rospy.is_shutdown():
            if predicate():
                return
            rospy.sleep(0.05)
        self.fail("timed out waiting for %s (last status: %s)"
                  % (what, self.statuses[-1] if self.statuses else None))

    def _stream(self, seconds):
        poses = {arm: _pose(self.ctl.link_pose(self.q, "hand_%s_grasping_frame" % arm))
                 for arm in ("left", "right")}
        end = time.time() + seconds
        while time.time() < end and not rospy.is_shutdown():
            for arm in ("left", "right"):
                msg = CartesianReference(arm=arm, engaged=True, pose=poses[arm])
                msg.header.frame_id = "world"
                msg.header.stamp = rospy.Time.now()
                self.ref_pub[arm].publish(msg)
            rospy.sleep(0.02)

    def test_table_arrives_around_the_hand(self):
        self._wait(lambda: self.statuses and self.statuses[-1].state == ControllerStatus.IDLE,
                   60.0, "IDLE after /joint_states")
        # Engaged first (as live: the operator was moving), then the table box arrives.
        self._stream(0.3)
        V, F = box_mesh(TABLE_LO, TABLE_HI)
        table = CollisionObject(id="table", operation=CollisionObject.ADD)
        table.header.frame_id = "world"
        table.header.stamp = rospy.Time.now()
        table.pose.orientation.w = 1.0
        table.meshes = [Mesh(vertices=[Point(*v) for v in V],
                             triangles=[MeshTriangle(vertex_indices=[int(i) for i in f])
                                        for f in F])]
        self.obj_pub.publish(table)
        n0 = len(self.statuses)
        self._stream(2.0)
        after = [s for s in self.statuses[n0:] if s.obstacle_count == 1]
        self.assertGreater(len(after), 20)  # 50 Hz status for ~2 s, with the table held
        failures = [s.message for s in after if s.state == ControllerStatus.HALT_QP_FAILURE]
        self.assertEqual(failures, [])
        self.assertTrue(all(s.state == ControllerStatus.RUNNING for s in after),
                        set((s.state, s.message) for s in after))
        first, last = after[0].min_obstacle_distance_m, after[-1].min_obstacle_distance_m
        print("hand-table distance: %.4f m -> %.4f m" % (first, last))
        self.assertLess(first, 0.0)   # it started inside the box (-0.015 m)
        self.assertGreater(last, 0.02)  # and left it, toward d_s = 0.03 m


if __name__ == "__main__":
    rostest.rosrun("safe_teleop", "test_bridge_recovery", BridgeRecoveryTest, sys.argv)
