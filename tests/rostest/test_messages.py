#!/usr/bin/env python3
"""rostest: CollisionObject, CartesianReference and SegmentedObjectArray round trips."""

import sys
import threading
import unittest

import rospy
import rostest
from geometry_msgs.msg import Point, Pose
from moveit_msgs.msg import CollisionObject
from sensor_msgs.msg import PointCloud2
from shape_msgs.msg import Mesh, MeshTriangle
from std_msgs.msg import Header

from safe_teleop_msgs.msg import CartesianReference, SegmentedObject, SegmentedObjectArray

NOETIC_COLLISION_OBJECT_MD5 = "dbba710596087da521c07564160dfccb"


def round_trip(topic, msg_type, msg, timeout=20.0):
    got = []
    event = threading.Event()

    def callback(m):
        got.append(m)
        event.set()

    sub = rospy.Subscriber(topic, msg_type, callback)
    pub = rospy.Publisher(topic, msg_type, queue_size=1, latch=True)
    pub.publish(msg)
    event.wait(timeout)
    sub.unregister()
    pub.unregister()
    return got[0] if got else None


class MessagesTest(unittest.TestCase):
    def test_collision_object_md5_is_noetic(self):
        self.assertEqual(CollisionObject._md5sum, NOETIC_COLLISION_OBJECT_MD5)

    def test_collision_object_round_trip(self):
        mesh = Mesh(triangles=[MeshTriangle(vertex_indices=[0, 1, 2])],
                    vertices=[Point(0, 0, 0), Point(0.1, 0, 0), Point(0, 0.1, 0)])
        msg = CollisionObject(header=Header(frame_id="base_footprint"), id="ketchup",
                              meshes=[mesh], mesh_poses=[Pose()],
                              operation=CollisionObject.ADD)
        msg.mesh_poses[0].orientation.w = 1.0
        got = round_trip("/test/collision_object", CollisionObject, msg)
        self.assertIsNotNone(got, "no CollisionObject came back")
        self.assertEqual(got.id, "ketchup")
        self.assertEqual(got.operation, CollisionObject.ADD)
        self.assertEqual(list(got.meshes[0].triangles[0].vertex_indices), [0, 1, 2])
        self.assertAlmostEqual(got.meshes[0].vertices[1].x, 0.1)

    def test_cartesian_reference_round_trip(self):
        msg = CartesianReference(arm="left", engaged=True)
        msg.pose.position.x = 0.6
        msg.pose.orientation.w = 1.0
        msg.feedforward.linear.y = 0.05
        got = round_trip("/test/reference", CartesianReference, msg)
        self.assertIsNotNone(got)
        self.assertEqual((got.arm, got.engaged), ("left", True))
        self.assertAlmostEqual(got.pose.position.x, 0.6)
        self.assertAlmostEqual(got.feedforward.linear.y, 0.05)

    def test_segmented_objects_round_trip(self):
        obj = SegmentedObject(id="mustard", phrase="yellow bottle", score=0.8,
                              cloud=PointCloud2(header=Header(frame_id="xtion_rgb_optical_frame")))
        msg = SegmentedObjectArray(objects=[obj], not_found=["ghost"])
        got = round_trip("/test/segmented", SegmentedObjectArray, msg)
        self.assertIsNotNone(got)
        self.assertEqual(got.objects[0].id, "mustard")
        self.assertAlmostEqual(got.objects[0].score, 0.8, places=5)
        self.assertEqual(got.not_found, ["ghost"])


if __name__ == "__main__":
    rospy.init_node("test_messages")
    rostest.rosrun("safe_teleop", "messages", MessagesTest, sys.argv)
