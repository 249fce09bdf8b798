"""Every scene's speech lines through the live voice path, in process: espeak-ng (the voice and
rate sim_node's audio mode uses) -> pocketsphinx with the scene's objects as the known objects
(what speech_node gets from /safe_teleop/objects) -> the lexicon parser. The parsed enable and
disable must equal the command the scene intends (suite.scene_intent: the object the line names
by its name or description, from the scene's YAML, never the parser's output of the text), for
every line of every scene in catkin_ws/src/safe_teleop/scenes/. The objects are also given the
CLI way, as ``name=description`` vocabulary entries."""

from pathlib import Path
from typing import List, Tuple

import pytest

from safe_teleop.errors import BadInput
from safe_teleop.parsing.parser import parse
from safe_teleop.sim.scenes.scene import load_scene
from safe_teleop.speech import espeak, make_recognizer
from safe_teleop_eval.parsing.suite import SCENE_VERBS, scene_intent

pytestmark = pytest.mark.skipif(not espeak.available(), reason="espeak-ng not installed")

SCENES = sorted((Path(__file__).resolve().parents[2] / "catkin_ws" / "src" / "safe_teleop"
                 / "scenes").glob("*.yaml"))


def all_scene_lines() -> List[Tuple[str, list, str]]:
    out = []
    for path in SCENES:
        scene = load_scene(path)
        objects = [{"name": o.name, "description": o.description} for o in scene.objects]
        for entry in scene.speech:
            if entry.text is not None:
                out.append((path.name, objects, entry.text))
    return out


def english(text: str) -> bool:
    return text.lower().startswith(tuple(p for p, _ in SCENE_VERBS))


def scene_lines() -> List[Tuple[str, list, str]]:
    """The English lines (pocketsphinx has the en-us model only; the scenes' es/fr/it lines
    are for the multilingual backends)."""
    return [line for line in all_scene_lines() if english(line[2])]


def test_there_are_scene_lines():
    assert len(SCENES) >= 12
    lines = scene_lines()
    print("%d English scene lines of %d" % (len(lines), len(all_scene_lines())))
    assert len(lines) >= len(SCENES) // 2
    for _, objects, text in lines:      # every English line can be judged from its scene
        assert scene_intent(text, objects)["enable"], text


def test_scene_lines_parse_as_the_scene_intends_from_text():
    """The parser on the line's text itself (no ASR) against the scene's intent."""
    for name, objects, text in scene_lines():
        want, got = scene_intent(text, objects), parse(text, objects)
        assert (got.enable, got.disable) == (want["enable"], want["disable"]), (name, text)


@pytest.mark.parametrize("form", ["objects", "vocabulary"])
def test_every_scene_line_parses_the_same_after_asr(form):
    recognizer = make_recognizer("pocketsphinx", {})
    lines = scene_lines()
    report, wrong = [], 0
    for name, objects, text in lines:
        if form == "objects":           # speech_node: the known objects, re-read per utterance
            recognizer.set_objects(objects)
            vocabulary: list = []
        else:                           # the CLI: --vocabulary name=description ...
            recognizer.set_objects([])
            vocabulary = ["%s=%s" % (o["name"], o["description"]) for o in objects]
        clip = espeak.synthesize(text)
        heard = recognizer.transcribe(clip.samples, clip.rate_hz, vocabulary=vocabulary).text
        want, got = scene_intent(text, objects), parse(heard, objects)
        good = (got.enable, got.disable) == (want["enable"], want["disable"])
        wrong += not good
        report.append("%s %r -> %r: +%s -%s %s" % (name, text, heard, got.enable, got.disable,
                                                   "ok" if good else "WRONG, want +%s -%s"
                                                   % (want["enable"], want["disable"])))
    print("\n".join(report))
    print("%d/%d scene lines parse as intended (%s)" % (len(lines) - wrong, len(lines), form))
    assert wrong == 0, "\n".join(report)


#: Other espeak-ng voices and rates (words/min) than sim_node's en-us at 140, and the least
#: share of the English scene lines each must get right (measured on the then 19 lines: 19 each
#: with wip 0.02; 18/19, 18/19, 19/19, 18/19 with pocketsphinx's default wip 0.65). The female
#: variant en-us+f3 is far off the acoustic model (7-8/19) and is not required.
VARIANTS = [("en-us", 120, 0.94), ("en-us", 175, 0.94), ("en", 140, 0.94),
            ("en-us+m3", 160, 0.94)]


@pytest.mark.slow
@pytest.mark.parametrize("voice,wpm,least", VARIANTS)
def test_scene_lines_in_other_voices_and_rates(voice, wpm, least):
    recognizer = make_recognizer("pocketsphinx", {})
    lines = scene_lines()
    right, report = 0, []
    for _, objects, text in lines:
        recognizer.set_objects(objects)
        clip = espeak.synthesize(text, voice=voice, words_per_minute=wpm)
        heard = recognizer.transcribe(clip.samples, clip.rate_hz).text
        want, got = scene_intent(text, objects), parse(heard, objects)
        good = (got.enable, got.disable) == (want["enable"], want["disable"])
        right += good
        report.append("%r -> %r %s" % (text, heard, "ok" if good else "WRONG"))
    print("%s at %d wpm: %d/%d scene lines" % (voice, wpm, right, len(lines)))
    assert right >= least * len(lines), "\n".join(report)


def test_bad_insertion_penalty_is_rejected():
    for wip in (0.0, -1.0, 2.0, float("nan"), "lots"):
        with pytest.raises(BadInput, match="wip"):
            make_recognizer("pocketsphinx", {"wip": wip})
