"""Where the safe_teleop package's resources are: config/, scenes/, launch/ (its share folder).

``share_dir()`` is the folder that holds ``package.xml``, ``config/``, ``scenes/`` and
``launch/``; first match wins:

1. ``SAFE_TELEOP_SHARE=/path`` (a folder with ``package.xml``);
2. the source tree: this module lives in ``catkin_ws/src/safe_teleop/src/safe_teleop/``, two
   folders below the package (the devel space and the .venv use it from there);
3. a catkin install space: this module lives in ``<prefix>/lib/python3/dist-packages/
   safe_teleop/`` and the share folder is ``<prefix>/share/safe_teleop/`` (CMakeLists.txt's
   ``install`` target);
4. ``rospkg`` (``ROS_PACKAGE_PATH``), for any other layout.

Every module that reads a default file of the package asks here, never ``Path(__file__)``.
"""

import os
from pathlib import Path
from typing import List, Optional

from safe_teleop.errors import BadInput

PACKAGE = "safe_teleop"


def _is_share(folder: Path) -> bool:
    return (folder / "package.xml").is_file() and (folder / "config").is_dir()


def _candidates() -> List[Path]:
    here = Path(__file__).resolve().parent  # .../safe_teleop (the Python package)
    out = []
    override = os.environ.get("SAFE_TELEOP_SHARE")
    if override:
        out.append(Path(override))
    out.append(here.parents[1])  # source tree: catkin_ws/src/safe_teleop
    if len(here.parents) > 3:  # install space: <prefix>/lib/python3/dist-packages/safe_teleop
        out.append(here.parents[3] / "share" / PACKAGE)
    return out


def _from_rospkg() -> Optional[Path]:
    try:
        import rospkg

        return Path(rospkg.RosPack().get_path(PACKAGE))
    except Exception:  # noqa: BLE001 - rospkg missing or the package not on ROS_PACKAGE_PATH
        return None


def share_dir() -> Path:
    """The package's share folder (source tree or install space); BadInput when none is found."""
    candidates = _candidates()
    for folder in candidates:
        if _is_share(folder):
            return folder
    found = _from_rospkg()
    if found is not None and _is_share(found):
        return found
    raise BadInput("the safe_teleop package folder (package.xml, config/) is not found: looked "
                   "in %s and ROS_PACKAGE_PATH; set SAFE_TELEOP_SHARE"
                   % ", ".join(str(c) for c in candidates))


def config_dir() -> Path:
    """``<share>/config``: bridge.yaml, sim.yaml, capsules.yaml, ..."""
    return share_dir() / "config"


def scenes_dir() -> Path:
    """``<share>/scenes``: the committed replay scenes."""
    return share_dir() / "scenes"
