"""The robot's own URDF: profiles, capsules and self-collision pairs on a URDF variant.

The variant (``robot_variant``) is the TIAGo++ with its hand links named as a PAL-gripper
URDF names them (``gripper_*``). Expected from the intent: the PAL-gripper profile fits it and
the Hey5 profile does not (and the reverse on the shipped URDF), every missing link is named;
the pair list generated from the running robot's /robot_description is made of that robot's
capsule names; the shipped (Hey5) list is refused on it, naming the names that match nothing.
Real rosmaster (XML-RPC), real CLI processes, the real pair generator.
"""

import json
import os
import subprocess
import sys
import xmlrpc.client
from pathlib import Path

import pytest
import yaml

from safe_teleop import robot_model, robot_profile
from safe_teleop.errors import BadInput
from tests.integration.robot_variant import gripper_variant

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "core"))
from rosmaster_fixture import master  # noqa: E402,F401 - a real rosmaster fixture

HEY5 = robot_profile.load_profile(robot_profile.profile_file("hey5"))
PAL = robot_profile.load_profile(robot_profile.profile_file("pal-gripper"))
CLI = [sys.executable, "-m", "safe_teleop.cli"]


def test_each_profile_fits_its_urdf_and_names_what_the_other_lacks():
    shipped = robot_model.wheel_urdf_path().read_text()
    variant = gripper_variant()
    assert robot_profile.mismatch(HEY5, shipped) == {"links": [], "joints": []}
    assert robot_profile.mismatch(PAL, variant) == {"links": [], "joints": []}
    assert robot_profile.mismatch(PAL, shipped)["links"] == ["gripper_left_grasping_frame",
                                                             "gripper_right_grasping_frame"]
    with pytest.raises(BadInput) as err:
        robot_profile.require_match(HEY5, variant, "robot.yaml", "variant.urdf")
    text = str(err.value)
    assert "hand_left_grasping_frame" in text and "hand_right_grasping_frame" in text
    assert "robot_pal_gripper.yaml" in text  # what to load instead
    # a controller joint the URDF lacks is named too
    broken = dict(HEY5, controllers={"torso_controller": ["torso_lift_joint", "no_such_joint"]})
    assert robot_profile.mismatch(broken, shipped)["joints"] == ["no_such_joint"]


def _set(uri: str, name: str, value) -> None:
    code, msg, _ = xmlrpc.client.ServerProxy(uri).setParam("/test", name, value)
    assert code == 1, msg


def _cli(args, home: Path):
    env = dict(os.environ, HOME=str(home))
    return subprocess.run(CLI + args, capture_output=True, universal_newlines=True, env=env,
                          timeout=900)


def test_profile_mismatch_stops_the_recipe_steps_naming_the_links(master, tmp_path):  # noqa: F811
    _set(master, "/robot_description", gripper_variant())
    _set(master, "/safe_teleop/robot", HEY5)
    for cmd in (["fit-capsules", "--from-param", "--cache", str(tmp_path / "c")],
                ["generate-pairs", "--from-param", "--cache", str(tmp_path / "p")]):
        proc = _cli(cmd, tmp_path)
        assert proc.returncode == 2, proc.stderr
        assert "missing links hand_left_grasping_frame, hand_right_grasping_frame" in proc.stderr
    assert not (tmp_path / "p").exists()  # nothing generated


def test_robot_bridge_stops_before_the_bridge_on_a_mismatch(master, monkeypatch, capsys):  # noqa: F811
    from safe_teleop import robot_bridge

    _set(master, "/robot_description", gripper_variant())
    _set(master, "/safe_teleop/robot", HEY5)
    execs = []
    monkeypatch.setattr(robot_bridge.os, "execvp", lambda *a: execs.append(a))
    with pytest.raises(SystemExit) as done:
        robot_bridge.main(["__name:=safe_teleop_bridge", "__log:=/tmp/x.log"])
    assert done.value.code == 2 and execs == []
    err = capsys.readouterr().err
    assert "missing links hand_left_grasping_frame, hand_right_grasping_frame" in err
    code, _, _ = xmlrpc.client.ServerProxy(master).getParam(
        "/test", "/safe_teleop_bridge/controller/left_ee_link")
    assert code != 1  # nothing set
    assert robot_bridge.node_namespace(["__name:=my_bridge"]) == "/my_bridge"
    with pytest.raises(BadInput):
        robot_bridge.node_namespace(["__name:=ns/bridge"])


@pytest.mark.slow  # the pair generator: about 20 CPU seconds
def test_generate_pairs_from_param_on_the_variant(master, tmp_path):  # noqa: F811
    _set(master, "/robot_description", gripper_variant())
    _set(master, "/safe_teleop/robot", PAL)
    fit = _cli(["fit-capsules", "--from-param", "--set-param", "/safe_teleop_bridge",
                "--cache", str(tmp_path / "c"), "--json"], tmp_path)
    assert fit.returncode == 0, fit.stderr
    # the shipped Hey5 list is refused on the variant's capsules, naming what matches nothing
    shipped = robot_profile.CONFIG / "collision_pairs.yaml"
    used = _cli(["generate-pairs", "--from-param", "--set-param", "/safe_teleop_bridge",
                 "--use", str(shipped)], tmp_path)
    assert used.returncode == 2, used.stderr
    assert "hand_left_safety_box" in used.stderr and "match no capsule" in used.stderr
    # few samples and the hull certificate (cheaper than the mesh one): what is checked here is
    # the glue (names, cache, parameters), not the pair rule; the recipe test runs the default
    gen = ["generate-pairs", "--from-param", "--set-param", "/safe_teleop_bridge", "--samples",
           "60", "--clearance-geometry", "hull", "--cache", str(tmp_path / "p"), "--json"]
    first = _cli(gen, tmp_path)
    assert first.returncode == 0, first.stderr
    out = json.loads(first.stdout)
    assert out["cached"] is False and out["ee_links"] == ["gripper_left_grasping_frame",
                                                          "gripper_right_grasping_frame"]
    assert out["capsules"] == "/safe_teleop_bridge/capsules"
    code, _, param = xmlrpc.client.ServerProxy(master).getParam(
        "/test", "/safe_teleop_bridge/collision_pairs")
    assert code == 1 and param["exclude"] == [] and len(param["pairs"]) == out["kept"] > 100
    names = {n for pair in param["pairs"] for n in pair}
    assert {"gripper_left_safety_box", "gripper_right_safety_box"} <= names
    assert not any(n.startswith("hand_") for n in names)
    caps = {c["name"] for c in xmlrpc.client.ServerProxy(master).getParam(
        "/test", "/safe_teleop_bridge/capsules")[2]}
    assert names <= caps
    # the second run is the cached list (same URDF, capsules, settings)
    second = _cli(gen, tmp_path)
    assert second.returncode == 0 and json.loads(second.stdout)["cached"] is True
    assert json.loads(second.stdout)["source"] == out["source"]
    # --use of the robot's own list is accepted
    mine = tmp_path / "mine.yaml"
    mine.write_text(yaml.safe_dump({"pairs": param["pairs"][:5], "exclude": []}))
    ok = _cli(["generate-pairs", "--from-param", "--set-param", "/safe_teleop_bridge", "--use",
               str(mine), "--json"], tmp_path)
    assert ok.returncode == 0, ok.stderr
    assert json.loads(ok.stdout)["kept"] == 5
