"""Where the URDF comes from: SAFE_TELEOP_URDF, else /robot_description on a real ROS master,
else the example-robot-data wheel; package:// and file:// URIs resolved per consumer."""

import os
import time
import xmlrpc.client

import pytest
from rosmaster_fixture import _free_port, master  # noqa: F401 - fixture

from safe_teleop import robot_model
from safe_teleop.errors import BadInput

MINI = """<robot name="mini">
  <link name="base_footprint"/>
  <link name="body"><collision><geometry>
    <mesh filename="package://example-robot-data/robots/tiago_description/meshes/torso/torso_fix.stl"/>
  </geometry></collision></link>
  <joint name="j" type="revolute"><parent link="base_footprint"/><child link="body"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
</robot>"""


def test_robot_description_on_the_master_wins(master):  # noqa: F811
    xmlrpc.client.ServerProxy(master).setParam("/t", "/robot_description", MINI)
    where, text = robot_model.urdf_source()
    assert where == "/robot_description" and text == MINI
    assert [j.name for j in robot_model.joint_limits_from_urdf(robot_model.urdf_text())] == ["j"]
    path_text = robot_model.urdf_text(uri_style="path")
    mesh = path_text.split('filename="')[1].split('"')[0]
    assert os.path.isfile(mesh), mesh
    assert robot_model.urdf_text(uri_style="file").count("file://") == 1
    assert robot_model.urdf_path().read_text() == MINI
    # the wheel is still there when asked for (what scripts/robot_description prints)
    assert robot_model.urdf_source(source="wheel")[0] == "example-robot-data"


def test_unset_parameter_falls_back_to_the_wheel(master):  # noqa: F811
    where, text = robot_model.urdf_source()
    assert where == "example-robot-data" and 'name="tiago_dual"' in text
    with pytest.raises(BadInput, match="robot_description is not set"):
        robot_model.urdf_source(source="param")


def test_no_master_falls_back_to_the_wheel(monkeypatch):
    monkeypatch.setenv("ROS_MASTER_URI", "http://127.0.0.1:%d/" % _free_port())
    monkeypatch.delenv("SAFE_TELEOP_URDF", raising=False)
    robot_model._MASTER_CACHE.clear()
    start = time.monotonic()
    assert robot_model.urdf_source()[0] == "example-robot-data"
    assert time.monotonic() - start < 2.0


def test_env_file_wins_over_everything(master, tmp_path, monkeypatch):  # noqa: F811
    xmlrpc.client.ServerProxy(master).setParam("/t", "/robot_description", MINI)
    path = tmp_path / "lab.urdf"
    path.write_text(MINI.replace('name="mini"', 'name="lab"'))
    monkeypatch.setenv("SAFE_TELEOP_URDF", str(path))
    assert robot_model.urdf_source() == ("SAFE_TELEOP_URDF", path.read_text())


def test_unknown_ros_package_uri_is_left_alone():
    text = '<mesh filename="package://no_such_package_xyz/m.stl"/>'
    assert robot_model.resolve_uris(text, "path") == text
    with pytest.raises(BadInput):
        robot_model.resolve_uris(text, "bogus")
