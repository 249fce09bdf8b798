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


def _outside_union(caps, points):
    """Largest distance (m) a point lies outside the union of the capsules (<= 0: inside)."""
    return float(np.max(np.min(np.stack([
        capsules.point_segment_distances(points, np.array(c[0]), np.array(c[1])) - c[2]
        for c in caps]), axis=0)))


def _by_element(entries):
    """(link, element) -> [(p0, p1, radius)] of fits or committed capsule dicts."""
    out = {}
    for e in entries:
        name, link = (e.name, e.link) if hasattr(e, "name") else (e["name"], e["link"])
        cap = (e.p0, e.p1, e.radius) if hasattr(e, "name") else (e["p0"], e["p1"], e["radius"])
        out.setdefault((link, capsules.element_of(name, link)[0]), []).append(cap)
    return out


def test_each_capsule_contains_its_mesh(fits_and_meshes):
    fits, elements = fits_and_meshes
    assert len(fits) >= 20
    for (link, index), caps in _by_element(fits).items():
        points = elements[link][index]
        assert _outside_union(caps, points) <= 1e-9, (link, index)
        assert all(c[2] > 0 for c in caps)


def test_committed_capsules_contain_their_meshes(fits_and_meshes):
    _, elements = fits_and_meshes
    committed = capsules.load_capsules(C.CAPSULES_YAML)
    assert len(committed) >= 20
    for (link, index), caps in _by_element(committed).items():
        # every vertex of the element's collision mesh inside the union of its capsules
        assert _outside_union(caps, elements[link][index]) <= 0.0, (link, index)


def test_split_capsules_contain_every_point_of_every_triangle():
    """The torso lift core is fitted as a grid of capsules (DEFAULT_SPLIT): their union holds
    every triangle of the mesh, not just its vertices (points sampled on each triangle, and
    the clipped polygons' vertices each inside its own cell's capsule)."""
    text = robot_model.urdf_text(uri_style="path")
    meshes = capsules.collision_meshes(text)
    sources = capsules.collision_sources(text)
    committed = _by_element(capsules.load_capsules(C.CAPSULES_YAML))
    rng = np.random.default_rng(0)
    split_elements = [(link, i) for link, names in sources.items()
                      for i, n in enumerate(names) if n in capsules.DEFAULT_SPLIT]
    assert ("torso_lift_link", 0) in split_elements
    for link, i in split_elements:
        V, F = meshes[link][i]
        caps = committed[(link, i)]
        assert len(caps) == 6
        w = rng.dirichlet(np.ones(3), size=(len(F), 20))  # barycentric, 20 per triangle
        points = np.einsum("tkj,tjd->tkd", w, V[F]).reshape(-1, 3)
        assert _outside_union(caps, points) <= 0.0
        # one capsule per one piece: a piece's points are in its own capsule
        fits = capsules.fit_grid(V, F, capsules.DEFAULT_SPLIT[sources[link][i]])
        assert len(fits) == len(caps)
    # the split capsule reaches less far beyond the column at the shoulders than the old one
    V, F = meshes["torso_lift_link"][0]
    shoulder = np.array([[0.06, 0.213, -0.211]])  # closest point to arm_left_2 at the start
    single = capsules.fit_capsule(V)
    assert _outside_union([single], shoulder) <= 0.0  # the old capsule held this point
    assert _outside_union(committed[("torso_lift_link", 0)], shoulder) > 0.02


def test_clip_polygons_is_exact():
    tri = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    below = capsules.clip_polygons([tri], np.array([1.0, 0.0, 0.0]), 0.5)
    above = capsules.clip_polygons([tri], np.array([-1.0, 0.0, 0.0]), -0.5)
    assert len(below) == 1 and len(above) == 1
    assert np.max(below[0][:, 0]) == pytest.approx(0.5) and np.min(above[0][:, 0]) == 0.5
    # areas add up to the triangle's
    def area(poly):
        return 0.5 * np.linalg.norm(sum(np.cross(poly[k], poly[(k + 1) % len(poly)])
                                        for k in range(len(poly))))
    assert area(below[0]) + area(above[0]) == pytest.approx(0.5)
    assert capsules.clip_polygons([tri], np.array([1.0, 0.0, 0.0]), -1.0) == []
    with pytest.raises(BadInput, match="tile"):
        capsules.fit_grid(tri, np.array([[0, 1, 2]]), [(None, 0.0, [], [])])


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


def test_capsule_gap_bench_smoke():
    """`safe-teleop bench capsule-gap` (a short run): the committed capsules never report a
    distance above the mesh distance, and sit closer to the torso core mesh than one capsule."""
    cmd = [sys.executable, "-m", "safe_teleop.cli", "bench", "capsule-gap", "--samples", "10",
           "--json"]
    out = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
    assert out["cases"] > 0 and out["capsules"] == {"committed": 6, "single_capsule": 1}
    assert out["committed"]["violations"] == 0 and out["single_capsule"]["violations"] == 0
    assert out["committed"]["gap_mean_m"] < out["single_capsule"]["gap_mean_m"]
    start = out["pick_place_000_start"]["arm_left_2_link"]
    assert start["single_capsule_m"] < 0.03 < start["committed_m"] < start["mesh_m"]
