"""Parameter dataclasses built from mappings (YAML files, ROS parameters)."""

import dataclasses
from typing import Any, Mapping

from safe_teleop.errors import BadInput


def check_known_keys(cls: Any, values: Mapping[str, Any], what: str) -> None:
    """BadInput naming the unknown keys of ``values`` (not fields of dataclass ``cls``).

    A misspelt parameter must stop a node at start rather than silently take its default.
    """
    known = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(set(values) - known)
    if unknown:
        raise BadInput("unknown %s parameter(s): %s; known: %s"
                       % (what, ", ".join(unknown), ", ".join(sorted(known))))
