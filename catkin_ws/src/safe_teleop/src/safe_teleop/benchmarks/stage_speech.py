"""``bench pipeline --stage speech``: release-to-ObstacleCommand latency of the embedded
defaults (pocketsphinx with the objects' grammar, then the lexicon parser), in process, on
espeak-ng utterances of about 2 s. Timed from the push-to-talk release (the whole utterance
recorded) to the command's JSON; the ROS hop (two topics, ~1 ms on one machine) is not in it.

With ``--speech-suite tests/data/speech/commands.yaml`` (the frozen spoken-command set, en/es/
fr/it, expected commands written from intent) each command is spoken by espeak-ng in each
language's voice and its +m3 variant at each rate, and the chosen backend
(``--speech-backend pocketsphinx|faster_whisper``; pocketsphinx is English only) is scored per
language: word error rate of the transcript against the text, command accuracy after the
parser against the intended command, and release -> command latency p50/p99.
"""

import argparse
import json
import os
import re
import time
from typing import Any, Dict, List, Tuple

from safe_teleop.benchmarks.stats import percentiles

NAME = "speech"
OBJECTS = ["ketchup=red sauce bottle", "mustard=yellow sauce bottle", "yellow box", "gray box",
           "drill=yellow power tool"]
COMMANDS = [
    ("avoid the yellow box", ["yellow box"], []),
    ("remove the mustard", [], ["mustard"]),
    ("stop avoiding the gray box", [], ["gray box"]),
    ("avoid the ketchup and the drill", ["ketchup", "drill"], []),
    ("avoid the red sauce", ["ketchup"], []),
]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--speech-repeats", type=int, default=10,
                        help="speech: passes over the %d utterances (default 10)" % len(COMMANDS))
    parser.add_argument("--speech-bestpath", action="store_true",
                        help="speech: pocketsphinx lattice rescoring on (slower, more exact)")
    parser.add_argument("--speech-backend", default="pocketsphinx",
                        help="speech: ASR backend pocketsphinx | faster_whisper")
    parser.add_argument("--speech-suite", default=None,
                        help="speech: spoken-command set YAML (tests/data/speech/commands.yaml)")
    parser.add_argument("--speech-language", default="set",
                        help="speech: set (the language is given to the ASR) | auto (detected)")
    parser.add_argument("--speech-langs", default="en,es,fr,it",
                        help="speech: languages of the set to run (default en,es,fr,it)")
    parser.add_argument("--speech-settings", default="{}",
                        help="speech: backend settings as JSON (e.g. '{\"prompt\": false}')")
    parser.add_argument("--speech-gate", default="{}",
                        help="speech: confidence gate settings as JSON (speech/confidence.py; "
                             "'{\"enabled\": false}' = every parse is a command)")
    parser.add_argument("--speech-records", default=None,
                        help="speech: write every clip's transcript, decoder signals, parse "
                             "and verdict to this JSON file")


def _words(text: str) -> List[str]:
    return re.sub(r"[^\w\s]", " ", text.lower().replace("'", " ")).split()


def word_errors(ref: str, hyp: str) -> Tuple[int, int]:
    """(word edits, reference words): Levenshtein distance over words, lower case, no
    punctuation."""
    r, h = _words(ref), _words(hyp)
    row = list(range(len(h) + 1))
    for i in range(1, len(r) + 1):
        prev, row[0] = row[0], i
        for j in range(1, len(h) + 1):
            cur = min(row[j] + 1, row[j - 1] + 1, prev + (r[i - 1] != h[j - 1]))
            prev, row[j] = row[j], cur
    return row[len(h)], len(r)


