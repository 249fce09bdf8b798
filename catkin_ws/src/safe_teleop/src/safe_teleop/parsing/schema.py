"""The JSON schema of parser output and the validation of what an LLM returns."""

import json
import re
from typing import Any, Dict, List, Sequence, Tuple

import jsonschema

from safe_teleop.parsing.types import KnownObject, dedup

#: Longest object phrase accepted from an LLM (characters).
MAX_PHRASE_CHARS = 80
#: Most objects accepted in one list.
MAX_ITEMS = 16

SCHEMA: Dict[str, Any] = {
    "type": "object",
    "properties": {
        "enable": {"type": "array", "maxItems": MAX_ITEMS,
                   "items": {"type": "string", "minLength": 1, "maxLength": MAX_PHRASE_CHARS}},
        "disable": {"type": "array", "maxItems": MAX_ITEMS,
                    "items": {"type": "string", "minLength": 1, "maxLength": MAX_PHRASE_CHARS}},
    },
    "required": ["enable", "disable"],
    "additionalProperties": False,
}


class OffSchema(ValueError):
    """LLM output that is not JSON, not of the schema, or names what cannot be disabled."""


def _json_text(text: str) -> str:
    """The JSON object inside ``text``: strips a ``` fence or chatter around one {...}."""
    fenced = re.search(r"```(?:json)?\s*(\{.*?\})\s*```", text, re.DOTALL)
    if fenced:
        return fenced.group(1)
    start, end = text.find("{"), text.rfind("}")
    if start >= 0 and end > start:
        return text[start:end + 1]
    return text


def validate(text: str, objects: Sequence[KnownObject],
             active: Sequence[str]) -> Tuple[List[str], List[str]]:
    """Check an LLM answer and map names to canonical spelling (case, spaces, underscores).

    Raises OffSchema when the text is not one JSON object of SCHEMA, when a list item is
    blank, or when ``disable`` names something neither known nor active.
    """
    try:
        data = json.loads(_json_text(text))
    except (ValueError, TypeError) as exc:
        raise OffSchema("not JSON: %s" % exc) from None
    try:
        jsonschema.validate(data, SCHEMA)
    except jsonschema.ValidationError as exc:
        raise OffSchema("off schema: %s" % exc.message) from None
    canon = {}
    for name in [o.name for o in objects] + list(active):
        canon[_key(name)] = name

    def fix(items: List[str], must_be_known: bool) -> List[str]:
        out = []
        for item in items:
            if not item.strip():
                raise OffSchema("blank object name")
            name = canon.get(_key(item))
            if name is None:
                if must_be_known:
                    raise OffSchema("cannot disable %r: not a known or active object" % item)
                name = item.strip()
            out.append(name)
        return dedup(out)

    enable = fix(data["enable"], False)
    disable = fix(data["disable"], True)
    enable = [n for n in enable if n not in set(disable)]
    return enable, disable


def _key(name: str) -> str:
    return re.sub(r"[\s_\-]+", " ", name.strip().lower())
