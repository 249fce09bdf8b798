"""``safe-teleop transcribe AUDIO.wav``: speech to text with one of the ASR backends."""

import argparse
import json
from typing import Any, Dict

from safe_teleop.errors import BadInput

NAME = "transcribe"
HELP = "speech to text of a WAV file (pocketsphinx offline by default, or whisper)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from safe_teleop.speech import BACKENDS

    parser.add_argument("audio", metavar="AUDIO.wav", help="PCM WAV file (any rate, mono/stereo)")
    parser.add_argument("--backend", default="pocketsphinx", choices=BACKENDS,
                        help="ASR backend (default pocketsphinx, embedded and offline)")
    parser.add_argument("--vocabulary", nargs="*", default=[], metavar="PHRASE",
                        help="phrases likely to be said (object names; 'name=description' is "
                             "accepted): grammar for pocketsphinx, initial prompt for whisper")
    parser.add_argument("--language", default=None,
                        help="ISO 639-1 code, or auto (default: the backend's setting)")
    parser.add_argument("--model", default=None,
                        help="whisper: hub id in the local cache or model directory")
    parser.add_argument("--settings", default=None, metavar="JSON",
                        help="backend settings as a JSON object (see docs/voice.md)")


def run(args: argparse.Namespace) -> Dict[str, Any]:
    from safe_teleop.speech import audio, make_recognizer

    settings: Dict[str, Any] = {}
    if args.settings:
        try:
            settings = json.loads(args.settings)
        except ValueError as exc:
            raise BadInput("--settings is not JSON: %s" % exc) from None
        if not isinstance(settings, dict):
            raise BadInput("--settings must be a JSON object")
    if args.model:
        settings["model"] = args.model
    clip = audio.load_wav(args.audio)
    recognizer = make_recognizer(args.backend, settings)
    result = recognizer.transcribe(clip.samples, clip.rate_hz, vocabulary=args.vocabulary,
                                   language=args.language)
    out = result.as_dict()
    out["audio_seconds"] = clip.seconds
    return out
