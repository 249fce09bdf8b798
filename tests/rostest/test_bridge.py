#!/usr/bin/env python3
"""rostest: the C++ bridge node takes obstacles and references, commands, and stops safely."""

import math
import os
import sys
import time
import unittest

import numpy as np
import rospy
import rostest
from geometry_msgs.msg import Point, Pose
from moveit_msgs.msg import CollisionObject
from sensor_msgs.msg import JointState
from shape_msgs.msg import Mesh, MeshTriangle, SolidPrimitive
from std_srvs.srv import SetBool, Trigger
from trajectory_msgs.msg import JointTrajectory
from visualization_msgs.msg import MarkerArray

from safe_teleop import controller as C
from safe_teleop_msgs.msg import CartesianReference, ControllerStatus

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from bridge_robot import EchoRobot, publish_world_base  # noqa: E402
from bridge_robot import pose_msg as _pose  # noqa: E402


class BridgeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_bridge")
        cls.tf_broadcaster = publish_world_base()
        cls.ctl = C.make_controller()
        cls.q = C.nominal_q(cls.ctl)
        cls.names = cls.ctl.joint_names()
        cls.status = None
        cls.commands_raw = {}
        cls.joint_command = None
        cls.joint_command_count = 0
        rospy.Subscriber("/safe_teleop/controller_status", ControllerStatus, cls._on_status)
        rospy.Subscriber("/safe_teleop/joint_command", JointState, cls._on_joint_command)
        cls.markers = None
        rospy.Subscriber("/safe_teleop/bridge_markers", MarkerArray, cls._on_markers)
        for group in ("arm_left_controller", "arm_right_controller", "torso_controller"):
            # Raw (rospy.AnyMsg), decoded only when checked: at 500 Hz per group, decoding every
            # message in this process starved it (and, on 2 cores, the bridge beside it).
            rospy.Subscriber("/%s/command" % group, rospy.AnyMsg, cls._on_command,
                             callback_args=group)
        cls.obj_pub = rospy.Publisher("/collision_object", CollisionObject, queue_size=10)
        cls.ref_pub = {arm: rospy.Publisher("/safe_teleop/%s/reference" % arm,
                                            CartesianReference, queue_size=10)
                       for arm in ("left", "right")}
        # The robot: /joint_states at 100 Hz follow /safe_teleop/joint_command (the bridge is
        # closed loop on them), starting at q.
        cls.echo = EchoRobot(cls.names, cls.q)

    @classmethod
    def _on_status(cls, msg):
        cls.status = msg

    @classmethod
    def _on_markers(cls, msg):
        cls.markers = msg

    @classmethod
    def _on_joint_command(cls, msg):
        cls.joint_command = msg
        cls.joint_command_count += 1

    @classmethod
    def _on_command(cls, msg, group):
        cls.commands_raw[group] = msg

    def _wait(self, predicate, timeout=20.0, what="condition"):
        deadline = time.time() + timeout
        while time.time() < deadline and not rospy.is_shutdown():
            if predicate():
                return
            rospy.sleep(0.05)
        self.fail("timed out waiting for %s (last status: %s)" % (what, self.status))

    def _stream(self, seconds, offset=(0.0, 0.0, 0.0), left_pose=None):
        TL = self.ctl.link_pose(self.q, "hand_left_grasping_frame")
        TR = self.ctl.link_pose(self.q, "hand_right_grasping_frame")
        TL[:3, 3] += offset
        end = time.time() + seconds
        while time.time() < end:
            for arm, T in (("left", TL), ("right", TR)):
                msg = CartesianReference(arm=arm, engaged=True)
                msg.header.frame_id = "world"
                msg.header.stamp = rospy.Time.now()
                msg.pose = left_pose if (arm == "left" and left_pose is not None) else _pose(T)
                self.ref_pub[arm].publish(msg)
            rospy.sleep(0.02)

    def test_bridge(self):
        # 1. Start from /joint_states: idle (nothing engaged).
        self._wait(lambda: self.status is not None and self.status.state == ControllerStatus.IDLE,
                   60.0, "IDLE after /joint_states")
        self.assertTrue(self.status.avoidance_enabled)
        self.assertGreater(self.status.min_self_distance_m, 0.0)

        # 2. A box obstacle in base_footprint (tf2 to world), then a bad mesh (dropped).
        TL = self.ctl.link_pose(self.q, "hand_left_grasping_frame")
        box = CollisionObject(id="box", operation=CollisionObject.ADD)
        box.header.frame_id = "base_footprint"
        box.pose.orientation.w = 1.0
        box.primitives = [SolidPrimitive(type=SolidPrimitive.BOX, dimensions=[0.1, 0.1, 0.1])]
        pose = Pose()
        pose.position.x, pose.position.y, pose.position.z = TL[:3, 3] + [0.25, 0.0, 0.0]
        pose.orientation.w = 1.0
        box.primitive_poses = [pose]
        bad = CollisionObject(id="bad", operation=CollisionObject.ADD)
        bad.header.frame_id = "world"
        bad.pose.orientation.w = 1.0
        bad.meshes = [Mesh(vertices=[Point(0, 0, 0)] * 4,
                           triangles=[MeshTriangle(vertex_indices=[0, 1, 9])] * 4)]
        rospy.sleep(0.5)
        self.obj_pub.publish(box)
        self.obj_pub.publish(bad)
        self._wait(lambda: self.status.obstacle_count == 1, 10.0, "one obstacle")
        self.assertLess(self.status.min_obstacle_distance_m, 0.5)

        # 3. References: the node runs and commands every controller group, at ~rate_hz.
        count0, t0, s0 = self.joint_command_count, time.time(), self.status
        self._stream(1.5, offset=(0.03, 0.0, 0.0))
        rate_hz = (self.joint_command_count - count0) / (time.time() - t0)
        s1 = self.status
        # The bridge's own loop timing says whether it runs at rate_hz (500 Hz): no cycle of
        # its own overran the period (more CPU time than the period, or blocked) while it
        # streamed, and its CPU time per cycle is p99 < half the period. Until session 3 the
        # wall-clock lateness p99 < 2 ms was asserted here; it also counts the host pausing
        # this VM (docs/controller.md, "Real time"), so it is printed, not asserted. What this
        # process receives is a weaker figure: it also decodes /safe_teleop/joint_command and
        # publishes the references, and on 2 cores it fell behind (171-208 Hz received in 3 of
        # 12 runs here, while the bridge's lateness stayed p99 <= 1.6 ms, max <= 9 ms): roscpp
        # drops what a slow subscriber does not take, so only "the commands keep arriving" is
        # asserted on it.
        print("joint_command rate received: %.0f Hz; bridge loop lateness p50/p99/max: "
              "%.0f/%.0f/%.0f us; while streaming: %d cycles, %d the node's own overruns, %d "
              "preempted or paused, %d late wake-ups, %d catching up; CPU per cycle p99/max "
              "%.0f/%.0f us; host steal %.0f ms over the last 5 s"
              % (rate_hz, s1.loop_period_error_p50_us, s1.loop_period_error_p99_us,
                 s1.loop_period_error_max_us, s1.loop_cycles - s0.loop_cycles,
                 s1.loop_overruns - s0.loop_overruns,
                 s1.loop_preempted_cycles - s0.loop_preempted_cycles,
                 s1.loop_late_wakeups - s0.loop_late_wakeups,
                 s1.loop_catchup_cycles - s0.loop_catchup_cycles, s1.loop_cycle_cpu_p99_us,
                 s1.loop_cycle_cpu_max_us, s1.host_steal_ms))
        self.assertEqual(s1.loop_overruns - s0.loop_overruns, 0, s1)
        self.assertLess(s1.loop_cycle_cpu_p99_us, 1000.0)
        self.assertGreater(s1.loop_cycles - s0.loop_cycles, 0.5 * 1.5 * 500)
        self.assertGreater(rate_hz, 100.0)
        self.assertEqual(self.status.state, ControllerStatus.RUNNING, self.status.message)
        commands = {g: JointTrajectory().deserialize(m._buff)
                    for g, m in list(self.commands_raw.items())}
        for group in ("arm_left_controller", "arm_right_controller", "torso_controller"):
            self.assertIn(group, commands)
            point = commands[group].points[0]
            self.assertTrue(all(math.isfinite(v) for v in point.positions))
        left = commands["arm_left_controller"]
        self.assertEqual(left.joint_names, ["arm_left_%d_joint" % i for i in range(1, 8)])
        q_cmd = dict(zip(self.joint_command.name, self.joint_command.position))
        moved = np.linalg.norm([q_cmd[n] - v for n, v in zip(self.names, self.q)])
        self.assertGreater(moved, 1e-3)
        self.assertLess(self.status.solve_time_us, 5000.0)
        self._wait(lambda: self.markers is not None, 5.0, "markers")
        namespaces = [m.ns for m in self.markers.markers]
        self.assertEqual(namespaces.count("bridge_capsules"), len(self.ctl.capsules()))
        self.assertIn("bridge_obstacles", namespaces)

        # 4. Watchdog: the stream stops -> hold (zero velocity), stale-reference state.
        self._wait(lambda: self.status.state == ControllerStatus.HALT_STALE_REFERENCE, 5.0,
                   "HALT_STALE_REFERENCE")
        rospy.sleep(0.1)
        self.assertTrue(all(v == 0.0 for v in self.joint_command.velocity))

        # 5. A NaN reference is dropped and reported; the node lives on.
        nan_pose = Pose()
        nan_pose.position.x = float("nan")
        nan_pose.orientation.w = 1.0
        self._stream(0.3, left_pose=nan_pose)
        self._wait(lambda: "not finite" in self.status.message, 5.0, "bad-input report")
        self._stream(0.5)  # valid references again: resumes cleanly
        self.assertEqual(self.status.state, ControllerStatus.RUNNING, self.status.message)
        TLj = self.ctl.link_pose(self.q, "hand_left_grasping_frame")
        TLj[:3, 3] += [0.6, 0.0, 0.0]  # an absurd jump (> max_reference_jump_m)
        self._stream(0.3, left_pose=_pose(TLj))
        self._wait(lambda: "jumped" in self.status.message, 5.0, "jump report")
        self._stream(0.5)
        self.assertEqual(self.status.state, ControllerStatus.RUNNING, self.status.message)

        # 6. MOVE the box 2 m away, APPEND a sphere, then REMOVE the object.
        moved = CollisionObject(id="box", operation=CollisionObject.MOVE)
        moved.header.frame_id = "world"
        moved.pose.position.x = 2.0
        moved.pose.orientation.w = 1.0
        self.obj_pub.publish(moved)
        self._wait(lambda: self.status.min_obstacle_distance_m > 1.0, 5.0, "box moved away")
        sphere = CollisionObject(id="box", operation=CollisionObject.APPEND)
        sphere.header.frame_id = "world"
        sphere.pose.orientation.w = 1.0
        sphere.primitives = [SolidPrimitive(type=SolidPrimitive.SPHERE, dimensions=[0.05])]
        sphere_pose = Pose()
        sphere_pose.position.x, sphere_pose.position.y, sphere_pose.position.z = (
            TL[:3, 3] + [0.3, 0.0, 0.0])
        sphere_pose.orientation.w = 1.0
        sphere.primitive_poses = [sphere_pose]
        self.obj_pub.publish(sphere)
        self._wait(lambda: self.status.min_obstacle_distance_m < 0.5, 5.0, "appended sphere")
        self.assertEqual(self.status.obstacle_count, 1)
        self.obj_pub.publish(CollisionObject(id="box", operation=CollisionObject.REMOVE))
        self._wait(lambda: self.status.obstacle_count == 0, 5.0, "box removed")
        self.obj_pub.publish(box)
        self._wait(lambda: self.status.obstacle_count == 1, 5.0, "box added again")

        # 7. Services.
        rospy.wait_for_service("/safe_teleop/set_avoidance", 5.0)
        resp = rospy.ServiceProxy("/safe_teleop/set_avoidance", SetBool)(False)
        self.assertTrue(resp.success)
        self._wait(lambda: not self.status.avoidance_enabled, 5.0, "avoidance off")
        rospy.ServiceProxy("/safe_teleop/set_avoidance", SetBool)(True)
        resp = rospy.ServiceProxy("/safe_teleop/clear_obstacles", Trigger)()
        self.assertTrue(resp.success)
        self._wait(lambda: self.status.obstacle_count == 0, 5.0, "obstacles cleared")


if __name__ == "__main__":
    rostest.rosrun("safe_teleop", "bridge", BridgeTest, sys.argv)
