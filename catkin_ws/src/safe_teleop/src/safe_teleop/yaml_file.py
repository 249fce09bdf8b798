"""Reading YAML files with the errors a user can act on."""

from pathlib import Path
from typing import Any, Union

import yaml

from safe_teleop.errors import BadInput


def read_yaml(path: Union[str, Path], what: str) -> Any:
    """The parsed content of the YAML file ``path`` (None for an empty file).

    ``what`` names the file in errors ("workspace file", ...): BadInput when the file does not
    exist, cannot be decoded or is not valid YAML.
    """
    p = Path(path)
    if not p.is_file():
        raise BadInput("%s %s does not exist" % (what, p))
    try:
        return yaml.safe_load(p.read_text())
    except (yaml.YAMLError, UnicodeDecodeError) as exc:
        raise BadInput("%s %s is not valid YAML: %s"
                       % (what, p, str(exc).replace("\n", " "))) from None
