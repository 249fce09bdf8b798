#!/usr/bin/env python3
"""rostest (segmentation_pixels.test): the pixels backend grounds phrases on the live twin.

sim_node renders the head camera of a committed scene; segmentation_node runs its default
backend (pixels: no weights). For each object the scene's speech names (the objects the
operator is to avoid), the test sends the object's canonical name (read through the known
objects sim_node sets on /safe_teleop/objects) and its description, and checks that at least
95 % of the returned points project onto that object in the twin's true segmentation of a
frame of the same scene. A phrase that fits nothing and an ambiguous one come back not found,
with the reason on ~status and a warning on /rosout (the log); no object is published for them.
"""

import json
import sys
import threading
import unittest

import numpy as np
import rospy
import rostest
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import String

from safe_teleop.grounding import ros_codec
from safe_teleop.sim.scenes.generator import blockers
from safe_teleop.sim.scenes.scene import load_scene
from safe_teleop_msgs.msg import ObstacleCommand, SegmentedObjectArray


class PixelsOnTheTwin(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.cond = threading.Condition()
        cls.results, cls.status, cls.log = [], [], []
        cls.seg = cls.info = None
        cls.objects = None
        cls.result_sub = rospy.Subscriber("/safe_teleop/segmented_objects",
                                          SegmentedObjectArray, cls._on, ("results",))
        rospy.Subscriber("/segmentation_node/status", String, cls._on_status)
        rospy.Subscriber("/sim/segmentation", Image, cls._on_seg)
        rospy.Subscriber("/xtion/rgb/camera_info", CameraInfo, cls._on_info)
        rospy.Subscriber("/sim/objects", String, cls._on_objects)
        rospy.Subscriber("/rosout", Log, cls._on_log)    # every node logs there
        cls.pub = rospy.Publisher("/safe_teleop/obstacle_command", ObstacleCommand,
                                  queue_size=5)

    @classmethod
    def _on(cls, msg, key):
        with cls.cond:
            getattr(cls, key[0]).append(msg)
            cls.cond.notify_all()

    @classmethod
    def _on_status(cls, msg):
        with cls.cond:
            cls.status.append(json.loads(msg.data))
            cls.cond.notify_all()

    @classmethod
    def _on_log(cls, msg):
        if msg.level >= Log.WARN and "segmentation_node" in msg.name:
            with cls.cond:
                cls.log.append(msg.msg)
                cls.cond.notify_all()

    @classmethod
    def _on_seg(cls, msg):
        cls.seg = ros_codec.image_to_array(msg)

    @classmethod
    def _on_info(cls, msg):
        cls.info = msg

    @classmethod
    def _on_objects(cls, msg):
        cls.objects = json.loads(msg.data)

    def command(self, enable, timeout_s=40.0):
        deadline = rospy.get_time() + timeout_s
        while rospy.get_time() < deadline and (self.pub.get_num_connections() == 0 or
                                               self.result_sub.get_num_connections() == 0):
            rospy.sleep(0.1)
        with self.cond:
            start, status_start = len(self.results), len(self.status)
        self.pub.publish(ObstacleCommand(transcript="test", enable=list(enable), backend="test"))
        with self.cond:
            while rospy.get_time() < deadline and (len(self.results) == start or
                                                   len(self.status) == status_start):
                self.cond.wait(0.2)
            self.assertGreater(len(self.results), start, "no answer for %s" % enable)
            self.assertGreater(len(self.status), status_start, "no status for %s" % enable)
            return self.results[start], self.status[-1]

    def wait_ready(self):
        deadline = rospy.get_time() + 60.0
        while rospy.get_time() < deadline:
            if self.seg is not None and self.info is not None and self.objects:
                res, status = self.command(["the object"])
                if "error" not in status:
                    return
            rospy.sleep(0.5)
        self.fail("no camera frame / object table from the twin: %s" % self.status[-1:])

    def on_object(self, points, body):
        """Fraction of points whose pixel (camera_info K) shows ``body`` in the true seg."""
        K = np.asarray(self.info.K).reshape(3, 3)
        u = np.round(K[0, 0] * points[:, 0] / points[:, 2] + K[0, 2]).astype(int)
        v = np.round(K[1, 1] * points[:, 1] / points[:, 2] + K[1, 2]).astype(int)
        h, w = self.seg.shape[:2]
        ok = (u >= 0) & (u < w) & (v >= 0) & (v < h)
        ids = self.seg.reshape(h, w)[v[ok], u[ok]]
        return float(np.mean(ids == body)) if len(ids) else 0.0

    def test_1_named_objects_ground_to_the_right_points(self):
        self.wait_ready()
        scene = load_scene(rospy.get_param("/sim_node/scene"))
        names = blockers(scene) or [o.name for o in scene.objects if o.name != "table"][:2]
        ids = {o["name"]: o["id"] for o in self.objects}
        desc = {o.name: o.description for o in scene.objects}
        for name in names:
            for phrase in (name, "the " + desc[name]):
                res, status = self.command([phrase])
                self.assertEqual(status["backend"], "pixels")
                self.assertEqual([o.phrase for o in res.objects], [phrase],
                                 "%r not grounded: %s" % (phrase, status))
                pts = np.frombuffer(bytes(res.objects[0].cloud.data),
                                    dtype="<f4").reshape(-1, 3)
                self.assertGreater(len(pts), 50)
                frac = self.on_object(pts, ids[name])
                rospy.loginfo("pixels on the twin: %r -> %d points, %.1f %% on %s",
                              phrase, len(pts), 100 * frac, name)
                self.assertGreaterEqual(frac, 0.95, "%r: only %.1f %% of the points on %s"
                                        % (phrase, 100 * frac, name))

    def test_2_no_fit_and_ties_are_told_not_guessed(self):
        self.wait_ready()
        res, status = self.command(["the purple elephant", "the object"])
        self.assertEqual(len(res.objects), 0)
        self.assertEqual(sorted(res.not_found), ["the object", "the purple elephant"])
        self.assertEqual(sorted(status["reasons"]), ["the object", "the purple elephant"])
        self.assertIn("ambiguous", status["reasons"]["the object"])
        # and the operator's log says so, one warning per phrase not grounded
        for phrase in ("the purple elephant", "the object"):
            def warned(p=phrase):
                return any("NOT grounded" in m and repr(p) in m for m in self.log)
            with self.cond:
                told = self.cond.wait_for(warned, timeout=10.0)
            self.assertTrue(told, "no warning in /rosout for %r: %s" % (phrase, self.log))


if __name__ == "__main__":
    rospy.init_node("test_segmentation_pixels")
    rostest.rosrun("safe_teleop", "segmentation_pixels", PixelsOnTheTwin, sys.argv)
