"""The TIAGo++ description: found, URIs resolved per consumer, limits agree across loaders."""

from pathlib import Path

import pytest

from safe_teleop import model_check, robot_model
from safe_teleop.errors import BadInput

ARM_JOINTS = ["arm_%s_%d_joint" % (side, i) for side in ("left", "right") for i in range(1, 8)]


@pytest.fixture(scope="module")
def reference():
    text = robot_model.urdf_path().read_text()
    return {j.name: j for j in robot_model.joint_limits_from_urdf(text)}


@pytest.fixture(scope="module")
def path_urdf(tmp_path_factory):
    return robot_model.write_urdf(tmp_path_factory.mktemp("urdf") / "tiago_dual.urdf",
                                  uri_style="path")


def test_urdf_found_in_wheel():
    path = robot_model.urdf_path()
    assert path.name == "tiago_dual.urdf"
    assert "example-robot-data" in str(path)


@pytest.mark.parametrize("style", ["file", "path"])
def test_mesh_uris_resolve_to_existing_files(style):
    text = robot_model.urdf_text(uri_style=style)
    assert robot_model.PACKAGE_URI_PREFIX not in text
    import re

    files = re.findall(r'filename="([^"]+\.(?:stl|dae|STL|DAE))"', text)
    assert len(files) > 100
    for uri in files:
        local = uri[len("file://"):] if style == "file" else uri
        assert Path(local).is_file(), uri


def test_package_style_is_unchanged():
    assert robot_model.urdf_text(uri_style="package") == robot_model.urdf_path().read_text()


def test_bad_uri_style_and_override(monkeypatch, tmp_path):
    with pytest.raises(BadInput):
        robot_model.urdf_text(uri_style="http")
    monkeypatch.setenv("SAFE_TELEOP_URDF", str(tmp_path / "missing.urdf"))
    with pytest.raises(BadInput, match="SAFE_TELEOP_URDF"):
        robot_model.urdf_path()


def test_malformed_urdf_is_bad_input():
    with pytest.raises(BadInput, match="not valid XML"):
        robot_model.joint_limits_from_urdf("<robot><joint")
    with pytest.raises(BadInput, match="no <limit>"):
        robot_model.joint_limits_from_urdf(
            '<robot name="r"><joint name="j" type="revolute"/></robot>')


def test_arm_joints_are_bounded_revolute(reference):
    for name in ARM_JOINTS + ["torso_lift_joint", "head_1_joint", "head_2_joint"]:
        joint = reference[name]
        assert joint.lower < joint.upper, name
        assert joint.velocity > 0, name
    assert reference["torso_lift_joint"].type == "prismatic"


@pytest.mark.parametrize("loader", ["pinocchio", "pybullet", "urdfdom"])
def test_loaders_agree_with_the_urdf(loader, reference, path_urdf):
    if loader == "pinocchio":
        loaded = model_check.limits_pinocchio(path_urdf)
    elif loader == "pybullet":
        loaded = model_check.limits_pybullet(path_urdf)
    else:
        loaded = model_check.limits_urdfdom(robot_model.urdf_path().read_text())
    assert model_check.compare(reference, loaded, loader) == []
    assert len(loaded) == len(reference) == 101
    for name in ARM_JOINTS:  # the joints the controller drives, field by field
        assert loaded[name].lower == pytest.approx(reference[name].lower, abs=1e-12)
        assert loaded[name].upper == pytest.approx(reference[name].upper, abs=1e-12)
        assert loaded[name].velocity == pytest.approx(reference[name].velocity, abs=1e-12)


def test_compare_reports_disagreements(reference):
    changed = dict(reference)
    j = reference["arm_left_1_joint"]
    changed["arm_left_1_joint"] = robot_model.JointLimit(j.name, j.type, j.lower, j.upper + 0.1,
                                                         j.velocity, j.effort)
    del changed["head_1_joint"]
    problems = model_check.compare(reference, changed, "x")
    assert any("head_1_joint" in p for p in problems)
    assert any("arm_left_1_joint.upper" in p for p in problems)


def test_urdfdom_rejects_garbage():
    import safe_teleop_core

    with pytest.raises(ValueError):
        safe_teleop_core.joint_limits_from_urdf("not xml")
