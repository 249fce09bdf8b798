"""The instruction given to LLM backends (chat endpoint, in-process GGUF)."""

import json
from typing import Dict, List, Sequence

from safe_teleop.parsing.types import KnownObject

SYSTEM = (
    "You turn a robot operator's spoken command into JSON for a collision-avoidance system. "
    "The operator names objects the robot must avoid (enable) or stop avoiding (disable), in "
    "any language. Answer with one JSON object {\"enable\": [...], \"disable\": [...]} and "
    "nothing else. Use the canonical name of a known object whenever the words refer to one "
    "(synonyms, descriptions, other languages, misheard words such as 'monster' for mustard); "
    "otherwise use the new object's noun phrase as spoken. 'all'/'everything' means every known "
    "object (to disable: every active one). 'it'/'them' means the objects the previous command "
    "referred to. 'stop avoiding X', 'don't avoid X', 'remove X' disable X. Disable only known "
    "or active objects.")

EXAMPLES = [
    ("avoid the red sauce and the yellow box",
     {"enable": ["ketchup", "yellow box"], "disable": []}),
    ("stop avoiding the monster", {"enable": [], "disable": ["mustard"]}),
]


def messages(text: str, objects: Sequence[KnownObject], active: Sequence[str],
             last: Sequence[str]) -> List[Dict[str, str]]:
    """Chat messages for one transcript."""
    known = [{"name": o.name, "description": o.description} if o.description else
             {"name": o.name} for o in objects]
    out = [{"role": "system", "content": SYSTEM}]
    example_objects = [{"name": "ketchup", "description": "red sauce bottle"},
                       {"name": "mustard"}, {"name": "yellow box"}]
    for said, answer in EXAMPLES:
        out.append({"role": "user", "content": json.dumps(
            {"known_objects": example_objects, "active": ["mustard"], "previous": [],
             "command": said})})
        out.append({"role": "assistant", "content": json.dumps(answer)})
    out.append({"role": "user", "content": json.dumps(
        {"known_objects": known, "active": list(active), "previous": list(last),
         "command": text}, ensure_ascii=False)})
    return out
