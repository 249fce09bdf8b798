#!/usr/bin/env python3
"""rostest: sim_node's replayed operator publishes the scene's references, grippers and speech."""

import json
import sys
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
from std_msgs.msg import Bool, String

from safe_teleop.sim.scenes.scene import load_scene
from safe_teleop_msgs.msg import CartesianReference


class OperatorReplayTest(unittest.TestCase):
    def test_replayed_operator(self):
        scene = load_scene(rospy.get_param("~scene"))
        side = scene.task.arm
        refs, transcripts, grippers, status = [], [], [], []
        lock = threading.Lock()

        def keep(store):
            def cb(msg):
                with lock:
                    store.append((time.monotonic(), msg))
            return cb

        rospy.Subscriber("/safe_teleop/%s/reference" % side, CartesianReference, keep(refs))
        rospy.Subscriber("/safe_teleop/transcript", String, keep(transcripts))
        rospy.Subscriber("/safe_teleop/%s/gripper" % side, Bool, keep(grippers))
        rospy.Subscriber("/sim/operator", String, keep(status))
        deadline = time.monotonic() + 80.0
        while time.monotonic() < deadline and not rospy.is_shutdown():
            with lock:
                if any(json.loads(m.data)["state"] == "done" for _, m in status):
                    break
            time.sleep(0.2)
        with lock:
            states = [json.loads(m.data)["state"] for _, m in status]
            self.assertIn("done", states)
            self.assertGreater(len(refs), 100)
            times = np.array([t for t, _ in refs])
            rate = (len(times) - 1) / (times[-1] - times[0])
            self.assertGreater(rate, 0.6 * scene.operator.rate_hz)
            msgs = [m for _, m in refs]
            self.assertTrue(all(m.arm == side and m.header.frame_id == "world" for m in msgs))
            first = np.array([msgs[0].pose.position.x, msgs[0].pose.position.y,
                              msgs[0].pose.position.z])
            np.testing.assert_allclose(first, scene.operator.track(side)[0].pose[:3], atol=0.02)
            last = np.array([msgs[-1].pose.position.x, msgs[-1].pose.position.y,
                             msgs[-1].pose.position.z])
            np.testing.assert_allclose(last, scene.operator.track(side)[-1].pose[:3], atol=0.01)
            self.assertEqual([m.data for _, m in transcripts], [s.text for s in scene.speech])
            self.assertEqual([m.data for _, m in grippers], [False, True, False])
        objects = rospy.get_param("/safe_teleop/objects")
        self.assertEqual(sorted(o["name"] for o in objects), sorted(o.name for o in scene.objects))


if __name__ == "__main__":
    rospy.init_node("test_sim_operator")
    rostest.rosrun("safe_teleop", "sim_operator", OperatorReplayTest, sys.argv)
