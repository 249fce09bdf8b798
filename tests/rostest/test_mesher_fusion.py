#!/usr/bin/env python3
"""rostest: mesher_node (pipeline complete) fuses two views of one sphere into one hull that
contains its whole surface and each view's fast hull, and restarts when the object moved."""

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
from std_msgs.msg import Header, String

from safe_teleop.meshing import hull, mesh_object
from safe_teleop.meshing.ros_codec import collision_object_to_mesh
from safe_teleop.ros_codecs.pointcloud2 import xyz_to_cloud
from safe_teleop_eval.meshing import synthetic
from safe_teleop_msgs.msg import SegmentedObject, SegmentedObjectArray
from safe_teleop_msgs.srv import GetCollisionObjects


def quaternion_from_matrix(R):
    """(x, y, z, w) of a rotation matrix (via trimesh's, which returns w first)."""
    import trimesh

    M = np.eye(4)
    M[:3, :3] = R
    w, x, y, z = trimesh.transformations.quaternion_from_matrix(M)
    return x, y, z, w


class MesherFusionTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_mesher_fusion")
        cls.views = {"cam_a": synthetic.render("sphere", azimuth_deg=0.0, seed=11),
                     "cam_b": synthetic.render("sphere", azimuth_deg=90.0, seed=12)}
        moved = synthetic.make_shape("sphere")
        moved.apply_translation((0.5, 0.0, 0.0))
        cls.views["cam_c"] = synthetic.render(mesh=moved, azimuth_deg=30.0, seed=13)
        cls.broadcaster = tf2_ros.StaticTransformBroadcaster()
        transforms = []
        for frame, cloud in cls.views.items():
            T = cloud.T_world_camera
            t = TransformStamped()
            t.header.stamp = rospy.Time.now()
            t.header.frame_id, t.child_frame_id = "world", frame
            t.transform.translation.x, t.transform.translation.y, \
                t.transform.translation.z = T[:3, 3]
            (t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z,
             t.transform.rotation.w) = quaternion_from_matrix(T[:3, :3])
            transforms.append(t)
        cls.broadcaster.sendTransform(transforms)
        cls.lock = threading.Lock()
        cls.status = []
        rospy.Subscriber("/safe_teleop/mesher_status", String, cls._on_status, queue_size=50)
        cls.pub = rospy.Publisher("/safe_teleop/segmented_objects", SegmentedObjectArray,
                                  queue_size=5)
        rospy.wait_for_service("/safe_teleop/get_collision_objects", timeout=60.0)
        cls.get = rospy.ServiceProxy("/safe_teleop/get_collision_objects", GetCollisionObjects)
        deadline = time.time() + 10.0
        while time.time() < deadline and cls.pub.get_num_connections() == 0:
            time.sleep(0.05)

    @classmethod
    def _on_status(cls, msg):
        with cls.lock:
            cls.status.append(json.loads(msg.data))

    def _send_and_wait(self, frame):
        with self.lock:
            n = len(self.status)
        obj = SegmentedObject(id="ball", phrase="ball", score=1.0)
        obj.cloud = xyz_to_cloud(self.views[frame].points_camera,
                                 Header(frame_id=frame, stamp=rospy.Time.now()))
        arr = SegmentedObjectArray(objects=[obj])
        arr.header.frame_id = frame
        self.pub.publish(arr)
        deadline = time.time() + 30.0
        while time.time() < deadline:
            with self.lock:
                added = [e for e in self.status[n:] if e.get("event") == "added"]
                other = [e for e in self.status[n:] if e.get("event") in ("rejected", "error")]
            self.assertFalse(other, other)
            if added:
                held = {o.id: o for o in self.get().objects}
                return added[-1], collision_object_to_mesh(held["ball"])
            time.sleep(0.05)
        self.fail("no 'added' for the view from %s" % frame)

    def test_two_views_fuse_then_a_moved_object_restarts(self):
        a, b = self.views["cam_a"], self.views["cam_b"]
        truth = a.whole_surface_world()
        ev_a, mesh_a = self._send_and_wait("cam_a")
        self.assertEqual((ev_a["pipeline"], ev_a["views"]), ("complete", 1))
        ev_b, mesh_b = self._send_and_wait("cam_b")
        self.assertEqual((ev_b["pipeline"], ev_b["views"]), ("fused", 2))
        whole_a = hull.contains(mesh_a.vertices_world, truth).mean()
        whole_b = hull.contains(mesh_b.vertices_world, truth).mean()
        print("one view: whole %.4f, %.6f m^3; two views fused: whole %.4f, %.6f m^3"
              % (whole_a, mesh_a.volume_m3, whole_b, mesh_b.volume_m3))
        self.assertGreaterEqual(whole_b, 0.99)
        self.assertLess(mesh_b.volume_m3, mesh_a.volume_m3)  # the second view carved
        for cloud in (a, b):  # never smaller than either view's fast hull (of the float32
            # points the node got; 10 um for the tf round trip)
            pts = cloud.points_camera.astype(np.float32).astype(np.float64)
            fast = mesh_object(pts, cloud.T_world_camera, pipeline="fast")
            inside = hull.contains(mesh_b.vertices_world, fast.vertices_world, tol_m=1e-5)
            self.assertTrue(inside.all(), "%d of %d fast-hull vertices outside"
                            % ((~inside).sum(), len(inside)))
        # the object moved 0.5 m: a new start, the old views are not fused with it
        ev_c, mesh_c = self._send_and_wait("cam_c")
        self.assertEqual((ev_c["pipeline"], ev_c["views"]), ("complete", 1))
        moved_truth = self.views["cam_c"].whole_surface_world()
        self.assertGreaterEqual(hull.contains(mesh_c.vertices_world, moved_truth).mean(), 0.99)
        self.assertFalse(hull.contains(mesh_c.vertices_world, truth).any())


if __name__ == "__main__":
    rostest.rosrun("safe_teleop", "mesher_fusion", MesherFusionTest, sys.argv)
