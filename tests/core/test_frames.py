"""The shared world frame: private parameter, then /safe_teleop/world_frame, then world."""

import pytest

from safe_teleop import frames
from safe_teleop.errors import BadInput


def params(values):
    """A rospy.get_param stand-in over a dict of fully resolved names."""
    return lambda name, default=None: values.get(name, default)


def test_default_is_the_twins_world():
    assert frames.world_frame(params({})) == "world"


def test_global_parameter_is_shared():
    assert frames.world_frame(params({"/safe_teleop/world_frame": "odom"})) == "odom"


def test_private_parameter_wins_over_global():
    got = frames.world_frame(params({"/safe_teleop/world_frame": "odom", "~world_frame": "map"}))
    assert got == "map"


def test_leading_slash_is_stripped():
    assert frames.world_frame(params({"/safe_teleop/world_frame": "/odom"})) == "odom"


@pytest.mark.parametrize("bad", ["", "  ", "/", 3, None])
def test_bad_values_are_rejected(bad):
    with pytest.raises(BadInput, match="world_frame"):
        frames.world_frame(params({"/safe_teleop/world_frame": bad}))


def test_missing_frame_message_names_both_frames_and_a_fix():
    msg = frames.missing_frame_message("world", "base_footprint", "frame does not exist")
    assert "world -> base_footprint" in msg and "odom" in msg
    assert "mobile base" in frames.missing_frame_message("odom", "base_footprint")
