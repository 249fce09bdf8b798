"""The ASR interface: a Recognizer turns 16 kHz-ready audio into a Transcript."""

from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Sequence

import numpy as np

from safe_teleop.errors import BadInput


@dataclass
class Transcript:
    """text: what was recognised ("" when nothing). language: ISO 639-1 code ("en") or "".
    backend: which recogniser. seconds: wall time of the recognition (s)."""

    text: str
    language: str
    backend: str
    seconds: float = 0.0
    extra: Dict[str, Any] = field(default_factory=dict)

    def as_dict(self) -> Dict[str, Any]:
        out = {"text": self.text, "language": self.language, "backend": self.backend,
               "seconds": self.seconds}  # type: Dict[str, Any]
        out.update(self.extra)
        return out


def object_specs(objects: Any) -> List[str]:
    """Known objects as ``"name"`` / ``"name=description[|synonym...]"`` strings, in order, without
    repeated names, from a list of such strings, ``{name, description}`` mappings or
    KnownObjects (the ``/safe_teleop/objects`` parameter's forms). Entries that are not objects
    (no name, not text or mapping) are skipped; ``None`` or a non-list is no objects."""
    if not isinstance(objects, (list, tuple)):
        return []
    from safe_teleop.parsing.types import KnownObject

    out: List[str] = []
    seen = set()
    for item in objects:
        try:
            obj = KnownObject.parse(item)
        except BadInput:
            continue
        if obj.name in seen:
            continue
        seen.add(obj.name)
        out.append(obj.spec())
    return out


class Recognizer:
    """Base of the ASR backends.

    ``transcribe(samples, rate_hz, vocabulary, language)``: samples float32 mono at any rate;
    vocabulary: phrases the operator is likely to say (object names), used as a grammar
    (pocketsphinx) or an initial prompt (Whisper); language: "auto" or an ISO code.
    """

    name = "base"
    #: The known objects ("name" / "name=description"); see set_objects.
    objects: List[str] = []

    def set_objects(self, objects: Any) -> bool:
        """Replace the known objects (list of names, "name=description" or mappings); returns
        True when the set changed. Cheap when it did not (speech_node calls it per utterance)."""
        specs = object_specs(objects)
        if specs == list(self.objects):
            return False
        self.objects = specs
        return True

    def transcribe(self, samples: np.ndarray, rate_hz: int,
                   vocabulary: Optional[Sequence[str]] = None,
                   language: Optional[str] = None) -> Transcript:
        raise NotImplementedError

    def warm_up(self) -> float:
        """Run once on silence so the first command is not slow; returns seconds taken."""
        import time

        t0 = time.perf_counter()
        silence = np.random.default_rng(0).normal(0.0, 1e-4, 16000).astype(np.float32)
        self.transcribe(silence, 16000)
        return time.perf_counter() - t0
