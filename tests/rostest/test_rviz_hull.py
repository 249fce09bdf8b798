#!/usr/bin/env python3
"""rostest (rviz_hull.test): an obstacle hull from the real mesher is visible in real rviz.

A 20 cm box cloud (world frame) goes through mesher_node; its hull marker on
/safe_teleop/markers is drawn by rviz with the shipped config. The hull's colour
(mesher_node: RGB 1.0, 0.45, 0.1, here opaque) is counted in screenshots: pixels of that hue
(any shading) must appear when the hull is added and go when the object is disabled. The
screenshot with the hull is saved as rviz_hull.png in $SAFE_TELEOP_TEST_RESULTS (/tmp).
"""

import json
import os
import sys
import time
import unittest

import numpy as np
import rospy
import rostest
from std_msgs.msg import String

from safe_teleop.ros_codecs.pointcloud2 import xyz_to_cloud
from safe_teleop_msgs.msg import ObstacleCommand, SegmentedObject, SegmentedObjectArray

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from screenshot import grab  # noqa: E402

CENTRE_M = (0.95, 0.25, 1.15)   # world frame: in front of the robot, above the table
EDGE_M = 0.20
MIN_PIXELS = 400


def hull_pixels(image: np.ndarray) -> int:
    """Pixels of the hull's hue (R 1.0 : G 0.45 : B 0.1) at any brightness rviz shades it to.

    The robot base's orange band (238, 122, 11) has the same hue, so callers compare counts
    with and without the hull."""
    rgb = image.astype(float)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    ratio_g = g / np.maximum(r, 1.0)
    ratio_b = b / np.maximum(r, 1.0)
    return int(np.sum((r > 90) & (ratio_g > 0.33) & (ratio_g < 0.58) & (ratio_b < 0.22)))


def box_cloud(centre, edge: float) -> np.ndarray:
    """Points on the six faces of an axis-aligned cube (m, world frame)."""
    g = np.linspace(-edge / 2, edge / 2, 31)
    a, b = [v.ravel() for v in np.meshgrid(g, g)]
    faces = []
    for axis in range(3):
        for side in (-edge / 2, edge / 2):
            p = np.zeros((a.size, 3))
            p[:, axis] = side
            p[:, (axis + 1) % 3], p[:, (axis + 2) % 3] = a, b
            faces.append(p)
    return np.vstack(faces) + np.asarray(centre)


class RvizHullTest(unittest.TestCase):
    def setUp(self) -> None:
        self.events = []
        rospy.Subscriber("/safe_teleop/mesher_status", String,
                         lambda m: self.events.append(json.loads(m.data)))
        self.pub = rospy.Publisher("/safe_teleop/segmented_objects", SegmentedObjectArray,
                                   queue_size=1, latch=True)
        self.cmd = rospy.Publisher("/safe_teleop/obstacle_command", ObstacleCommand,
                                   queue_size=1, latch=True)
        self.out_dir = os.environ.get("SAFE_TELEOP_TEST_RESULTS", "/tmp")

    def wait_event(self, kind: str, timeout_s: float) -> bool:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline and not rospy.is_shutdown():
            if any(e.get("event") == kind for e in self.events):
                return True
            rospy.sleep(0.1)
        return False

    def settle_count(self, path: str, want, timeout_s: float) -> int:
        """Screenshots until ``want(count)`` holds or the time is up; the last count."""
        deadline = time.monotonic() + timeout_s
        count = -1
        while not rospy.is_shutdown():
            count = hull_pixels(grab(path))
            if want(count) or time.monotonic() > deadline:
                return count
            rospy.sleep(1.0)
        return count

    def test_hull_visible(self) -> None:
        # rviz is up and drawing the robot when two screenshots agree (nothing loads any more)
        before_path = os.path.join(self.out_dir, "rviz_hull_before.png")
        rospy.sleep(8.0)
        deadline = time.monotonic() + 60.0
        prev = -1
        while time.monotonic() < deadline:
            before = hull_pixels(grab(before_path))
            if before == prev and before >= 0:
                break
            prev = before
            rospy.sleep(2.0)
        while self.pub.get_num_connections() == 0 and not rospy.is_shutdown():
            rospy.sleep(0.1)
        msg = SegmentedObjectArray()
        msg.header.frame_id = "world"
        msg.header.stamp = rospy.Time.now()
        cloud = xyz_to_cloud(box_cloud(CENTRE_M, EDGE_M), msg.header)
        msg.objects = [SegmentedObject(header=msg.header, id="crate", phrase="crate",
                                       score=1.0, cloud=cloud)]
        self.pub.publish(msg)
        self.assertTrue(self.wait_event("added", 20.0), "mesher never added it: %s"
                        % self.events)
        shot = os.path.join(self.out_dir, "rviz_hull.png")
        with_hull = self.settle_count(shot, lambda c: c >= before + MIN_PIXELS, 40.0)
        self.assertGreaterEqual(with_hull, before + MIN_PIXELS,
                                "hull not visible in rviz: %d hull-coloured pixels, %d before "
                                "(see %s, %s)" % (with_hull, before, shot, before_path))
        # disabling the object deletes the markers: the colour goes
        while self.cmd.get_num_connections() == 0 and not rospy.is_shutdown():
            rospy.sleep(0.1)
        self.cmd.publish(ObstacleCommand(transcript="stop avoiding the crate",
                                         disable=["crate"]))
        self.assertTrue(self.wait_event("removed", 10.0))
        after_path = os.path.join(self.out_dir, "rviz_hull_after.png")
        after = self.settle_count(after_path, lambda c: c < before + MIN_PIXELS / 4, 30.0)
        self.assertLess(after, before + MIN_PIXELS / 4, "hull still drawn after removal")
        rospy.loginfo("rviz_hull: hull-coloured pixels %d before, %d with the hull, %d after",
                      before, with_hull, after)


if __name__ == "__main__":
    rospy.init_node("test_rviz_hull")
    rostest.rosrun("safe_teleop", "rviz_hull", RvizHullTest, sys.argv)
