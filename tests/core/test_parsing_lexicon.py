"""The embedded parser: interface, dialogue state, bad input, text and phonetic helpers."""

import json

import pytest

from safe_teleop.errors import BadInput
from safe_teleop.parsing import CommandParser, KnownObject, ParserConfig, known_objects, parse
from safe_teleop.parsing.phonetic import phonetic_key, similarity
from safe_teleop.parsing.text import fold, singular, tokenize

OBJECTS = ["ketchup=red sauce bottle", "mustard=yellow sauce bottle", "yellow box", "gray box"]


def test_parse_result_fields_and_raw_json():
    r = parse("avoid the red sauce and the monster", OBJECTS)
    assert r.enable == ["ketchup", "mustard"]
    assert r.disable == []
    assert r.backend == "lexicon"
    assert json.loads(r.raw) == {"enable": ["ketchup", "mustard"], "disable": []}
    assert 0.0 < r.seconds < 1.0
    d = r.as_dict()
    assert set(d) >= {"enable", "disable", "backend", "seconds", "raw"}


def test_object_specs():
    objs = known_objects(["ketchup=red sauce bottle", {"name": "mug", "description": "cup"},
                          KnownObject("box"), "ketchup"])
    assert [o.name for o in objs] == ["ketchup", "mug", "box"]
    assert objs[0].description == "red sauce bottle"
    with pytest.raises(BadInput):
        known_objects(["=no name"])
    with pytest.raises(BadInput):
        known_objects([42])


def test_dialogue_state_resolves_it_and_all():
    p = CommandParser(OBJECTS)
    assert p.parse("avoid the ketchup").enable == ["ketchup"]
    assert p.parse("and the yellow box").enable == ["yellow box"]
    assert p.state.active == ["ketchup", "yellow box"]
    r = p.parse("remove it")
    assert r.disable == ["yellow box"]
    assert p.state.active == ["ketchup"]
    p.parse("avoid the gray box")
    r = p.parse("remove all")
    assert sorted(r.disable) == ["gray box", "ketchup"]
    assert p.state.active == []


def test_new_objects_enter_the_state_and_can_be_removed():
    p = CommandParser(OBJECTS)
    assert p.parse("avoid the blue mug").enable == ["blue mug"]
    assert p.parse("remove the blue mug").disable == ["blue mug"]
    assert p.state.active == []


def test_bad_input_is_a_clear_error():
    with pytest.raises(BadInput, match="text"):
        parse(None, OBJECTS)  # type: ignore[arg-type]
    with pytest.raises(BadInput, match="longer"):
        parse("avoid " * 1000, OBJECTS)
    with pytest.raises(BadInput, match="unknown parser backend"):
        parse("avoid the ketchup", OBJECTS, backend="gpt9")
    with pytest.raises(BadInput):
        ParserConfig(backend="lexicon", openai={"base_url": "ftp://x"})


@pytest.mark.parametrize("text", ["", "   ", "!!!", "\x00\x01", "1234", "🙂🙂"])
def test_garbage_gives_an_empty_or_literal_command(text):
    r = parse(text, OBJECTS, ["ketchup"])
    assert "ketchup" not in r.disable
    assert all(isinstance(n, str) and n for n in r.enable + r.disable)


def test_scene_style_names_and_specs():
    scene = [{"name": "yellow_box", "shape": "box", "size": [0.1, 0.1, 0.1]},
             {"name": "ketchup", "description": "red sauce bottle", "shape": "cylinder"}]
    r = parse("avoid the yellow box and the red sauce", scene)
    assert r.enable == ["yellow_box", "ketchup"]
    assert parse("remove the yellow_box", scene, ["yellow_box"]).disable == ["yellow_box"]


def test_no_objects_known_keeps_phrases_as_spoken():
    r = parse("avoid the yellow tool and remove the box", [], ["box"])
    assert r.enable == ["yellow tool"]
    assert r.disable == ["box"]


def test_text_helpers():
    assert fold("Évite la Boîte") == "evite la boite"
    assert fold("أَزِلْ") == "ازل"
    assert [t.norm for t in tokenize("don't avoid l'objet")] == ["do", "not", "avoid", "l",
                                                                "objet"]
    assert singular("boxes") == "box" and singular("sauces") == "sauce"
    assert singular("berries") == "berry" and singular("glass") == "glass"


def test_phonetic_similarity():
    assert phonetic_key("catchup") == phonetic_key("ketchup")
    assert similarity("monster", "mustard") >= 0.75
    assert similarity("mustard", "ketchup") < 0.5
    assert similarity("box", "bottle") < 0.75


def test_random_word_salad_never_crashes():
    import random

    words = ("avoid remove stop not all the it and but except ketchup monster box boxes "
             "evita quita la todo menos éviter n pas plus non più تجنب أزل لا كل و "
             "don't both sauces yellow gray , . ! ? 42 🙂 \x00").split(" ")
    rng = random.Random(0)
    p = CommandParser(OBJECTS)
    for _ in range(500):
        text = " ".join(rng.choice(words) for _ in range(rng.randint(0, 12)))
        r = p.parse(text)
        assert isinstance(r.enable, list) and isinstance(r.disable, list)
        assert not set(r.enable) & set(r.disable)
        assert json.loads(r.raw) == {"enable": r.enable, "disable": r.disable}