def run_suite(args: argparse.Namespace) -> Dict[str, Any]:
    """The spoken-command set through one backend, per language (see the module doc)."""
    import yaml

    from safe_teleop.parsing import CommandParser
    from safe_teleop.speech import espeak, make_recognizer
    from safe_teleop.speech.confidence import GateConfig, Verdict, command_verdict, speech_verdict

    data = yaml.safe_load(open(str(args.speech_suite), encoding="utf-8").read())
    gate = GateConfig.from_dict(json.loads(getattr(args, "speech_gate", "{}") or "{}"))
    variants = [str(v) for v in data.get("variants", ["m3"])]
    records: List[Dict[str, Any]] = []
    backend = getattr(args, "speech_backend", "pocketsphinx")
    settings = json.loads(getattr(args, "speech_settings", "{}") or "{}")
    settings["objects"] = data["objects"]
    mode = getattr(args, "speech_language", "set")
    langs = [x for x in str(getattr(args, "speech_langs", "en,es,fr,it")).split(",") if x]
    t0 = time.perf_counter()
    recognizer = make_recognizer(backend, settings)
    load_s = time.perf_counter() - t0
    warm_s = recognizer.warm_up()
    out: Dict[str, Any] = {"what": "release -> ObstacleCommand JSON, %s + lexicon parser "
                                   "(resolver auto), in process, espeak-ng" % backend,
                           "backend": backend, "settings": {k: v for k, v in settings.items()
                                                            if k != "objects"},
                           "language_mode": mode, "load_s": load_s, "warm_up_s": warm_s,
                           "gate": gate.__dict__, "languages": {}, "failures": []}
    all_lat: List[float] = []
    all_cpu: List[float] = []
    keys = ("clips", "right", "edits", "words", "ungated_right", "ungated_refused",
            "ungated_wrong", "gated_right", "gated_refused", "gated_wrong")
    tot = {k: 0 for k in keys}
    for lang in langs:
        if backend == "pocketsphinx" and lang != "en":
            out["languages"][lang] = {"skipped": "pocketsphinx has the en-us model only"}
            continue
        base = data["voices"][lang]
        lat: List[float] = []
        cpu: List[float] = []
        right = edits = nwords = clips = 0
        counts = {k: 0 for k in keys}
        for voice in [base] + [base + "+" + v for v in variants]:
            for wpm in data["rates"]:
                for cmd in data["commands"][lang]:
                    clip = espeak.synthesize(cmd["text"], voice=voice, words_per_minute=wpm)
                    parser = CommandParser(data["objects"])
                    parser.state.active = list(cmd.get("active", []))
                    c1 = time.process_time()
                    t1 = time.perf_counter()
                    heard = recognizer.transcribe(clip.samples, clip.rate_hz,
                                                  language=lang if mode == "set" else "auto")
                    result = parser.parse(heard.text)
                    command = json.dumps({"transcript": heard.text, "enable": result.enable,
                                          "disable": result.disable,
                                          "backend": result.backend})
                    lat.append((time.perf_counter() - t1) * 1000.0)
                    cpu.append((time.process_time() - c1) * 1000.0)
                    assert command
                    e, w = word_errors(cmd["text"], heard.text)
                    edits += e
                    nwords += w
                    clips += 1
                    good = (set(result.enable) == set(cmd["enable"])
                            and set(result.disable) == set(cmd["disable"]))
                    empty = not result.enable and not result.disable
                    # the two halves of the gate, as speech_node and command_node apply them
                    heard_v = speech_verdict(heard.text, heard.extra, data["objects"], gate)
                    parse_v = command_verdict(result.extra, gate)
                    verdict = Verdict(heard_v.accepted and parse_v.accepted,
                                      heard_v.reasons + parse_v.reasons)
                    ungated = "right" if good else ("refused" if empty else "wrong")
                    gated = ungated if verdict.accepted else "refused"
                    counts["ungated_" + ungated] += 1
                    counts["gated_" + gated] += 1
                    right += good
                    signals = {k: v for k, v in heard.extra.items() if k != "word_probs"}
                    rec = {"lang": lang, "voice": voice, "wpm": wpm, "text": cmd["text"],
                           "heard": heard.text, "detected": heard.language,
                           "got": [result.enable, result.disable], "ungated": ungated,
                           "gated": gated, "reasons": verdict.reasons, "signals": signals,
                           "grounding": result.extra.get("grounding", []),
                           "skipped": result.extra.get("skipped", []),
                           "word_probs": heard.extra.get("word_probs"),
                           "objects": data["objects"]}
                    records.append(rec)
                    if not good:
                        out["failures"].append({k: rec[k] for k in (
                            "lang", "voice", "wpm", "text", "heard", "detected", "got",
                            "gated", "reasons", "signals")})
        out["languages"][lang] = {"clips": clips, "commands_correct": right / float(clips),
                                  "right": right, "wer": edits / float(max(1, nwords)),
                                  "latency": percentiles(lat, "ms"),
                                  "cpu": percentiles(cpu, "ms"),
                                  "ungated": _outcomes(counts, "ungated"),
                                  "gated": _outcomes(counts, "gated")}
        all_lat.extend(lat)
        all_cpu.extend(cpu)
        counts.update(clips=clips, right=right, edits=edits, words=nwords)
        for k in keys:
            tot[k] += counts[k]
    if tot["clips"]:
        out["overall"] = {"clips": tot["clips"], "right": tot["right"],
                          "commands_correct": tot["right"] / float(tot["clips"]),
                          "wer": tot["edits"] / float(max(1, tot["words"])),
                          "latency": percentiles(all_lat, "ms"),
                          "cpu": percentiles(all_cpu, "ms"),
                          "ungated": _outcomes(tot, "ungated"),
                          "gated": _outcomes(tot, "gated")}
    out["load_average"] = list(os.getloadavg())
    path = getattr(args, "speech_records", None)
    if path:
        with open(str(path), "w", encoding="utf-8") as f:
            json.dump(records, f, ensure_ascii=False, indent=1)
    return out


