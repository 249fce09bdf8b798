#!/usr/bin/env python3
"""rostest: vr_node with the scripted operator publishes engaged, moving references at rate."""

import sys
import unittest

import numpy as np
import rospy
import rostest

from safe_teleop.vr.backends import make_backend
from safe_teleop.vr.buttons import load_mapping
from safe_teleop.vr.core import VrCore
from safe_teleop.vr.params import ARMS, VrParams
from safe_teleop.vr.workspace import load_box
from safe_teleop_msgs.msg import CartesianReference

# The node feeds every script sample due in a cycle to its core and then publishes the newest
# reference; script and node both run at rate_hz, so a cycle that wakes just after a sample
# boundary finds two samples due and its first engaged reference is one sample past the
# engagement (1.09 mm at this script's speed: seen under load). More than this many samples
# in one cycle is a node that fell behind.
MAX_SAMPLES_PER_CYCLE = 3


def script_references(params: VrParams, n_samples: int):
    """The engaged reference positions (world, m) the node's core makes from the script.

    Sample by sample as the node feeds them (no tf, so no end-effector pose), per arm.
    """
    mapping = load_mapping(params.mapping or None)
    core = VrCore(params, mapping, load_box(params.workspace) if params.workspace else None)
    operator = make_backend(params, mapping).operator
    out = {arm: [] for arm in ARMS}
    for k in range(n_samples):
        for arm in ARMS:
            core.update(operator.sample(arm, k / params.rate_hz), None)
        for arm, ref in core.references().items():
            if ref.engaged:
                out[arm].append(np.array(ref.position, dtype=float))
    return out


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
        # the script's first 3 s: it engages at 1 s
        expected = script_references(params, int(3.0 * params.rate_hz))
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
            # without tf the engagement starts from the home pose
            self.assertFalse(got[0].engaged, "%s: the first reference is already engaged" % arm)
            np.testing.assert_allclose(expected[arm][0], params.home[arm][:3], atol=1e-3)
            # the node's first engaged reference is the core's at the engagement sample or at
            # one of the next samples due in the same cycle (MAX_SAMPLES_PER_CYCLE)
            first = engaged[0].pose.position
            first = np.array([first.x, first.y, first.z])
            gaps = [float(np.linalg.norm(first - e))
                    for e in expected[arm][:MAX_SAMPLES_PER_CYCLE]]
            print("%s: first engaged reference %.2f mm from home; matches the script's sample "
                  "%d after the engagement" % (arm, 1e3 * np.linalg.norm(
                      first - np.asarray(params.home[arm][:3])), int(np.argmin(gaps))))
            self.assertLess(min(gaps), 1e-6, "%s: %s is none of the core's first %d engaged "
                            "references %s" % (arm, first, MAX_SAMPLES_PER_CYCLE,
                                               expected[arm][:MAX_SAMPLES_PER_CYCLE]))


if __name__ == "__main__":
    rospy.init_node("test_vr_scripted")
    rostest.rosrun("safe_teleop", "vr_scripted", VrScriptedTest, sys.argv)
