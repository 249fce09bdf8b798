"""A lab's known objects in a YAML file (config/objects.yaml is the template).

    objects:
      - name: support_surface          # canonical name (what ObstacleCommand carries)
        description: the table the objects stand on
        synonyms: [table, work bench]  # other names the operator may say
        color: brown                   # a colour name, or [r, g, b] in 0..1

command_node and speech_node load it (``~objects_file``) when neither ``~objects`` nor
``/safe_teleop/objects`` is set; voice.launch passes it (``objects_file:=...``).
"""

from pathlib import Path
from typing import Any, Dict, List, Union

import yaml

from safe_teleop.errors import BadInput
from safe_teleop.parsing.types import KnownObject

FIELDS = ("name", "description", "synonyms", "color", "colour")


def parse_objects(data: Any, source: str = "objects") -> List[Dict[str, Any]]:
    """The ``objects`` list of a loaded file, validated, as {name, description, synonyms,
    color} mappings (the /safe_teleop/objects form). BadInput on an unknown field, an empty or
    repeated name, or a bad synonym/colour."""
    if isinstance(data, dict):
        data = data.get("objects")
    if not isinstance(data, list):
        raise BadInput("%s: expected a list under 'objects'" % source)
    out: List[Dict[str, Any]] = []
    seen = set()
    for k, entry in enumerate(data):
        if isinstance(entry, dict):
            unknown = set(entry) - set(FIELDS)
            if unknown:
                raise BadInput("%s: object %d has unknown field(s) %s (known: %s)"
                               % (source, k, ", ".join(sorted(unknown)), ", ".join(FIELDS)))
        try:
            obj = KnownObject.parse(entry)
        except BadInput as exc:
            raise BadInput("%s: object %d: %s" % (source, k, exc)) from None
        if obj.name in seen:
            raise BadInput("%s: object name %r appears twice" % (source, obj.name))
        seen.add(obj.name)
        out.append({"name": obj.name, "description": obj.description,
                    "synonyms": list(obj.synonyms), "color": obj.color})
    return out


def load_objects_file(path: Union[str, Path]) -> List[Dict[str, Any]]:
    """Read and validate an objects file; BadInput when it is missing or malformed."""
    path = Path(path)
    if not path.is_file():
        raise BadInput("objects file not found: %s" % path)
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        raise BadInput("objects file %s is not YAML: %s" % (path, exc)) from None
    return parse_objects(data, str(path))
