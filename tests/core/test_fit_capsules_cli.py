"""fit-capsules on any URDF, cached by the URDF's hash, from /robot_description of a real
master, loaded for the bridge with --set-param; coverage of each link's collision mesh."""

import json
import os
import subprocess
import sys
import xmlrpc.client

import pytest
from rosmaster_fixture import master  # noqa: F401 - a real rosmaster fixture

from safe_teleop import capsules, robot_model


def cli(*args, env=None):
    proc = subprocess.run([sys.executable, "-m", "safe_teleop.cli", "fit-capsules", "--json",
                           *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True, env=env, timeout=300)
    return proc.returncode, proc.stdout, proc.stderr


def test_any_urdf_file_is_fitted_and_covered(tmp_path):
    ur5 = robot_model.share_dir() / "example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"
    rc, out, err = cli("--urdf", str(ur5), "--cache", str(tmp_path), "--coverage")
    assert rc == 0, err
    result = json.loads(out)
    links = {c["link"] for c in result["capsules"]}
    assert {"shoulder_link", "upper_arm_link", "forearm_link"} <= links
    assert result["min_inside"] == 1.0 and not result["cached"]
    # The second run is the cache file named by the URDF's hash.
    rc, out2, _ = cli("--urdf", str(ur5), "--cache", str(tmp_path))
    assert rc == 0 and json.loads(out2)["cached"] is True
    assert json.loads(out2)["cache"] == result["cache"]


def test_coverage_is_reported_per_link_and_drops_for_a_shrunk_capsule():
    text = robot_model.urdf_text(uri_style="path", source="wheel")
    caps = capsules.load_capsules(
        robot_model.Path(__file__).resolve().parents[2]
        / "catkin_ws/src/safe_teleop/config/capsules.yaml")
    full = capsules.coverage(text, caps, links=["arm_left_4_link", "hand_left_safety_box"])
    assert all(v["inside"] == 1.0 for v in full.values())
    shrunk = [dict(c, radius=c["radius"] * 0.5) if c["link"] == "arm_left_4_link" else c
              for c in caps]
    cut = capsules.coverage(text, shrunk, links=["arm_left_4_link"])["arm_left_4_link"]
    assert cut["inside"] < 1.0 and cut["max_outside_m"] > 0.005


def test_from_param_fits_the_masters_description_and_sets_the_bridges_param(master, tmp_path):  # noqa: F811
    proxy = xmlrpc.client.ServerProxy(master)
    text = robot_model.urdf_text(uri_style="package", source="wheel")
    proxy.setParam("/t", "/robot_description", text)
    env = dict(os.environ, ROS_MASTER_URI=master)
    rc, out, err = cli("--from-param", "--cache", str(tmp_path), "--set-param",
                       "/safe_teleop_bridge", env=env)
    assert rc == 0, err
    result = json.loads(out)
    assert result["urdf"] == "/robot_description" and result["count"] >= 20
    code, _, value = proxy.getParam("/t", "/safe_teleop_bridge/capsules")
    assert code == 1 and [c["name"] for c in value] == [c["name"] for c in result["capsules"]]


def test_bad_arguments_exit_2(tmp_path):
    rc, _, err = cli("--cache", str(tmp_path))
    assert rc == 2 and "exactly one" in err
    rc, _, err = cli("--urdf", str(tmp_path / "missing.urdf"))
    assert rc == 2 and "not found" in err


@pytest.mark.parametrize("bad", ["<robot", "<robot name='x'/>"])
def test_garbage_urdf_is_a_clear_error(tmp_path, bad):
    path = tmp_path / "bad.urdf"
    path.write_text(bad)
    rc, _, err = cli("--urdf", str(path), "--cache", str(tmp_path))
    assert rc == 2 and err.strip()
