"""The TIAGo++ (tiago_dual) description: where it is, how its mesh URIs resolve, its joints.

The model comes from the example-robot-data wheel, installed in the venv by setup:
``<site-packages>/cmeel.prefix/share/example-robot-data/robots/tiago_description/robots/``.
Its mesh URIs read ``package://example-robot-data/...``; example-robot-data is not a ROS
package, so every consumer gets the URDF with the URIs rewritten to what it can load:

* ``"file"``: ``file:///abs/path`` — rviz, robot_state_publisher (robot_description).
* ``"path"``: ``/abs/path`` — pybullet, trimesh, coal.
* ``"package"``: unchanged — pinocchio with ``package_dirs=[share_dir()]``.

On a real robot the description can come from anywhere: ``SAFE_TELEOP_URDF`` overrides the path.
"""

import os
import site
import sys
import xml.etree.ElementTree as ET
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Dict, List, Optional

from safe_teleop.errors import BadInput

PACKAGE_URI_PREFIX = "package://example-robot-data/"
URDF_RELATIVE = Path("example-robot-data/robots/tiago_description/robots")
URI_STYLES = ("file", "path", "package")
# Joint types that take a coordinate (URDF "floating"/"planar" never occur in tiago_dual).
ACTUATED_TYPES = ("revolute", "continuous", "prismatic")


@dataclass(frozen=True)
class JointLimit:
    """One actuated joint as the URDF states it (SI units: rad or m, rad/s or m/s, N·m or N)."""

    name: str
    type: str
    lower: float  # rad or m; -inf for continuous joints
    upper: float  # rad or m; +inf for continuous joints
    velocity: float  # rad/s or m/s
    effort: float  # N·m or N

    def as_dict(self) -> Dict[str, object]:
        """The limit as a JSON-ready dict (infinities become None)."""
        out = asdict(self)
        for key in ("lower", "upper"):
            if out[key] in (float("inf"), float("-inf")):
                out[key] = None
        return out


def _candidate_site_dirs() -> List[Path]:
    dirs = []
    for entry in list(sys.path) + site.getsitepackages() + [site.getusersitepackages()]:
        if entry:
            dirs.append(Path(entry))
    return dirs


def share_dir() -> Path:
    """The ``cmeel.prefix/share`` folder that holds example-robot-data (package dir for URIs)."""
    for base in _candidate_site_dirs():
        share = base / "cmeel.prefix" / "share"
        if (share / URDF_RELATIVE).is_dir():
            return share
    raise BadInput(
        "example-robot-data not found on sys.path: run scripts/setup.sh "
        "(it installs the example-robot-data wheel into .venv)")


def urdf_path(model: str = "tiago_dual") -> Path:
    """Path of the URDF for ``model`` (``SAFE_TELEOP_URDF`` wins when set)."""
    override = os.environ.get("SAFE_TELEOP_URDF")
    if override:
        path = Path(override)
        if not path.is_file():
            raise BadInput("SAFE_TELEOP_URDF=%s is not a file" % override)
        return path
    path = share_dir() / URDF_RELATIVE / ("%s.urdf" % model)
    if not path.is_file():
        raise BadInput("no URDF for robot model %r at %s" % (model, path))
    return path


def urdf_text(model: str = "tiago_dual", uri_style: str = "file") -> str:
    """The URDF of ``model`` with its mesh URIs in ``uri_style`` (see the module docstring)."""
    if uri_style not in URI_STYLES:
        raise BadInput("uri_style must be one of %s, not %r" % (URI_STYLES, uri_style))
    text = urdf_path(model).read_text()
    if uri_style == "package":
        return text
    root = str(share_dir() / "example-robot-data") + "/"
    replacement = ("file://" + root) if uri_style == "file" else root
    return text.replace(PACKAGE_URI_PREFIX, replacement)


def write_urdf(out_path: Path, model: str = "tiago_dual", uri_style: str = "file") -> Path:
    """Write the resolved URDF to ``out_path`` (folders created) and return the path."""
    out_path = Path(out_path)
    out_path.parent.mkdir(parents=True, exist_ok=True)
    out_path.write_text(urdf_text(model, uri_style))
    return out_path


def _float(value: Optional[str], default: float) -> float:
    return default if value is None else float(value)


def joint_limits_from_urdf(text: str) -> List[JointLimit]:
    """Actuated joints of a URDF string, in document order.

    Raises BadInput on malformed XML or a revolute/prismatic joint without ``<limit>``.
    """
    try:
        root = ET.fromstring(text)
    except ET.ParseError as exc:
        raise BadInput("URDF is not valid XML: %s" % exc) from exc
    limits = []
    for joint in root.findall("joint"):
        jtype = joint.get("type", "")
        if jtype not in ACTUATED_TYPES:
            continue
        name = joint.get("name", "")
        limit = joint.find("limit")
        if limit is None and jtype != "continuous":
            raise BadInput("joint %s (%s) has no <limit>" % (name, jtype))
        attrs = limit.attrib if limit is not None else {}
        if jtype == "continuous":
            lower, upper = float("-inf"), float("inf")
        else:
            lower, upper = _float(attrs.get("lower"), 0.0), _float(attrs.get("upper"), 0.0)
        limits.append(JointLimit(name=name, type=jtype, lower=lower, upper=upper,
                                 velocity=_float(attrs.get("velocity"), 0.0),
                                 effort=_float(attrs.get("effort"), 0.0)))
    return limits


def main(argv: Optional[List[str]] = None) -> None:
    """Print the resolved URDF on stdout (for ``<param command=...>`` in launch files)."""
    import argparse

    parser = argparse.ArgumentParser(description="Print the robot's URDF with resolved mesh URIs.")
    parser.add_argument("--robot", default="tiago_dual")
    parser.add_argument("--uri-style", choices=URI_STYLES, default="file")
    args = parser.parse_args(argv)
    try:
        sys.stdout.write(urdf_text(args.robot, args.uri_style))
    except BadInput as exc:
        sys.stderr.write("robot_description: %s\n" % exc)
        sys.exit(2)
