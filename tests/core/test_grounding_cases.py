"""The grounding evaluation set is frozen, and both sets are what their docstring says."""

import hashlib

import pytest

from safe_teleop_eval.grounding import ground_cases

EVAL_SHA256 = "571c753707e28c7d3ca16e7678ae2ce072b07e6457b600842e51eab0416ddcb3"
KINDS = {"description", "name", "colour", "colour_shape", "position", "absent"}


def test_eval_set_is_frozen():
    data = ground_cases.set_path("eval").read_bytes()
    assert hashlib.sha256(data).hexdigest() == EVAL_SHA256, \
        "the evaluation set was edited: it is frozen (write a new set instead)"
    with pytest.raises(Exception, match="frozen"):
        ground_cases.write_set("eval")


@pytest.mark.parametrize("split", ["eval", "dev", "dev2", "dev3"])
def test_sets_are_well_formed_and_disjoint(split):
    data = ground_cases.load_set(split)
    names = [s["name"] for s in data["scenes"]]
    assert len(names) == len(set(names))
    assert data["camera"] == {"width": 640, "height": 480}
    counts = {s["name"]: sum(1 for o in s["objects"] if o["name"] not in ground_cases.FURNITURE)
              for s in data["scenes"]}
    assert max(counts.values()) <= 8
    by_scene = {s["name"]: s for s in data["scenes"]}
    for case in data["cases"]:
        assert case["kind"] in KINDS
        scene = by_scene[case["scene"]]
        if case["expected"] is None:
            assert case["reason"]
        else:
            assert case["expected"] in [o["name"] for o in scene["objects"]]
            assert scene["visible_px"][case["expected"]] >= data["target_px"]
    for other_split in ("eval", "dev", "dev2", "dev3"):
        if other_split != split:
            other = ground_cases.load_set(other_split)
            assert not set(names) & {s["name"] for s in other["scenes"]}


def test_clutter_scene_is_deterministic():
    a, b = ground_cases.clutter_scene(5003), ground_cases.clutter_scene(5003)
    assert [(o.name, o.pose) for o in a.objects] == [(o.name, o.pose) for o in b.objects]
