"""The confidence gate (speech/confidence.py): a command the system is not sure of is refused
instead of published. The decoder signals and the parser's grounding notes are checked here
on constructed inputs (the thresholds' figures come from `bench pipeline --stage speech
--speech-suite tests/data/speech/dev.yaml`, docs/voice.md)."""

import pytest

from safe_teleop.errors import BadInput
from safe_teleop.parsing import parse
from safe_teleop.speech import faster_whisper_backend as fwb
from safe_teleop.speech.confidence import MESSAGE, GateConfig, command_verdict, speech_verdict

OBJECTS = ["ketchup=red sauce bottle", "mustard=yellow sauce bottle", "yellow box", "gray box",
           "mug=blue coffee cup"]
SURE = {"avg_logprob": -0.1, "no_speech_prob": 0.01, "compression_ratio": 1.0,
        "words_per_s": 2.0, "prompt_echo": 0}


def test_sure_transcript_passes_and_each_signal_refuses():
    cfg = GateConfig()
    assert speech_verdict("avoid the ketchup", SURE, OBJECTS, cfg).accepted
    for key, bad in (("avg_logprob", cfg.min_avg_logprob - 0.1),
                     ("no_speech_prob", cfg.max_no_speech_prob + 0.1),
                     ("compression_ratio", cfg.max_compression_ratio + 0.5),
                     ("words_per_s", cfg.max_words_per_s + 1.0),
                     ("prompt_echo", cfg.max_prompt_echo + 1)):
        v = speech_verdict("avoid the ketchup", dict(SURE, **{key: bad}), OBJECTS, cfg)
        assert not v.accepted and v.reasons, key
        assert v.as_dict()["message"] == MESSAGE
    # word probabilities count only when the setting asks for them
    low_word = dict(SURE, min_word_prob=0.05)
    assert speech_verdict("avoid the ketchup", low_word, OBJECTS, cfg).accepted
    assert not speech_verdict("avoid the ketchup", low_word, OBJECTS,
                              GateConfig(min_word_prob=0.2)).accepted


def test_unknown_object_needs_a_confident_transcript():
    cfg = GateConfig()
    # "yellow marks" names no known object: free text for grounding only when heard clearly
    unsure = dict(SURE, avg_logprob=cfg.min_avg_logprob_unknown - 0.05)
    assert not speech_verdict("avoid yellow marks", unsure, OBJECTS, cfg).accepted
    assert speech_verdict("avoid yellow marks", SURE, OBJECTS, cfg).accepted
    # a known object heard with the same confidence passes
    assert speech_verdict("avoid the mustard", unsure, OBJECTS, cfg).accepted
    # a backend without signals (pocketsphinx) is judged on the parse alone
    assert speech_verdict("avoid the blue bowl", {}, OBJECTS, cfg).accepted


def test_parse_refusals_ambiguous_and_not_understood():
    cfg = GateConfig()
    r = parse("evita el ketchup y la caja", OBJECTS)
    assert set(r.enable) == {"ketchup", "yellow box", "gray box"}      # what the parser says
    v = command_verdict(r.extra, cfg)
    assert not v.accepted and "caja" in v.reasons[0]
    # the dialogue state decides: one box is avoided, "remove the box" is that one
    r = parse("quita la caja", OBJECTS, active=["gray box"])
    assert r.disable == ["gray box"] and command_verdict(r.extra, cfg).accepted
    # a plural is not ambiguous
    r = parse("avoid both boxes", OBJECTS)
    assert set(r.enable) == {"yellow box", "gray box"} and command_verdict(r.extra, cfg).accepted
    # a clause not understood, next to one that was
    r = parse("grab the mug and avoid the ketchup", OBJECTS)
    assert r.enable == ["ketchup"] and not command_verdict(r.extra, cfg).accepted
    r = parse("Stop avoiding, add gray box.", OBJECTS, active=["gray box"])
    assert not command_verdict(r.extra, cfg).accepted
    assert command_verdict(r.extra, GateConfig(refuse_skipped=False)).accepted
    # off: everything passes
    assert command_verdict(parse("avoid the box", OBJECTS).extra,
                           GateConfig(enabled=False)).accepted


