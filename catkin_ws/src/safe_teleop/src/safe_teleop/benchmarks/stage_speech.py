"""``bench pipeline --stage speech``: release-to-ObstacleCommand latency of the embedded
defaults (pocketsphinx with the objects' grammar, then the lexicon parser), in process, on
espeak-ng utterances of about 2 s. Timed from the push-to-talk release (the whole utterance
recorded) to the command's JSON; the ROS hop (two topics, ~1 ms on one machine) is not in it.
"""

import argparse
import json
import time
from typing import Any, Dict, List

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


def run(args: argparse.Namespace) -> Dict[str, Any]:
    from safe_teleop.parsing import CommandParser
    from safe_teleop.speech import espeak, make_recognizer

    repeats = max(1, int(getattr(args, "speech_repeats", 10)))
    recognizer = make_recognizer("pocketsphinx", {
        "objects": OBJECTS, "bestpath": bool(getattr(args, "speech_bestpath", False))})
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
    }
