"""The objects file (config/objects.yaml format): loading, validation, and the parser and the
recogniser's grammar using its synonyms and colours; the support surface's voice commands."""

from pathlib import Path

import pytest

from safe_teleop.errors import BadInput
from safe_teleop.parsing import KnownObject, parse
from safe_teleop.parsing.objects_file import load_objects_file, parse_objects
from safe_teleop.speech.grammar import object_phrases
from safe_teleop.speech.types import object_specs

CONFIG = Path(__file__).resolve().parents[2] / "catkin_ws" / "src" / "safe_teleop" / "config"


def test_shipped_files_load():
    lab = load_objects_file(CONFIG / "objects.yaml")
    assert [o["name"] for o in lab] == ["support_surface"]
    assert "table" in lab[0]["synonyms"] and lab[0]["color"] == "brown"
    demo = load_objects_file(CONFIG / "demo_objects.yaml")
    assert [o["name"] for o in demo] == ["ketchup", "mustard", "yellow box", "gray box"]


def test_bad_files_are_clear_errors(tmp_path):
    cases = {"missing.yaml": None, "notyaml.yaml": "objects: [a, {b",
             "notlist.yaml": "objects: 3", "field.yaml": "objects: [{name: a, colr: red}]",
             "empty.yaml": "objects: [{name: ''}]", "twice.yaml": "objects: [a, a]",
             "color.yaml": "objects: [{name: a, color: [2, 0, 0]}]",
             "syn.yaml": "objects: [{name: a, synonyms: [1, 2]}]"}
    for name, text in cases.items():
        path = tmp_path / name
        if text is not None:
            path.write_text(text)
        with pytest.raises(BadInput):
            load_objects_file(path)


def test_rgb_colour_becomes_a_name():
    objs = parse_objects({"objects": [{"name": "cup", "color": [0.1, 0.2, 0.9]}]})
    assert objs[0]["color"] == "blue"


def test_string_form_round_trips_synonyms():
    obj = KnownObject.parse({"name": "support_surface", "description": "the table",
                             "synonyms": ["bench", "work surface"]})
    assert KnownObject.parse(obj.spec()) == KnownObject("support_surface", "the table",
                                                        ("bench", "work surface"))
    assert object_specs([obj]) == ["support_surface=the table|bench|work surface"]


def test_synonyms_and_colour_name_the_object():
    objs = load_objects_file(CONFIG / "objects.yaml") + [{"name": "cup", "color": "red"}]
    assert parse("avoid the bench", objs).enable == ["support_surface"]
    assert parse("avoid the red one", objs).enable == ["cup"]
    phrases = object_phrases([KnownObject.parse(o) for o in objs])
    assert "bench" in phrases and "work surface" in phrases


def test_support_surface_commands():
    """What the pilot's support-surface obstacle gets (posted on the coordination board)."""
    objs = load_objects_file(CONFIG / "objects.yaml")
    on = ["support_surface"]
    for text in ["you may touch the table", "you can touch the table now",
                 "disable collision for the table", "puedes tocar la mesa",
                 "tu peux toucher la table", "puoi toccare il tavolo"]:
        r = parse(text, objs, active=on)
        assert (r.enable, r.disable) == ([], on), text
    for text in ["don't touch the table", "avoid the table", "add collision for the table",
                 "no toques la mesa", "ne touche pas la table", "non toccare il tavolo"]:
        r = parse(text, objs)
        assert (r.enable, r.disable) == (on, []), text
