"""speech_node's parameters, validated once (config/speech.yaml documents each)."""

from dataclasses import dataclass, field
from typing import Any, Dict, List

from safe_teleop.dataclass_params import check_known_keys
from safe_teleop.errors import BadInput


@dataclass
class SpeechNodeConfig:
    """backend: ASR backend. source: topic | microphone. audio_rate_hz: input rate (Hz).
    trigger: ptt | vad. max_seconds: longest utterance (s). language: "" (backend default),
    auto or ISO 639-1. warm_up: decode silence at start. device: microphone device ("" default).
    vocabulary: extra phrases. settings: backend settings. objects: known objects.
    objects_file: a YAML file of known objects (config/objects.yaml), used when neither
    ~objects nor /safe_teleop/objects is set. confidence: the confidence gate's settings
    (speech/confidence.py GateConfig; a transcript it refuses is not published)."""

    backend: str = "pocketsphinx"
    source: str = "topic"
    audio_rate_hz: int = 16000
    trigger: str = "ptt"
    max_seconds: float = 15.0
    language: str = ""
    warm_up: bool = True
    device: str = ""
    vocabulary: List[str] = field(default_factory=list)
    settings: Dict[str, Any] = field(default_factory=dict)
    objects: List[Any] = field(default_factory=list)
    objects_file: str = ""
    confidence: Dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        from safe_teleop.speech import BACKENDS

        if self.backend not in BACKENDS:
            raise BadInput("backend must be one of %s, got %r" % (", ".join(BACKENDS),
                                                                  self.backend))
        if self.source not in ("topic", "microphone"):
            raise BadInput("source must be 'topic' or 'microphone', got %r" % self.source)
        if self.trigger not in ("ptt", "vad"):
            raise BadInput("trigger must be 'ptt' or 'vad', got %r" % self.trigger)
        try:
            self.audio_rate_hz = int(self.audio_rate_hz)
            self.max_seconds = float(self.max_seconds)
        except (TypeError, ValueError):
            raise BadInput("audio_rate_hz and max_seconds must be numbers") from None
        if not 8000 <= self.audio_rate_hz <= 192000:
            raise BadInput("audio_rate_hz must be in [8000, 192000] Hz, got %d"
                           % self.audio_rate_hz)
        if not 0.5 <= self.max_seconds <= 60.0:
            raise BadInput("max_seconds must be in [0.5, 60] s, got %g" % self.max_seconds)
        if not isinstance(self.settings, dict):
            raise BadInput("settings must be a mapping")
        if not isinstance(self.vocabulary, list):
            raise BadInput("vocabulary must be a list of phrases")
        from safe_teleop.speech.confidence import GateConfig

        if not isinstance(self.confidence, dict):
            raise BadInput("confidence must be a mapping of gate settings")
        self.gate = GateConfig.from_dict(self.confidence)

    @classmethod
    def from_dict(cls, params: Dict[str, Any]) -> "SpeechNodeConfig":
        """From a parameter dict; unknown keys are an error (a typo should not pass)."""
        check_known_keys(cls, params, "speech_node")
        return cls(**params)
