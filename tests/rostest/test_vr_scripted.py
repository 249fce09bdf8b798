#!/usr/bin/env python3
"""rostest: vr_node with the scripted operator publishes engaged, moving references at rate."""

import sys
import unittest

import numpy as np
import rospy
import rostest

from safe_teleop.vr.params import VrParams
from safe_teleop_msgs.msg import CartesianReference


class VrScriptedTest(unittest.TestCase):
    def test_references_engage_from_home_and_move(self):
        msgs = {"left": [], "right": []}
        for arm in msgs:
            rospy.Subscriber("/safe_teleop/%s/reference" % arm, CartesianReference,
                             lambda m, a=arm: msgs[a].append(m), queue_size=1000)
        deadline = rospy.get_time() + 30.0
        while rospy.get_time() < deadline and not all(
                sum(m.engaged for m in v) > 200 for v in msgs.values()):
            rospy.sleep(0.1)
        params = VrParams.from_dict(rospy.get_param("/vr_node"))
        for arm, got in msgs.items():
            engaged = [m for m in got if m.engaged]
            self.assertGreater(len(engaged), 200, arm)
            span = (got[-1].header.stamp - got[0].header.stamp).to_sec()
            rate = (len(got) - 1) / span
            print("%s: %d references at %.1f Hz" % (arm, len(got), rate))
            self.assertGreaterEqual(rate, 90.0)
            p = np.array([[m.pose.position.x, m.pose.position.y, m.pose.position.z]
                          for m in engaged])
            self.assertTrue(np.all(np.isfinite(p)))
            self.assertGreater(np.ptp(p, axis=0).max(), 0.01)       # it moves
            # the test saw the engagement (the script starts after the node's tf wait), and
            # without tf it starts from the home pose
            self.assertFalse(got[0].engaged, "%s: the first reference is already engaged" % arm)
            first = engaged[0].pose.position
            np.testing.assert_allclose([first.x, first.y, first.z], params.home[arm][:3],
                                       atol=1e-3)


if __name__ == "__main__":
    rospy.init_node("test_vr_scripted")
    rostest.rosrun("safe_teleop", "vr_scripted", VrScriptedTest, sys.argv)
