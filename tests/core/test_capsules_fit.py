"""fit-capsules: every capsule contains its link's collision mesh; the committed YAML is current."""

import json
import subprocess
import sys

import numpy as np
import pytest

from safe_teleop import capsules, robot_model
from safe_teleop import controller as C
from safe_teleop.errors import BadInput


@pytest.fixture(scope="module")
def fits_and_meshes():
    text = robot_model.urdf_text(uri_style="path")
    return capsules.fit_urdf(text), capsules.collision_elements(text)


def test_each_capsule_contains_its_mesh(fits_and_meshes):
    fits, elements = fits_and_meshes
    assert len(fits) >= 20
    for fit in fits:
        index = int(fit.name.rsplit("_", 1)[1]) if fit.name != fit.link else 0
        points = elements[fit.link][index]
        d = capsules.point_segment_distances(points, np.array(fit.p0), np.array(fit.p1))
        assert np.all(d <= fit.radius + 1e-9), fit.name
        assert fit.radius > 0


def test_committed_capsules_contain_their_meshes(fits_and_meshes):
    _, elements = fits_and_meshes
    committed = capsules.load_capsules(C.CAPSULES_YAML)
    assert len(committed) >= 20
    for cap in committed:
        index = int(cap["name"].rsplit("_", 1)[1]) if cap["name"] != cap["link"] else 0
        points = elements[cap["link"]][index]
        d = capsules.point_segment_distances(points, np.array(cap["p0"]), np.array(cap["p1"]))
        assert np.all(d <= cap["radius"]), cap["name"]


def test_capsule_is_tight_for_a_known_box():
    box = np.array([[x, y, z] for x in (-0.5, 0.5) for y in (-0.05, 0.05) for z in (-0.05, 0.05)])
    p0, p1, radius = capsules.fit_capsule(box)
    assert radius == pytest.approx(np.hypot(0.05, 0.05), abs=1e-6)
    assert np.all(capsules.point_segment_distances(box, p0, p1) <= radius + 1e-9)
    assert np.linalg.norm(p1 - p0) < 1.0


def test_committed_yaml_matches_a_fresh_fit(tmp_path, fits_and_meshes):
    out = tmp_path / "capsules.yaml"
    cmd = [sys.executable, "-m", "safe_teleop.cli", "fit-capsules", str(robot_model.urdf_path()),
           "--out", str(out), "--json"]
    result = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
    assert result["count"] == len(fits_and_meshes[0])
    assert capsules.load_capsules(out) == capsules.load_capsules(C.CAPSULES_YAML)


def test_bad_inputs(tmp_path):
    with pytest.raises(BadInput):
        capsules.fit_capsule(np.zeros((0, 3)))
    with pytest.raises(BadInput):
        capsules.fit_capsule(np.full((4, 3), np.nan))
    bad = tmp_path / "bad.yaml"
    bad.write_text("capsules: [{name: a, link: b, p0: [0, 0], p1: [0, 0, 1], radius: 0.1}]")
    with pytest.raises(BadInput, match="3-vectors"):
        capsules.load_capsules(bad)
    bad.write_text("nothing: here")
    with pytest.raises(BadInput, match="capsules"):
        capsules.load_capsules(bad)
    cmd = [sys.executable, "-m", "safe_teleop.cli", "fit-capsules", str(tmp_path / "no.urdf"),
           "--out", str(tmp_path / "o.yaml")]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 2 and "not found" in proc.stderr
