"""Speech to text: one interface (``Recognizer.transcribe``), several backends.

``pocketsphinx`` (embedded offline default: en-us model shipped in its wheel, grammar from the
known objects), ``faster_whisper`` (Whisper base through CTranslate2, multilingual, from the
registry's model packages) and ``whisper`` (transformers; model name or local path). No rospy
here.
"""

from typing import Any, Dict, Optional

from safe_teleop.errors import BadInput
from safe_teleop.speech.types import Recognizer, Transcript

BACKENDS = ("pocketsphinx", "whisper", "faster_whisper")


def make_recognizer(backend: str = "pocketsphinx",
                    settings: Optional[Dict[str, Any]] = None) -> Recognizer:
    """A recogniser of ``backend`` with its settings (see each backend's Config dataclass)."""
    settings = dict(settings or {})
    try:
        if backend == "pocketsphinx":
            from safe_teleop.speech.pocketsphinx_backend import (
                PocketsphinxConfig,
                PocketsphinxRecognizer,
            )
            return PocketsphinxRecognizer(PocketsphinxConfig(**settings))
        if backend == "whisper":
            from safe_teleop.speech.whisper_backend import WhisperConfig, WhisperRecognizer
            return WhisperRecognizer(WhisperConfig(**settings))
        if backend == "faster_whisper":
            from safe_teleop.speech.faster_whisper_backend import (
                FasterWhisperConfig,
                FasterWhisperRecognizer,
            )
            return FasterWhisperRecognizer(FasterWhisperConfig(**settings))
    except TypeError as exc:
        raise BadInput("bad %s settings: %s" % (backend, exc)) from None
    raise BadInput("unknown ASR backend %r; available: %s" % (backend, ", ".join(BACKENDS)))


__all__ = ["BACKENDS", "Recognizer", "Transcript", "make_recognizer"]
