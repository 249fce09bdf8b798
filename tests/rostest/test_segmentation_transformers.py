#!/usr/bin/env python3
"""rostest: segmentation_node on the transformers backend (tiny random Grounding DINO + SAM).

Same camera harness as test_segmentation.py; the models are random, so the test checks that a
command goes through detection, SAM and the cloud and comes back as a SegmentedObjectArray whose
points are points of the published cloud, with every phrase either found or not_found.
"""

import sys

import numpy as np
import rospy
import rostest
from test_segmentation import FRAME, CameraHarness, cloud_points


class TransformersNodeTest(CameraHarness):
    def test_command_goes_through_detector_and_sam(self):
        phrases = ["red cylinder", "yellow box", "blue ball"]
        deadline = rospy.get_time() + 60.0
        status = None
        while rospy.get_time() < deadline:
            res = self.command(phrases, timeout_s=60.0)
            status = self.status_for(phrases)
            if "error" not in status:
                break
            rospy.sleep(0.5)   # no synchronized frame yet
        self.assertNotIn("error", status)
        self.assertEqual(status["backend"], "transformers")
        found = [o.phrase for o in res.objects]
        self.assertEqual(sorted(found + list(res.not_found)), sorted(phrases))
        self.assertEqual(res.header.frame_id, FRAME)
        valid = self.frame.cloud[np.all(np.isfinite(self.frame.cloud), axis=2)]
        published = {row.tobytes() for row in np.ascontiguousarray(valid, dtype="<f4")}
        for obj in res.objects:
            pts = cloud_points(obj.cloud)
            self.assertGreater(pts.shape[0], 0)
            self.assertTrue(0.0 < obj.score <= 1.0)
            self.assertEqual(obj.cloud.header.frame_id, FRAME)
            # every point is one of the published cloud's valid points, bit for bit
            self.assertTrue(all(row.tobytes() in published for row in pts))
        # thresholds are 0, so every phrase got a box: a phrase not found is one whose random
        # box fell where the cloud has no valid point, and the status says so
        for phrase in res.not_found:
            self.assertTrue(any(repr(phrase) in n and "valid 3-D points" in n
                                for n in status["notes"]), status)

if __name__ == "__main__":
    rospy.init_node("test_segmentation_transformers")
    rostest.rosrun("safe_teleop", "segmentation_transformers", TransformersNodeTest, sys.argv)
