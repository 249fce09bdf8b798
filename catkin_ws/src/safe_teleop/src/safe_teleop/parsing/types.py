"""Data types of the command parser: known objects and the parse result."""

import json
from dataclasses import dataclass, field
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple, Union

from safe_teleop.errors import BadInput

#: Longest transcript the parser accepts (characters); longer input is rejected as garbage.
MAX_TEXT_CHARS = 2000


#: Basic colour names, and their RGB (0..1) for colours given as numbers.
COLOR_RGB = {"red": (0.8, 0.1, 0.1), "yellow": (0.9, 0.8, 0.1), "green": (0.2, 0.6, 0.2),
             "blue": (0.1, 0.3, 0.8), "gray": (0.5, 0.5, 0.5), "black": (0.05, 0.05, 0.05),
             "white": (0.95, 0.95, 0.95), "orange": (0.95, 0.5, 0.1),
             "brown": (0.5, 0.3, 0.15), "pink": (0.95, 0.6, 0.7), "purple": (0.5, 0.2, 0.6)}


def color_name(value: Any) -> str:
    """A colour as a basic English name: a name is kept (lower case), an RGB(A) list of numbers
    in [0, 1] becomes the nearest basic colour; "" for none. BadInput otherwise."""
    if value is None or value == "":
        return ""
    if isinstance(value, str):
        return value.strip().lower()
    if isinstance(value, (list, tuple)) and len(value) in (3, 4):
        try:
            rgb = [float(v) for v in value[:3]]
        except (TypeError, ValueError):
            rgb = []
        if len(rgb) == 3 and all(0.0 <= v <= 1.0 for v in rgb):
            return min(COLOR_RGB, key=lambda n: sum((a - b) ** 2 for a, b in
                                                    zip(COLOR_RGB[n], rgb)))
    raise BadInput("colour must be a name or [r, g, b(, a)] in 0..1, got %r" % (value,))


@dataclass(frozen=True)
class KnownObject:
    """An object the system knows: its canonical ``name``, an optional free-text
    ``description`` ("red sauce bottle") that the parser may match phrases against, other
    names it goes by (``synonyms``: "table", "work bench") and its ``color`` (a basic colour
    name, "" when unknown)."""

    name: str
    description: str = ""
    synonyms: Tuple[str, ...] = ()
    color: str = ""

    @staticmethod
    def parse(spec: Union[str, Dict[str, Any], "KnownObject"]) -> "KnownObject":
        """From ``"ketchup"``, ``"ketchup=red sauce bottle"``,
        ``"ketchup=red sauce bottle|catsup|tomato sauce"`` (synonyms after ``|``),
        ``{"name": ..., "description": ..., "synonyms": [...], "color": ...}`` or a
        ``KnownObject``. Raises BadInput for an empty name or a bad field."""
        if isinstance(spec, KnownObject):
            obj = spec
        elif isinstance(spec, dict):
            syn = spec.get("synonyms", []) or []
            if isinstance(syn, str):
                syn = [syn]
            if not isinstance(syn, (list, tuple)) or not all(isinstance(x, str) for x in syn):
                raise BadInput("synonyms must be a list of phrases: %r" % (spec,))
            obj = KnownObject(str(spec.get("name", "")).strip(),
                              str(spec.get("description", "") or "").strip(),
                              tuple(x.strip() for x in syn if x.strip()),
                              color_name(spec.get("color", spec.get("colour"))))
        elif isinstance(spec, str):
            name, _, rest = spec.partition("=")
            desc, *syn = rest.split("|")
            obj = KnownObject(name.strip(), desc.strip(),
                              tuple(x.strip() for x in syn if x.strip()))
        else:
            raise BadInput("object must be a name, 'name=description' or a mapping, got %r"
                           % (spec,))
        if not obj.name:
            raise BadInput("object with an empty name: %r" % (spec,))
        return obj

    def spec(self) -> str:
        """The string form: ``name``, ``name=description``, ``name=description|syn|syn``."""
        if not self.description and not self.synonyms:
            return self.name
        return "=".join([self.name, "|".join((self.description,) + self.synonyms)])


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
        """The parser output (docs/architecture.md), ``{"enable": [...], "disable": [...]}``."""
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
