"""Data types of the command parser: known objects and the parse result."""

import json
from dataclasses import dataclass, field
from typing import Any, Dict, Iterable, List, Optional, Sequence, Union

from safe_teleop.errors import BadInput

#: Longest transcript the parser accepts (characters); longer input is rejected as garbage.
MAX_TEXT_CHARS = 2000


@dataclass(frozen=True)
class KnownObject:
    """An object the system knows: its canonical ``name`` and an optional free-text
    ``description`` ("red sauce bottle") that the parser may match phrases against."""

    name: str
    description: str = ""

    @staticmethod
    def parse(spec: Union[str, Dict[str, Any], "KnownObject"]) -> "KnownObject":
        """From ``"ketchup"``, ``"ketchup=red sauce bottle"``, ``{"name": ..., "description": ...}``
        or a ``KnownObject``. Raises BadInput for an empty name."""
        if isinstance(spec, KnownObject):
            obj = spec
        elif isinstance(spec, dict):
            obj = KnownObject(str(spec.get("name", "")).strip(),
                              str(spec.get("description", "") or "").strip())
        elif isinstance(spec, str):
            name, _, desc = spec.partition("=")
            obj = KnownObject(name.strip(), desc.strip())
        else:
            raise BadInput("object must be a name, 'name=description' or a mapping, got %r"
                           % (spec,))
        if not obj.name:
            raise BadInput("object with an empty name: %r" % (spec,))
        return obj


def known_objects(specs: Optional[Iterable[Any]]) -> List[KnownObject]:
    """Normalise a list of object specs (see KnownObject.parse), dropping duplicate names."""
    out: List[KnownObject] = []
    seen = set()
    for spec in specs or []:
        obj = KnownObject.parse(spec)
        if obj.name not in seen:
            seen.add(obj.name)
            out.append(obj)
    return out


def check_text(text: Any) -> str:
    """The transcript as a str; BadInput when it is not text or absurdly long."""
    if not isinstance(text, str):
        raise BadInput("transcript must be text, got %s" % type(text).__name__)
    if len(text) > MAX_TEXT_CHARS:
        raise BadInput("transcript of %d characters is longer than %d"
                       % (len(text), MAX_TEXT_CHARS))
    return text


@dataclass
class ParseResult:
    """What the parser made of one transcript.

    ``enable``/``disable``: canonical names of known objects, or new noun phrases as spoken.
    ``backend``: the backend that produced the answer (``lexicon`` when an LLM failed and the
    lexicon answered instead; ``requested`` is then the one asked for and ``error`` says why).
    ``raw``: the producing backend's JSON text. ``seconds``: wall time of the whole parse (s).
    """

    enable: List[str]
    disable: List[str]
    backend: str
    raw: str = ""
    seconds: float = 0.0
    requested: str = ""
    error: Optional[str] = None
    extra: Dict[str, Any] = field(default_factory=dict)
    #: how the lexicon resolved object phrases: "lexicon" or "semantic" (embeddings); "" when
    #: an LLM answered
    resolver: str = ""

    def as_dict(self) -> Dict[str, Any]:
        out = {"enable": list(self.enable), "disable": list(self.disable),
               "backend": self.backend, "seconds": self.seconds, "raw": self.raw,
               "requested": self.requested or self.backend}  # type: Dict[str, Any]
        if self.error:
            out["error"] = self.error
        if self.resolver:
            out["resolver"] = self.resolver
        if self.extra.get("semantic"):
            out["semantic"] = list(self.extra["semantic"])
        return out

    def command_json(self) -> str:
        """The DESIGN.md parser output, ``{"enable": [...], "disable": [...]}``."""
        return json.dumps({"enable": list(self.enable), "disable": list(self.disable)})


def dedup(items: Sequence[str]) -> List[str]:
    """Items in first-seen order without repeats."""
    seen = set()
    out = []
    for item in items:
        if item not in seen:
            seen.add(item)
            out.append(item)
    return out
