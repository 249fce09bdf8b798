"""safe_teleop.ros_master and its two readers on a real rosmaster: robot_profile.master_param
raises without a master, robot_model.param_from_master answers None and caches."""

import pytest
from rosmaster_fixture import _free_port, master  # noqa: F401 - fixture

from safe_teleop import robot_model, robot_profile, ros_master
from safe_teleop.errors import BadInput


def test_set_and_get_on_a_real_master(master):  # noqa: F811
    ros_master.set_param("/house_test/value", {"a": [1, 2]}, "/test")
    assert ros_master.get_param("/house_test/value", "/test") == (True, {"a": [1, 2]})
    assert ros_master.get_param("/house_test/unset", "/test") == (False, None)
    assert robot_profile.master_param("/house_test/value") == {"a": [1, 2]}
    assert robot_profile.master_param("/house_test/unset") is None


def test_param_from_master_is_lenient_and_caches(master):  # noqa: F811
    ros_master.set_param("/house_test/text", "<robot/>", "/test")
    assert robot_model.param_from_master("/house_test/text") == "<robot/>"
    ros_master.set_param("/house_test/text", "<robot name='b'/>", "/test")
    assert robot_model.param_from_master("/house_test/text") == "<robot/>"   # cached
    assert robot_model.param_from_master("/house_test/text", cached=False) == "<robot name='b'/>"
    ros_master.set_param("/house_test/number", 3, "/test")
    assert robot_model.param_from_master("/house_test/number") is None   # not a string


@pytest.mark.parametrize("uri, match", [(None, "not set"),
                                        ("http://127.0.0.1:%d/", "no ROS master at")])
def test_without_a_master_one_raises_the_other_answers_none(monkeypatch, uri, match):
    robot_model._MASTER_CACHE.clear()
    if uri is None:
        monkeypatch.delenv("ROS_MASTER_URI", raising=False)
    else:
        monkeypatch.setenv("ROS_MASTER_URI", uri % _free_port())
    with pytest.raises(BadInput, match=match):
        robot_profile.master_param("/anything", timeout_s=0.5)
    with pytest.raises(BadInput, match=match):
        ros_master.set_param("/anything", 1, "/test", timeout_s=0.5)
    assert robot_model.param_from_master("/anything", timeout_s=0.5) is None
    robot_model._MASTER_CACHE.clear()
