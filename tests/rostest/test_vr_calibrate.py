#!/usr/bin/env python3
"""rostest: vr_calibrate (replay backend, no tf) writes the workspace box of the sweep.

Without tf the engagements start from the home poses, as in the offline core run, so the box
must equal the one fitted offline to the same stream.
"""

import os
import sys
import time
import unittest

import numpy as np
import rospy
import rostest

from safe_teleop.vr.backends.replay_backend import read_csv
from safe_teleop.vr.buttons import load_mapping
from safe_teleop.vr.calibration import Calibrator
from safe_teleop.vr.core import VrCore
from safe_teleop.vr.offline import run_stream
from safe_teleop.vr.params import VrParams
from safe_teleop.vr.workspace import load_box


class VrCalibrateTest(unittest.TestCase):
    def test_writes_the_box_of_the_sweep(self):
        raw = rospy.get_param("/vr_calibrate")
        out = raw["out"]
        deadline = time.time() + 60.0
        while time.time() < deadline and not os.path.isfile(out):
            time.sleep(0.2)
        self.assertTrue(os.path.isfile(out), "vr_calibrate wrote no %s" % out)
        time.sleep(0.5)  # let the writer finish
        box = load_box(out)
        params = VrParams.from_dict({k: v for k, v in raw.items()
                                     if k not in ("duration_s", "out", "padding_m")})
        mapping = load_mapping(params.mapping or None)
        result = run_stream(VrCore(params, mapping), read_csv(params.replay.file, mapping))
        cal = Calibrator(params.world_frame)
        for refs in result["references"].values():
            cal.points.extend(np.array(r["pose"][:3]) for r in refs if r["engaged"])
        expected = cal.fit()
        np.testing.assert_allclose(box.lo, expected.lo, atol=1e-9)
        np.testing.assert_allclose(box.hi, expected.hi, atol=1e-9)
        self.assertEqual(box.frame, "world")
        self.assertGreater(box.samples, 500)


if __name__ == "__main__":
    if os.path.exists("/tmp/safe_teleop_vr_calibrate_test.yaml"):
        os.remove("/tmp/safe_teleop_vr_calibrate_test.yaml")
    rospy.init_node("test_vr_calibrate")
    rostest.rosrun("safe_teleop", "vr_calibrate_test", VrCalibrateTest, sys.argv)