def test_grounding_notes():
    r = parse("avoid the monster", OBJECTS)
    g = r.extra["grounding"]
    assert r.enable == ["mustard"] and g[0]["how"] == "fuzzy" and 0.7 < g[0]["score"] < 1.0
    assert not command_verdict(r.extra, GateConfig(min_fuzzy=0.9)).accepted
    assert command_verdict(r.extra, GateConfig()).accepted
    g = parse("avoid the red sauce bottle", OBJECTS).extra["grounding"]
    assert g[0]["how"] == "exact" and g[0]["names"] == ["ketchup"]
    g = parse("remove it", OBJECTS, active=["mug"]).extra["grounding"]
    assert g[0]["how"] == "context" and g[0]["names"] == ["mug"]


def test_prompt_echo_and_signals():
    prompt = "Évite le ketchup. Enlève la moutarde. Arrête d'éviter la boîte grise."
    assert fwb.prompt_echo("Évite le ketchup. Enlève la moutarde.", prompt) == 2
    assert fwb.prompt_echo("Enlève la moutarde.", prompt) == 0       # one ordinary command
    assert fwb.prompt_echo("évite le ketchup et la tasse", prompt) == 0

    class Seg:
        def __init__(self, lp, ns, cr):
            self.avg_logprob, self.no_speech_prob, self.compression_ratio = lp, ns, cr
            self.words = None

    s = fwb.decoding_signals([Seg(-0.2, 0.1, 1.1), Seg(-0.9, 0.3, 2.8)],
                             "a b c d", "", 2.0)
    assert s["avg_logprob"] == -0.9 and s["no_speech_prob"] == 0.3
    assert s["compression_ratio"] == 2.8 and s["words_per_s"] == 2.0 and s["segments"] == 2


def test_settings_are_checked():
    assert GateConfig.from_dict({"min_avg_logprob": -1, "enabled": False}).min_avg_logprob == -1
    with pytest.raises(BadInput):
        GateConfig.from_dict({"min_avg_logprb": -1})
    with pytest.raises(BadInput):
        GateConfig.from_dict({"enabled": "yes"})
    with pytest.raises(BadInput):
        GateConfig.from_dict({"min_avg_logprob": "nan"})


def test_copy_check_compares_the_commands():
    objs = ["ketchup", "mustard", "yellow box", "gray box", "mug"]
    prompt = fwb.build_prompt(objs, [], "es")
    other = fwb.build_prompt(objs, [], "es", shift=1)
    assert prompt != other and set(fwb._sentences(prompt)) != set(fwb._sentences(other))
    first = fwb._sentences(prompt)[2]                       # "deja de evitar la caja amarilla"
    assert fwb.copies_prompt(first.capitalize() + ".", prompt)
    assert not fwb.copies_prompt("Deja de evitar la taza.", prompt)
    cfg = GateConfig()
    said = dict(SURE, check_text="Deja de evitar la caja gris.")
    assert not speech_verdict(first, said, objs, cfg).accepted      # the two commands differ
    said = dict(SURE, check_text=first.upper())
    assert speech_verdict(first, said, objs, cfg).accepted          # the same command
    # English sentences on request; the list stays the default
    assert fwb.build_prompt(objs, [], "en", style="sentences").startswith("Avoid the ketchup.")
    assert ":" in fwb.build_prompt(objs, [], "en")
    with pytest.raises(BadInput):
        fwb.build_prompt(objs, [], "en", style="poem")


def test_back_reference_listed_with_objects_is_not_understood():
    """pocketsphinx forces speech outside its grammar onto it: "don't hit the mustard" came out
    as "delete it and mustard" on the dev speech. "it"/"all" listed with other objects is
    refused; alone, or with a referent, it is a command."""
    cfg = GateConfig()
    for text in ("delete it and mustard", "avoid them and all cup", "add everything and the mug"):
        r = parse(text, OBJECTS)
        assert not command_verdict(r.extra, cfg).accepted, text
    r = parse("remove it", OBJECTS, active=["mug"])
    assert r.disable == ["mug"] and command_verdict(r.extra, cfg).accepted
    r = parse("avoid everything", OBJECTS)
    assert len(r.enable) == len(OBJECTS) and command_verdict(r.extra, cfg).accepted
