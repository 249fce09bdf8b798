#!/usr/bin/env python3
"""rostest: support_surface_node on the twin of a shelf scene publishes the support surface,
the shelf's board and its back panel (where the scene put them) and removes them by voice."""

import sys
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
from moveit_msgs.msg import CollisionObject

from safe_teleop.meshing.support_surface import SUPPORT_IDS
from safe_teleop.sim.scenes.scene import load_scene
from safe_teleop_msgs.msg import ObstacleCommand


class SupportSurfaceTest(unittest.TestCase):
    def test_shelf_parts_published_and_removed_by_voice(self):
        lock = threading.Lock()
        added, removed = {}, set()

        def on_object(msg):
            with lock:
                if msg.operation == CollisionObject.ADD and msg.meshes:
                    added[msg.id] = np.array([[p.x, p.y, p.z] for p in msg.meshes[0].vertices])
                elif msg.operation == CollisionObject.REMOVE:
                    removed.add(msg.id)

        rospy.Subscriber("/collision_object", CollisionObject, on_object)
        deadline = time.monotonic() + 60.0
        while time.monotonic() < deadline and not rospy.is_shutdown():
            with lock:
                if set(SUPPORT_IDS) <= set(added):
                    break
            time.sleep(0.2)
        scene = load_scene(rospy.get_param("~scene"))
        with lock:
            self.assertTrue(set(SUPPORT_IDS) <= set(added), sorted(added))
            board, back = added["support_board"], added["support_back"]
        top = scene.object("shelf_top")
        self.assertAlmostEqual(board[:, 2].min(), top.pose[2] - top.size[2] / 2, delta=0.01)
        panel = scene.object("shelf_back")
        self.assertAlmostEqual(back[:, 0].min(), panel.pose[0] - panel.size[0] / 2, delta=0.01)
        pub = rospy.Publisher("/safe_teleop/obstacle_command", ObstacleCommand, queue_size=1,
                              latch=True)
        pub.publish(ObstacleCommand(transcript="you may touch the shelf", disable=["shelf"],
                                    backend="test"))
        deadline = time.monotonic() + 20.0
        while time.monotonic() < deadline and not rospy.is_shutdown():
            with lock:
                if set(SUPPORT_IDS) <= removed:
                    break
            time.sleep(0.2)
        with lock:
            self.assertTrue(set(SUPPORT_IDS) <= removed, sorted(removed))


if __name__ == "__main__":
    rospy.init_node("test_support_surface")
    rostest.rosrun("safe_teleop", "support_surface", SupportSurfaceTest, sys.argv)
