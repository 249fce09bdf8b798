"""The embedded recogniser on real espeak-ng speech: pocketsphinx with the grammar built from
the known objects, then the lexicon parser (the offline voice path end to end)."""

import numpy as np
import pytest

from safe_teleop.errors import BadInput
from safe_teleop.parsing import CommandParser
from safe_teleop.speech import espeak, grammar, make_recognizer

pytestmark = pytest.mark.skipif(not espeak.available(), reason="espeak-ng not installed")

OBJECTS = ["ketchup=red sauce bottle", "mustard=yellow sauce bottle", "yellow box", "gray box",
           "drill=yellow power tool"]
COMMANDS = [
    ("avoid the ketchup", ["ketchup"], []),
    ("remove the mustard", [], ["mustard"]),
    ("stop avoiding the gray box", [], ["gray box"]),
    ("avoid the drill and the ketchup", ["drill", "ketchup"], []),
    ("avoid the yellow box", ["yellow box"], []),
    ("avoid the red sauce", ["ketchup"], []),
    ("remove all", [], ["ketchup", "mustard"]),
    ("avoid the ketchup then remove the drill", ["ketchup"], ["drill"]),
]


@pytest.fixture(scope="module")
def recognizer():
    rec = make_recognizer("pocketsphinx", {"objects": OBJECTS})
    rec.warm_up()
    return rec


def test_grammar_has_the_objects_and_verbs(recognizer):
    jsgf, dropped = grammar.build_jsgf(OBJECTS, ["blue mug", "zorbulator"], recognizer._known)
    assert "ketchup" in jsgf and "yellow box" in jsgf and "red sauce" in jsgf
    assert "stop avoiding" in jsgf and "remove" in jsgf and "boxes" in jsgf
    assert "blue mug" in jsgf
    assert "zorbulator" in dropped and "zorbulator" not in jsgf


def test_espeak_commands_through_pocketsphinx_and_the_parser(recognizer):
    words_right = 0
    commands_right = 0
    report = []
    for said, enable, disable in COMMANDS:
        clip = espeak.synthesize(said)
        t = recognizer.transcribe(clip.samples, clip.rate_hz)
        assert t.backend == "pocketsphinx" and t.seconds > 0
        parser = CommandParser(OBJECTS)
        parser.state.active = ["ketchup", "mustard"] if "all" in said else list(disable)
        r = parser.parse(t.text)
        words_right += t.text == said
        good = set(r.enable) == set(enable) and set(r.disable) == set(disable)
        commands_right += good
        report.append("%r -> %r -> +%s -%s %s" % (said, t.text, r.enable, r.disable,
                                                   "ok" if good else "WRONG"))
    print("\n".join(report))
    assert words_right >= 6, report
    assert commands_right >= 7, report


def test_vocabulary_adds_new_phrases(recognizer):
    clip = espeak.synthesize("avoid the blue mug")
    t = recognizer.transcribe(clip.samples, clip.rate_hz, vocabulary=["blue mug"])
    assert t.text == "avoid the blue mug"


def test_silence_noise_and_bad_input(recognizer):
    rng = np.random.default_rng(0)
    quiet = recognizer.transcribe(rng.normal(0, 1e-4, 16000).astype(np.float32), 16000)
    assert isinstance(quiet.text, str)
    noise = recognizer.transcribe(rng.normal(0, 0.3, 32000).astype(np.float32), 16000)
    assert isinstance(noise.text, str)
    with pytest.raises(BadInput, match="NaN"):
        recognizer.transcribe(np.array([0.0, np.nan] * 800, dtype=np.float32), 16000)
    with pytest.raises(BadInput, match="the 'en' model only"):
        recognizer.transcribe(np.zeros(1600, np.float32), 16000, language="es")


def test_general_language_model_mode():
    rec = make_recognizer("pocketsphinx", {"search": "lm"})
    clip = espeak.synthesize("hello")
    assert isinstance(rec.transcribe(clip.samples, clip.rate_hz).text, str)
    with pytest.raises(BadInput):
        make_recognizer("pocketsphinx", {"search": "neural"})
    with pytest.raises(BadInput, match="unknown ASR backend"):
        make_recognizer("vosk")
    with pytest.raises(BadInput, match="bad pocketsphinx settings"):
        make_recognizer("pocketsphinx", {"beam_width": 3})


def test_vowel_variants_for_short_u_object_words():
    """One-syllable object words with the AH vowel get AA/AO pronunciations ("mug", "cup");
    others are left alone. On the dev spoken set this turned misses of "the mug" into hits
    (docs/voice.md)."""
    import numpy as np

    rec = make_recognizer("pocketsphinx", {"objects": ["mug=blue coffee cup", "drill"]})
    rec.transcribe(np.zeros(8000, np.float32), 16000)
    look = rec._decoder.lookup_word
    assert look("mug(2)") == "M AA G" and look("mug(3)") == "M AO G"
    assert look("cup(2)") == "K AA P" and look("drill(2)") is None
    plain = make_recognizer("pocketsphinx", {"objects": ["mug"], "vowel_variants": False})
    plain.transcribe(np.zeros(8000, np.float32), 16000)
    assert plain._decoder.lookup_word("mug(2)") is None
