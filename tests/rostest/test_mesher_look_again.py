#!/usr/bin/env python3
"""rostest: /safe_teleop/look_again on the twin's head camera refines a held hull.

The mustard bottle of scene pick_place_000 is segmented with the twin's segmentation image
(its pixels of the organized head cloud, camera frame) and sent to the mesher (pipeline
complete). look_again pans the head around it; the fused hull must contain the bottle's
whole true surface (sampled from the scene's cylinder), at least as much as before, the head
must have moved and come back, and rviz gets the before / after markers."""

import json
import math
import sys
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
import trimesh
from moveit_msgs.msg import CollisionObject
from sensor_msgs.msg import Image, JointState, PointCloud2
from std_msgs.msg import String
from visualization_msgs.msg import MarkerArray

from safe_teleop.meshing import hull
from safe_teleop.meshing.ros_codec import (
    BEFORE_NS,
    MARKER_NS,
    collision_object_to_mesh,
)
from safe_teleop.ros_codecs.pointcloud2 import cloud_to_xyz, xyz_to_cloud
from safe_teleop.sim.scenes.scene import load_scene
from safe_teleop_msgs.msg import SegmentedObject, SegmentedObjectArray
from safe_teleop_msgs.srv import GetCollisionObjects, LookAgain

OBJECT = "mustard"


def wait_for(predicate, timeout_s=30.0):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline and not rospy.is_shutdown():
        if predicate():
            return True
        time.sleep(0.05)
    return False


def whole_surface(spec, n=4000):
    """The scene object's whole surface (world frame), sampled evenly."""
    radius, height = spec.size
    m = trimesh.creation.cylinder(radius=radius, height=height, sections=64)
    x, y, z, qx, qy, qz, qw = spec.pose
    T = trimesh.transformations.quaternion_matrix([qw, qx, qy, qz])
    T[:3, 3] = [x, y, z]
    m.apply_transform(T)
    pts, _ = trimesh.sample.sample_surface(m, n, seed=3)
    return pts


class LookAgainTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_mesher_look_again")
        import rospkg

        pkg = rospkg.RosPack().get_path("safe_teleop")
        scene = load_scene(pkg + "/scenes/pick_place_000.yaml")
        cls.spec = next(o for o in scene.objects if o.name == OBJECT)
        cls.truth = whole_surface(cls.spec)
        cls.lock = threading.Lock()
        cls.frames = {}
        cls.objects = []
        cls.markers = []
        cls.status = []
        cls.head = []
        cls.body = None  # before the (latched) /sim/objects can arrive
        rospy.Subscriber("/xtion/depth_registered/points", PointCloud2, cls._frame("cloud"),
                         queue_size=2, buff_size=1 << 25)
        rospy.Subscriber("/sim/segmentation", Image, cls._frame("seg"), queue_size=2,
                         buff_size=1 << 24)
        rospy.Subscriber("/sim/objects", String, cls._table, queue_size=1)
        rospy.Subscriber("/collision_object", CollisionObject, cls._keep(cls.objects),
                         queue_size=50)
        rospy.Subscriber("/safe_teleop/markers", MarkerArray, cls._keep(cls.markers),
                         queue_size=50)
        rospy.Subscriber("/safe_teleop/mesher_status", String, cls._keep(cls.status),
                         queue_size=50)
        rospy.Subscriber("/joint_states", JointState, cls._joints, queue_size=50)
        cls.pub = rospy.Publisher("/safe_teleop/segmented_objects", SegmentedObjectArray,
                                  queue_size=2, latch=True)

    @classmethod
    def _frame(cls, key):
        def cb(msg):
            with cls.lock:
                cls.frames.setdefault(msg.header.stamp.to_nsec(), {})[key] = msg
        return cb

    @classmethod
    def _table(cls, msg):
        for row in json.loads(msg.data):
            if row.get("name") == OBJECT:
                cls.body = int(row["id"])

    @classmethod
    def _keep(cls, store):
        def cb(msg):
            with cls.lock:
                store.append(msg)
        return cb

    @classmethod
    def _joints(cls, msg):
        if "head_1_joint" in msg.name:
            with cls.lock:
                cls.head.append(msg.position[list(msg.name).index("head_1_joint")])

    def _pair(self):
        with self.lock:
            both = [v for k, v in sorted(self.frames.items()) if len(v) == 2]
        return both[-1] if both else None

    def _held(self):
        rospy.wait_for_service("/safe_teleop/get_collision_objects", timeout=20.0)
        get = rospy.ServiceProxy("/safe_teleop/get_collision_objects", GetCollisionObjects)
        held = {o.id: o for o in get().objects}
        return collision_object_to_mesh(held[OBJECT]) if OBJECT in held else None

    def test_look_again_refines_the_whole_object(self):
        ok = wait_for(lambda: self._pair() is not None and self.body is not None, 90.0)
        with self.lock:
            kinds = [sorted(v) for v in self.frames.values()]
        self.assertTrue(ok, "no camera frame / object table from sim_node: frames %s, "
                        "body %s" % (kinds[-4:], self.body))
        pair = self._pair()
        cloud, seg = pair["cloud"], pair["seg"]
        pts = cloud_to_xyz(cloud)
        ids = np.frombuffer(bytes(seg.data), dtype=np.int32).reshape(-1)
        self.assertEqual(len(ids), len(pts))
        mask = (ids == self.body) & np.isfinite(pts).all(axis=1)
        self.assertGreater(mask.sum(), 300, "the %s is not in view" % OBJECT)
        obj = SegmentedObject(id=OBJECT, phrase=OBJECT, score=1.0)
        obj.cloud = xyz_to_cloud(pts[mask], cloud.header)
        arr = SegmentedObjectArray(objects=[obj])
        arr.header = cloud.header
        self.pub.publish(arr)
        self.assertTrue(wait_for(lambda: self._held() is not None, 30.0), "no hull held")
        before = self._held()
        inside_before = hull.contains(before.vertices_world, self.truth).mean()

        rospy.wait_for_service("/safe_teleop/look_again", timeout=20.0)
        look = rospy.ServiceProxy("/safe_teleop/look_again", LookAgain)
        unknown = look(id="no such object", pan_rad=0.0)
        self.assertFalse(unknown.success)
        self.assertIn("not held", unknown.message)

        with self.lock:
            home = self.head[-1]
            n_markers = len(self.markers)
        t0 = time.monotonic()
        res = look(id=OBJECT, pan_rad=0.3)
        elapsed = time.monotonic() - t0
        self.assertTrue(res.success, res.message)
        self.assertGreaterEqual(res.views, 3, res.message)  # the held view + two new ones
        after = self._held()
        inside_after = hull.contains(after.vertices_world, self.truth).mean()
        print("look_again %s: %.1f s, %s; whole-object containment %.4f -> %.4f, volume "
              "%.6f -> %.6f m^3 (true %.6f)" % (OBJECT, elapsed, res.message, inside_before,
                                                 inside_after, res.volume_before_m3,
                                                 res.volume_after_m3,
                                                 math.pi * self.spec.size[0] ** 2
                                                 * self.spec.size[1]))
        self.assertAlmostEqual(res.volume_before_m3, before.volume_m3, places=7)
        self.assertAlmostEqual(res.volume_after_m3, after.volume_m3, places=7)
        self.assertGreaterEqual(inside_after, 0.99)
        self.assertGreaterEqual(inside_after, inside_before - 1e-3)
        # refined: the new views' free space carves what the first view left unknown (their
        # own visible hulls join, so a few per cent either way is no failure)
        self.assertLessEqual(res.volume_after_m3, 1.05 * res.volume_before_m3)
        # the head panned 0.3 rad to each side of the object and came back
        with self.lock:
            seen = list(self.head)
        self.assertGreater(max(seen) - min(seen), 0.55)
        self.assertTrue(wait_for(lambda: abs(self.head[-1] - home) < 0.02, 10.0))
        # rviz: the hull from before (ns BEFORE_NS) and the new one (MARKER_NS)
        self.assertTrue(wait_for(lambda: any(
            m.ns == BEFORE_NS for a in self.markers[n_markers:] for m in a.markers), 5.0))
        with self.lock:
            new = [m for a in self.markers[n_markers:] for m in a.markers if m.ns == MARKER_NS
                   and m.type == m.TRIANGLE_LIST]
        self.assertTrue(new)
        with self.lock:
            events = [json.loads(s.data) for s in self.status]
        self.assertTrue(any(e.get("event") == "looked_again" and e.get("id") == OBJECT
                            for e in events))


if __name__ == "__main__":
    rostest.rosrun("safe_teleop", "mesher_look_again", LookAgainTest, sys.argv)
