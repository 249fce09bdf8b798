"""The oracle backend on a rendered pybullet scene: the points lie on the right object."""

import numpy as np
import pytest

from safe_teleop.errors import BadInput
from safe_teleop.grounding import GroundingParams, ground, make_backend, objects_from_config
from safe_teleop.grounding.phrases import match_score
from safe_teleop_eval.grounding.synthetic_scene import render_scene


@pytest.fixture(scope="module")
def frame():
    return render_scene()


def quat_matrix(q):
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def surface_distance(obj, points_world):
    """Unsigned distance (m) of world points to the true surface of the primitive ``obj``."""
    R = quat_matrix(obj.orientation)
    local = (points_world - np.asarray(obj.position)) @ R   # R^T (p - c), row-wise
    if obj.shape == "sphere":
        return np.abs(np.linalg.norm(local, axis=1) - obj.size[0])
    if obj.shape == "box":
        q = np.abs(local) - np.asarray(obj.size)
        outside = np.linalg.norm(np.maximum(q, 0.0), axis=1)
        inside = np.minimum(q.max(axis=1), 0.0)
        return np.abs(outside + inside)
    if obj.shape == "cylinder":
        r, half = obj.size[0], obj.size[1] / 2.0
        d = np.stack([np.linalg.norm(local[:, :2], axis=1) - r, np.abs(local[:, 2]) - half], 1)
        outside = np.linalg.norm(np.maximum(d, 0.0), axis=1)
        inside = np.minimum(d.max(axis=1), 0.0)
        return np.abs(outside + inside)
    raise AssertionError(obj.shape)


def to_world(frame, points_camera):
    T = frame.T_world_camera
    return points_camera @ T[:3, :3].T + T[:3, 3]


@pytest.mark.parametrize("phrase,name", [
    ("ketchup", "ketchup"),              # canonical name
    ("the red sauce bottle", "ketchup"),  # description
    ("yellow box", "yellow box"),
    ("blue ball", "ball"),
])
def test_oracle_points_lie_on_the_named_object(frame, phrase, name):
    result = ground(frame.rgb, frame.cloud, [phrase], "oracle", segmentation=frame.segmentation,
                    objects=frame.object_table())
    assert result.backend == "oracle"
    assert result.not_found == []
    det = result.by_phrase(phrase)
    assert det.label == "oracle:" + name
    assert det.points.shape[0] > 300
    obj = next(o for o in frame.objects if o.name == name)
    d = surface_distance(obj, to_world(frame, det.points))
    assert np.mean(d <= 0.01) >= 0.95, "only %.1f%% within 1 cm" % (100 * np.mean(d <= 0.01))
    # and they are not on any other object: each is nearer its own surface than the others'
    for other in frame.objects:
        if other.name != name:
            assert np.median(surface_distance(other, to_world(frame, det.points))) > 0.02


def test_oracle_several_phrases_and_not_found(frame):
    phrases = ["ketchup", "blue ball", "green mug", "yellow box"]
    result = ground(frame.rgb, frame.cloud, phrases, "oracle", segmentation=frame.segmentation,
                    objects=frame.object_table())
    assert [d.phrase for d in result.detections] == ["ketchup", "blue ball", "yellow box"]
    assert result.not_found == ["green mug"]
    for det in result.detections:
        x0, y0, x1, y1 = det.box
        rows, cols = np.nonzero(det.mask)
        assert (x0, y0, x1, y1) == (cols.min(), rows.min(), cols.max() + 1, rows.max() + 1)
        assert 0.0 < det.score <= 1.0
    assert result.by_phrase("ketchup").score == 1.0


def test_oracle_invisible_object_is_not_found(frame):
    table = frame.object_table() + [{"id": 99, "name": "mug", "description": "green mug"}]
    result = ground(frame.rgb, frame.cloud, ["mug"], "oracle", segmentation=frame.segmentation,
                    objects=table)
    assert result.detections == [] and result.not_found == ["mug"]


def test_oracle_object_without_valid_points_is_not_found(frame):
    cloud = frame.cloud.copy()
    cloud[frame.segmentation == 2] = np.nan        # the ketchup's depth is all invalid
    result = ground(frame.rgb, cloud, ["ketchup"], "oracle", segmentation=frame.segmentation,
                    objects=frame.object_table())
    assert result.not_found == ["ketchup"]
    assert "valid 3-D points" in result.notes[0]


def test_oracle_bad_inputs(frame):
    backend = make_backend(GroundingParams(backend="oracle"), frame.object_table())
    with pytest.raises(BadInput, match="segmentation"):
        ground(frame.rgb, frame.cloud, ["ketchup"], backend)
    with pytest.raises(BadInput, match="segmentation"):
        ground(frame.rgb, frame.cloud, ["ketchup"], backend,
               segmentation=frame.segmentation[:10])
    with pytest.raises(BadInput, match="integer"):
        ground(frame.rgb, frame.cloud, ["ketchup"], backend,
               segmentation=frame.segmentation.astype(float))
    with pytest.raises(BadInput, match="registered"):
        ground(frame.rgb, frame.cloud[:, :-1], ["ketchup"], backend,
               segmentation=frame.segmentation)
    with pytest.raises(BadInput, match="uint8"):
        ground(frame.rgb.astype(float), frame.cloud, ["ketchup"], backend,
               segmentation=frame.segmentation)
    for phrases in ([], ["  ", "the"], "ketchup", [3]):
        with pytest.raises(BadInput):
            ground(frame.rgb, frame.cloud, phrases, backend, segmentation=frame.segmentation)
    with pytest.raises(BadInput, match="object table"):
        ground(frame.rgb, frame.cloud, ["ketchup"],
               make_backend(GroundingParams(backend="oracle")),
               segmentation=frame.segmentation)


def test_object_table_forms():
    a = objects_from_config([{"id": 3, "name": "ketchup", "description": "red sauce"}])
    b = objects_from_config({"3": {"name": "ketchup", "description": "red sauce"}})
    c = objects_from_config({3: "ketchup"})
    assert a == b and c[0].name == "ketchup" and c[0].id == 3
    for bad in ([{"name": "x"}], [{"id": "x", "name": "y"}], [{"id": 1, "name": ""}],
                [{"id": 1, "name": "a"}, {"id": 1, "name": "b"}], "ketchup"):
        with pytest.raises(BadInput):
            objects_from_config(bad)


def test_match_score():
    assert match_score("ketchup", "ketchup") == 1.0
    assert match_score("The Ketchup.", "ketchup") == 1.0
    assert match_score("red sauce bottle", "ketchup", "red sauce bottle") == 1.0
    assert 0.0 < match_score("red sauce", "ketchup", "red sauce bottle") < 1.0
    assert 0.0 < match_score("the ketchup bottle", "ketchup", "") < 1.0
    assert match_score("yellow boxes", "yellow_box") == 1.0
    assert match_score("green mug", "ketchup", "red sauce bottle") == 0.0
    assert match_score("box", "ball", "blue ball") == 0.0