def _outcomes(counts: Dict[str, int], prefix: str) -> Dict[str, int]:
    """right / refused / wrong counts: "wrong" = a non-empty command that is not the intended
    one (refused = no command: nothing parsed, or the confidence gate said no)."""
    return {k: counts["%s_%s" % (prefix, k)] for k in ("right", "refused", "wrong")}


def run(args: argparse.Namespace) -> Dict[str, Any]:
    if getattr(args, "speech_suite", None):
        return run_suite(args)
    from safe_teleop.parsing import CommandParser
    from safe_teleop.speech import espeak, make_recognizer

    repeats = max(1, int(getattr(args, "speech_repeats", 10)))
    settings = json.loads(getattr(args, "speech_settings", "{}") or "{}")
    settings.update(objects=OBJECTS, bestpath=bool(getattr(args, "speech_bestpath", False)))
    recognizer = make_recognizer("pocketsphinx", settings)
    warm_s = recognizer.warm_up()
    clips = [(espeak.synthesize(text), text, enable, disable)
             for text, enable, disable in COMMANDS]
    total: List[float] = []
    asr: List[float] = []
    parse: List[float] = []
    cpu: List[float] = []
    right = 0
    words = 0
    for _ in range(repeats):
        for clip, said, enable, disable in clips:
            parser = CommandParser(OBJECTS)
            parser.state.active = list(disable)
            c0 = time.process_time()
            t0 = time.perf_counter()
            transcript = recognizer.transcribe(clip.samples, clip.rate_hz)
            t1 = time.perf_counter()
            result = parser.parse(transcript.text)
            command = json.dumps({"transcript": transcript.text, "enable": result.enable,
                                  "disable": result.disable, "backend": result.backend,
                                  "raw": result.raw})
            t2 = time.perf_counter()
            cpu.append((time.process_time() - c0) * 1000.0)
            assert command
            total.append((t2 - t0) * 1000.0)
            asr.append((t1 - t0) * 1000.0)
            parse.append((t2 - t1) * 1000.0)
            words += transcript.text == said
            right += set(result.enable) == set(enable) and set(result.disable) == set(disable)
    n = len(total)
    audio_s = [c.seconds for c, _, _, _ in clips]
    p = percentiles(total, "ms")
    return {
        "what": "release -> ObstacleCommand JSON, pocketsphinx (grammar) + lexicon, in process",
        "utterances": [t for _, t, _, _ in clips],
        "audio_seconds": {"min": min(audio_s), "max": max(audio_s),
                          "mean": sum(audio_s) / len(audio_s)},
        "samples": n,
        "latency": p,
        "asr": percentiles(asr, "ms"),
        "parse": percentiles(parse, "ms"),
        "cpu": percentiles(cpu, "ms"),
        "goal_ms": 300.0,
        "meets_goal_p50": p.get("p50_ms", 1e9) <= 300.0,
        "meets_goal_p99": p.get("p99_ms", 1e9) <= 300.0,
        "transcripts_exact": words / float(n),
        "commands_correct": right / float(n),
        "warm_up_s": warm_s,
        "bestpath": bool(getattr(args, "speech_bestpath", False)),
        "settings": {k: v for k, v in settings.items() if k != "objects"},
        "load_average": list(os.getloadavg()),
    }
