#!/usr/bin/env python3
"""rostest: tracking loss in vr_node: the lost arm disengages and waits for a fresh press, the
other arm goes on, every reference stays finite and on time."""

import json
import math
import sys
import unittest

import numpy as np
import rospy
import rostest
from std_msgs.msg import String
from test_vr_replay import TOOL, Recorder, pos, publish_tools


def engagements(flags):
    return [i for i in range(1, len(flags)) if flags[i] and not flags[i - 1]]


class VrTrackingLossTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.events = []
        rospy.Subscriber("/safe_teleop/vr/events", String,
                         lambda m: cls.events.append(json.loads(m.data)), queue_size=100)
        cls.rec = Recorder()
        rospy.sleep(0.5)
        cls.br = publish_tools()
        rospy.sleep(9.0)

    def test_only_the_right_arm_is_lost(self):
        lost = [e for e in self.events if e["kind"] == "tracking_lost" and e["t"] < 8.0]
        self.assertGreaterEqual(len(lost), 2)
        self.assertEqual({e["arm"] for e in lost}, {"right"})
        self.assertIn("invalid", lost[0]["message"])
        self.assertIn("jumped", lost[1]["message"])

    def test_references_stay_finite_and_on_time(self):
        for arm, msgs in self.rec.refs.items():
            span = (msgs[-1].header.stamp - msgs[0].header.stamp).to_sec()
            self.assertGreaterEqual((len(msgs) - 1) / span, 90.0, arm)
            for m in msgs:
                self.assertTrue(all(math.isfinite(v) for v in pos(m)), arm)

    def test_lost_arm_waits_for_a_fresh_press_and_restarts_from_tf(self):
        left = [m.engaged for m in self.rec.refs["left"]]
        right = [m.engaged for m in self.rec.refs["right"]]
        # both engage at 1 s and again at the fresh press at 4 s (after the loss at 3.2 s the
        # right clutch stayed held until 3.6 s: no engagement in between)
        self.assertEqual(len(engagements(left)), 2)
        self.assertEqual(len(engagements(right)), 2)
        # the jump at 4.4 s ends the right arm's second engagement although its clutch stays
        # held until 7 s: about 3 s of references less than the left arm
        self.assertLess(sum(right), sum(left) - 200)
        for i in engagements(right):
            jump = np.linalg.norm(pos(self.rec.refs["right"][i]) - TOOL["right"][0])
            self.assertLess(jump, 1e-3)


if __name__ == "__main__":
    rospy.init_node("test_vr_tracking_loss")
    rostest.rosrun("safe_teleop", "vr_tracking_loss", VrTrackingLossTest, sys.argv)
