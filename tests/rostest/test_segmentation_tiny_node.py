#!/usr/bin/env python3
"""rostest helper: segmentation_node with the transformers backend on tiny random models.

Builds a tiny randomly initialised Grounding DINO + SAM (``grounding.tiny_models``, no download)
in a temporary directory, points ``~grounding/detector_model`` / ``mask_model`` at it, then runs
the real node. The detections are random: the test checks the plumbing, not perception.
"""

import shutil
import tempfile

import rospy

from safe_teleop.nodes.segmentation_node import SegmentationNode
from safe_teleop_eval.grounding.tiny_models import save_tiny_models


def main() -> None:
    rospy.init_node("segmentation_node")
    directory = tempfile.mkdtemp(prefix="tiny_grounding_")
    try:
        paths = save_tiny_models(directory)
        rospy.set_param("~grounding/detector_model", paths["detector"])
        rospy.set_param("~grounding/mask_model", paths["sam"])
        SegmentationNode()
        rospy.spin()
    finally:
        shutil.rmtree(directory, ignore_errors=True)


if __name__ == "__main__":
    main()
