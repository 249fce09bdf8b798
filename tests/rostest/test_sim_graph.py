#!/usr/bin/env python3
"""rostest: the full graph on the twin avoids the objects the replayed operator names (and the
table, the support surface nobody names)."""

import json
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
from std_msgs.msg import String

from safe_teleop.sim.scenes.scene import load_scene
from safe_teleop_msgs.msg import ControllerStatus

SCENE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "catkin_ws", "src",
                     "safe_teleop", "scenes", "pick_place_000.yaml")


class SimGraphTest(unittest.TestCase):
    def test_named_objects_are_avoided(self):
        lock = threading.Lock()
        done, counts, contacts = [], [], []

        def on_operator(msg):
            data = json.loads(msg.data)
            if data["state"] == "done":
                with lock:
                    done.append(data)

        def on_status(msg):
            with lock:
                counts.append(msg.obstacle_count)

        def on_contacts(msg):
            with lock:
                contacts.append(json.loads(msg.data)["collisions"])

        rospy.Subscriber("/sim/operator", String, on_operator)
        rospy.Subscriber("/safe_teleop/controller_status", ControllerStatus, on_status)
        rospy.Subscriber("/sim/contacts", String, on_contacts)
        deadline = time.monotonic() + 120.0
        while time.monotonic() < deadline and not rospy.is_shutdown():
            with lock:
                if done:
                    break
            time.sleep(0.2)
        with lock:
            self.assertTrue(done, "the replayed operator never finished")
            # what the scene names, plus the support surface (support_surface_node)
            scene = load_scene(rospy.get_param("~scene", SCENE))
            n = len(scene.meta["named"]) + 1
            self.assertGreaterEqual(max(counts or [0]), n, "the bridge never held %d obstacles "
                                    "(the named ones and the support surface)" % n)
            self.assertFalse(done[0]["collided"], done[0])
            self.assertGreater(done[0]["min_clearance_m"], 0.0)
            self.assertEqual(max(contacts or [1]), 0)


if __name__ == "__main__":
    rospy.init_node("test_sim_graph")
    rostest.rosrun("safe_teleop", "sim_graph", SimGraphTest, sys.argv)
