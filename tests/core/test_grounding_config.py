"""config/segmentation.yaml stays in step with the node's parameters and GroundingParams."""

from pathlib import Path

import pytest
import yaml

from safe_teleop.grounding import GroundingParams

CONFIG = Path(__file__).resolve().parents[2] / "catkin_ws/src/safe_teleop/config/segmentation.yaml"


def test_yaml_parses_into_the_params():
    doc = yaml.safe_load(CONFIG.read_text())
    params = GroundingParams.from_dict(doc["grounding"])
    assert params.backend == "pixels"            # the default: no weights, real pixels
    assert params.as_dict() == GroundingParams().as_dict()   # YAML == documented defaults


def test_yaml_node_keys_are_the_nodes_parameters():
    pytest.importorskip("rospy")
    pytest.importorskip("message_filters")
    from safe_teleop.nodes.segmentation_node import DEFAULTS, object_id

    doc = yaml.safe_load(CONFIG.read_text())
    node_keys = set(doc) - {"grounding"}
    assert node_keys == set(DEFAULTS) - {"objects"}
    for key in node_keys:
        assert doc[key] == DEFAULTS[key], key
    assert object_id("The Yellow box.") == "the_yellow_box"


def test_every_yaml_value_is_commented():
    for line in CONFIG.read_text().splitlines():
        if ":" in line and not line.lstrip().startswith("#") and not line.rstrip().endswith(":"):
            assert "#" in line, line
