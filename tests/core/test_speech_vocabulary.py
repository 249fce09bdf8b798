"""Vocabulary and known objects of the embedded recogniser (issue 5 follow-up).

``name=description`` vocabulary entries ("tea=brown tea box") used to become one run-together
grammar phrase ("tea brown tea box"), so "avoid the tea" came back ''. Now the name and the
description are separate phrases, in the CLI (``--vocabulary``), the extra vocabulary and the
known objects alike. ``set_objects`` replaces the known objects between utterances (speech_node
re-reads them per utterance) and the grammar is rebuilt only when they changed.
"""

import json
import subprocess
import sys
import wave
from pathlib import Path

import numpy as np
import pytest

from safe_teleop.speech import audio, espeak, grammar, make_recognizer
from safe_teleop.speech.types import object_specs

pytestmark = pytest.mark.skipif(not espeak.available(), reason="espeak-ng not installed")

SCENE_000 = ["table=wooden table", "apple=green apple", "tea=brown tea box",
             "mustard=yellow mustard bottle", "soda=blue soda can", "ball=red ball",
             "sugar=white sugar box"]
SEPARATE = [p for spec in SCENE_000 for p in spec.split("=")]
SAID = ["avoid the tea", "avoid the yellow mustard bottle", "avoid the green apple"]


@pytest.fixture(scope="module")
def recognizer():
    return make_recognizer("pocketsphinx", {})


@pytest.fixture(scope="module")
def clips():
    return {text: espeak.synthesize(text) for text in SAID + ["avoid the blue soda can"]}


def object_rule(jsgf):
    line = [x for x in jsgf.splitlines() if x.startswith("<object> =")][0]
    return [p.strip() for p in line[len("<object> ="):].rstrip(";").split("|")]


def test_name_description_entries_become_separate_phrases():
    for as_objects, extra in ((SCENE_000, []), ([], SCENE_000)):
        phrases = object_rule(grammar.build_jsgf(as_objects, extra)[0])
        for p in ("tea", "brown tea box", "mustard", "yellow mustard bottle", "apple",
                  "green apple", "boxes", "bottles"):
            assert p in phrases, (p, phrases)
        assert "tea brown tea box" not in phrases
        assert not any("=" in p for p in phrases)
    # mappings, an empty name, non-text entries and plain phrases in the extra vocabulary
    objs, plain = grammar.split_vocabulary(
        [{"name": "cup", "description": "blue cup"}, "=red mug", "brick", 3, None,
         {"name": "", "description": "green crate"}, "lamp="])
    assert [(o.name, o.description) for o in objs] == [("cup", "blue cup"), ("lamp", "")]
    assert plain == ["red mug", "brick", "green crate"]


def test_object_specs_normalises_the_parameter_forms():
    assert object_specs([{"name": "tea", "description": "brown tea box"}, "soda=blue soda can",
                         "apple", {"name": "tea"}, {"description": "no name"}, "", 7,
                         {"name": "mug", "description": None}]) == \
        ["tea=brown tea box", "soda=blue soda can", "apple", "mug"]
    assert object_specs(None) == [] and object_specs("tea") == [] and object_specs({}) == []


def test_both_vocabulary_forms_transcribe_the_scene_phrases(recognizer, clips):
    recognizer.set_objects([])
    for vocabulary in (SCENE_000, SEPARATE):
        for text in SAID:
            clip = clips[text]
            got = recognizer.transcribe(clip.samples, clip.rate_hz, vocabulary=vocabulary).text
            assert got == text, (vocabulary[:2], text, got)


def test_set_objects_switches_the_grammar_and_rebuilds_only_on_change(recognizer, clips):
    clip = clips["avoid the blue soda can"]
    recognizer.set_objects([])
    before = recognizer.transcribe(clip.samples, clip.rate_hz).text
    # no objects yet (speech_node started before sim_node set them): the default nouns only
    assert before != "avoid the blue soda can"
    assert recognizer.set_objects([{"name": n, "description": d} for n, d in
                                   (s.split("=") for s in SCENE_000)])
    builds = recognizer.grammar_builds
    assert recognizer.transcribe(clip.samples, clip.rate_hz).text == "avoid the blue soda can"
    assert recognizer.grammar_builds == builds + 1
    # the same set again, in the parameter's other form: no change, no rebuild
    assert not recognizer.set_objects(list(SCENE_000))
    tea = clips["avoid the tea"]
    assert recognizer.transcribe(tea.samples, tea.rate_hz).text == "avoid the tea"
    assert recognizer.grammar_builds == builds + 1
    # back to a grammar seen before: re-activated from the cache, not rebuilt
    recognizer.set_objects([])
    recognizer.transcribe(clip.samples, clip.rate_hz)
    assert recognizer.grammar_builds == builds + 1


def test_cli_vocabulary_name_description_form(tmp_path: Path, clips):
    clip = clips["avoid the tea"]
    pcm = audio.to_pcm16(audio.resample(clip.samples, clip.rate_hz))
    wav_path = tmp_path / "tea.wav"
    with wave.open(str(wav_path), "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(16000)
        w.writeframes(pcm.astype(np.int16).tobytes())
    out = subprocess.run([sys.executable, "-m", "safe_teleop.cli", "transcribe", str(wav_path),
                          "--vocabulary"] + SCENE_000 + ["--json"],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["text"] == "avoid the tea"
