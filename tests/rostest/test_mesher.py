#!/usr/bin/env python3
"""rostest: mesher_node turns segmented clouds into CollisionObjects and keeps the set."""

import json
import sys
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import TransformStamped
from moveit_msgs.msg import CollisionObject
from std_msgs.msg import Header, String
from visualization_msgs.msg import MarkerArray

from safe_teleop.meshing import hull
from safe_teleop.meshing.ros_codec import collision_object_to_mesh
from safe_teleop.ros_codecs.pointcloud2 import xyz_to_cloud
from safe_teleop_eval.meshing import synthetic
from safe_teleop_msgs.msg import ObstacleCommand, SegmentedObject, SegmentedObjectArray
from safe_teleop_msgs.srv import GetCollisionObjects

CAMERA = "xtion_rgb_optical_frame"


def quaternion_from_matrix(R):
    """(x, y, z, w) of a rotation matrix (Shepperd's method, trace branch + fallbacks)."""
    m = np.asarray(R)
    t = np.trace(m)
    if t > 0:
        s = 2.0 * np.sqrt(t + 1.0)
        return ((m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s,
                0.25 * s)
    i = int(np.argmax(np.diag(m)))
    j, k = (i + 1) % 3, (i + 2) % 3
    s = 2.0 * np.sqrt(1.0 + m[i, i] - m[j, j] - m[k, k])
    q = np.zeros(4)
    q[i] = 0.25 * s
    q[j] = (m[j, i] + m[i, j]) / s
    q[k] = (m[k, i] + m[i, k]) / s
    q[3] = (m[k, j] - m[j, k]) / s
    return tuple(q)


class MesherTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.cloud = synthetic.render("box", noise_m=0.003, seed=3)
        T = cls.cloud.T_world_camera
        cls.broadcaster = tf2_ros.StaticTransformBroadcaster()
        t = TransformStamped()
        t.header.stamp = rospy.Time.now()
        t.header.frame_id, t.child_frame_id = "world", CAMERA
        t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = \
            T[:3, 3]
        q = quaternion_from_matrix(T[:3, :3])
        (t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z,
         t.transform.rotation.w) = q
        cls.broadcaster.sendTransform(t)
        cls.lock = threading.Lock()
        cls.objects, cls.markers, cls.status = [], [], []
        rospy.Subscriber("/collision_object", CollisionObject,
                         lambda m: cls._store(cls.objects, m), queue_size=100)
        rospy.Subscriber("/safe_teleop/markers", MarkerArray,
                         lambda m: cls._store(cls.markers, m), queue_size=100)
        rospy.Subscriber("/safe_teleop/mesher_status", String,
                         lambda m: cls._store(cls.status, json.loads(m.data)), queue_size=100)
        cls.pub_objects = rospy.Publisher("/safe_teleop/segmented_objects", SegmentedObjectArray,
                                          queue_size=5)
        cls.pub_command = rospy.Publisher("/safe_teleop/obstacle_command", ObstacleCommand,
                                          queue_size=5)
        rospy.wait_for_service("/safe_teleop/get_collision_objects", timeout=60.0)
        cls.get = rospy.ServiceProxy("/safe_teleop/get_collision_objects", GetCollisionObjects)
        deadline = time.time() + 10.0
        while time.time() < deadline and (cls.pub_objects.get_num_connections() == 0
                                          or cls.pub_command.get_num_connections() == 0):
            time.sleep(0.05)

    @classmethod
    def _store(cls, store, msg):
        with cls.lock:
            store.append(msg)

    def _wait(self, store, predicate, timeout=20.0):
        deadline = time.time() + timeout
        while time.time() < deadline and not rospy.is_shutdown():
            with self.lock:
                hits = [m for m in store if predicate(m)]
            if hits:
                return hits[-1]
            time.sleep(0.05)
        self.fail("timed out waiting on %s" % predicate)

    def _send(self, object_id, points, frame=CAMERA):
        obj = SegmentedObject(id=object_id, phrase=object_id, score=0.9)
        obj.header.frame_id = frame
        obj.cloud = xyz_to_cloud(points, Header(frame_id=frame, stamp=rospy.Time.now()))
        msg = SegmentedObjectArray(objects=[obj])
        msg.header.frame_id = frame
        msg.header.stamp = rospy.Time.now()
        self.pub_objects.publish(msg)

    def test_round_trip(self):
        # ADD in the world frame that contains the visible surface
        self._send("box", self.cloud.points_camera)
        added = self._wait(self.objects, lambda m: m.id == "box"
                           and m.operation == CollisionObject.ADD)
        self.assertEqual(added.header.frame_id, "world")
        mesh = collision_object_to_mesh(added)
        self.assertLessEqual(len(mesh.triangles), 5000)
        self.assertTrue(np.isfinite(mesh.vertices_world).all())
        inside = hull.contains(mesh.vertices_world, self.cloud.true_points_world).mean()
        whole = hull.contains(mesh.vertices_world, self.cloud.whole_surface_world()).mean()
        print("mesher_node hull: visible surface %.4f, whole object %.4f" % (inside, whole))
        self.assertGreaterEqual(inside, 0.99)
        self.assertLess(mesh.volume_m3, 3.0 * self.cloud.true_hull_volume_m3)
        markers = self._wait(self.markers, lambda m: any(k.text == "box" for k in m.markers))
        self.assertTrue(any(k.type == k.TRIANGLE_LIST and len(k.points) == 3 * len(mesh.triangles)
                            for k in markers.markers))

        # the service returns the set
        response = self.get()
        self.assertEqual([o.id for o in response.objects], ["box"])
        np.testing.assert_allclose(collision_object_to_mesh(response.objects[0]).vertices_world,
                                   mesh.vertices_world)

        # periodic re-send
        with self.lock:
            n_before = sum(1 for m in self.objects if m.id == "box")
        time.sleep(1.6)
        with self.lock:
            n_after = sum(1 for m in self.objects if m.id == "box")
        self.assertGreaterEqual(n_after - n_before, 2)

        # garbage keeps the set: NaN cloud for the same id, pure noise, an unknown frame
        self._send("box", np.full((500, 3), np.nan))
        self._wait(self.status, lambda s: s.get("event") == "rejected" and s.get("id") == "box")
        rng = np.random.default_rng(0)
        self._send("noise", rng.uniform(-1.0, 1.0, (3000, 3)) + [0, 0, 1.5])
        self._wait(self.status, lambda s: s.get("event") == "rejected" and s.get("id") == "noise")
        self._send("elsewhere", self.cloud.points_camera, frame="no_such_frame")
        self._wait(self.status, lambda s: s.get("event") == "rejected"
                   and s.get("id") == "elsewhere")
        response = self.get()
        self.assertEqual([o.id for o in response.objects], ["box"])
        np.testing.assert_allclose(collision_object_to_mesh(response.objects[0]).vertices_world,
                                   mesh.vertices_world)

        # disable -> REMOVE, the set is empty
        self.pub_command.publish(ObstacleCommand(transcript="stop avoiding the box",
                                                 disable=["box"]))
        removed = self._wait(self.objects, lambda m: m.id == "box"
                             and m.operation == CollisionObject.REMOVE)
        self.assertEqual(removed.header.frame_id, "world")
        self.assertEqual(list(self.get().objects), [])


if __name__ == "__main__":
    rospy.init_node("test_mesher")
    rostest.rosrun("safe_teleop", "mesher", MesherTest, sys.argv)
