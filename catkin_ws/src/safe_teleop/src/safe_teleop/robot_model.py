"""The TIAGo++ (tiago_dual) description: where it is, how its mesh URIs resolve, its joints.

The model comes from the example-robot-data wheel, installed in the venv by setup:
``<site-packages>/cmeel.prefix/share/example-robot-data/robots/tiago_description/robots/``.
Its mesh URIs read ``package://example-robot-data/...``; example-robot-data is not a ROS
package, so every consumer gets the URDF with the URIs rewritten to what it can load:

* ``"file"``: ``file:///abs/path`` — rviz, robot_state_publisher (robot_description).
* ``"path"``: ``/abs/path`` — pybullet, trimesh, coal.
* ``"package"``: unchanged — pinocchio with ``package_dirs=[share_dir()]``.

Where the URDF comes from (``urdf_source()``), first match wins, the same for every Python part:

1. ``SAFE_TELEOP_URDF=/path/robot.urdf`` (a file);
2. ``/robot_description`` on the ROS master, when ``ROS_MASTER_URI`` answers and the
   parameter is set: the robot's own URDF, as the bridge reads it (``package://`` URIs resolved
   with rospkg for "path"/"file", ``file://`` stripped for "path");
3. the example-robot-data wheel (the offline fallback; ``SAFE_TELEOP_URDF_SOURCE=wheel``
   skips step 2, which ``scripts/robot_description`` does so that it never reads back its own
   output).
"""

import hashlib
import os
import re
import site
import sys
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Dict, List, Optional, Tuple

from safe_teleop import ros_master
from safe_teleop.errors import BadInput

PACKAGE_URI_PREFIX = "package://example-robot-data/"
URDF_RELATIVE = Path("example-robot-data/robots/tiago_description/robots")
URI_STYLES = ("file", "path", "package")
ROBOT_DESCRIPTION_PARAM = "/robot_description"
SOURCES = ("auto", "param", "wheel")
_MASTER_CACHE = {}  # type: Dict[str, Optional[str]]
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


def param_from_master(name: str = ROBOT_DESCRIPTION_PARAM, timeout_s: float = 1.0,
                      cached: bool = True) -> Optional[str]:
    """A string parameter from the ROS master at ``ROS_MASTER_URI``, or None.

    None when ``ROS_MASTER_URI`` is unset, the master does not answer within ``timeout_s``
    or the parameter is not set (no rospy needed). Answers are cached per process unless
    ``cached`` is False (a robot's description does not change while a node runs).
    """
    uri = os.environ.get("ROS_MASTER_URI", "")
    if not uri:
        return None
    key = uri + " " + name
    if cached and key in _MASTER_CACHE:
        return _MASTER_CACHE[key]
    try:  # unlike robot_profile.master_param, no master is not an error here: None
        found, value = ros_master.get_param(name, "/safe_teleop_model", timeout_s)
    except ValueError:  # BadInput (no master, no answer) or a malformed ROS_MASTER_URI
        found, value = False, None
    result = value if found and isinstance(value, str) and value.strip() else None
    _MASTER_CACHE[key] = result
    return result


def _source_setting(source: Optional[str]) -> str:
    source = source or os.environ.get("SAFE_TELEOP_URDF_SOURCE", "auto") or "auto"
    if source not in SOURCES:
        raise BadInput("URDF source must be one of %s, not %r" % (SOURCES, source))
    return source


def urdf_source(model: str = "tiago_dual", source: Optional[str] = None) -> Tuple[str, str]:
    """(where, raw URDF text): where is ``SAFE_TELEOP_URDF``, ``/robot_description`` or
    ``example-robot-data`` (see the module docstring for the order)."""
    source = _source_setting(source)
    override = os.environ.get("SAFE_TELEOP_URDF")
    if override:
        path = Path(override)
        if not path.is_file():
            raise BadInput("SAFE_TELEOP_URDF=%s is not a file" % override)
        return "SAFE_TELEOP_URDF", path.read_text()
    if source in ("auto", "param"):
        text = param_from_master(ROBOT_DESCRIPTION_PARAM)
        if text is not None:
            return ROBOT_DESCRIPTION_PARAM, text
        if source == "param":
            raise BadInput("%s is not set (or no ROS master at ROS_MASTER_URI=%s)"
                           % (ROBOT_DESCRIPTION_PARAM, os.environ.get("ROS_MASTER_URI", "")))
    return "example-robot-data", wheel_urdf_path(model).read_text()


def wheel_urdf_path(model: str = "tiago_dual") -> Path:
    """Path of ``model``'s URDF in the example-robot-data wheel (package:// URIs)."""
    path = share_dir() / URDF_RELATIVE / ("%s.urdf" % model)
    if not path.is_file():
        raise BadInput("no URDF for robot model %r at %s" % (model, path))
    return path


def urdf_path(model: str = "tiago_dual", source: Optional[str] = None) -> Path:
    """A file holding the URDF in use (``urdf_source``): ``SAFE_TELEOP_URDF`` itself, the
    wheel's file, or /robot_description written once to a temp file named by its hash."""
    where, text = urdf_source(model, source)
    if where == "SAFE_TELEOP_URDF":
        return Path(os.environ["SAFE_TELEOP_URDF"])
    if where == "example-robot-data":
        return wheel_urdf_path(model)
    out = Path(tempfile.gettempdir()) / ("safe_teleop_robot_description_%s.urdf" % urdf_hash(text))
    if not out.is_file():
        out.write_text(text)
    return out


def urdf_hash(text: str) -> str:
    """First 16 hex digits of the SHA-256 of a URDF string (the capsule cache key)."""
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


def _package_path(package: str) -> Optional[str]:
    if package == "example-robot-data":
        return str(share_dir() / "example-robot-data")
    try:
        import rospkg

        return rospkg.RosPack().get_path(package)
    except Exception:  # noqa: BLE001 - rospkg missing or package unknown: leave the URI
        return None


def resolve_uris(text: str, uri_style: str = "path") -> str:
    """Mesh URIs of a URDF in ``uri_style``: ``package://P/x`` -> P's folder (the wheel for
    example-robot-data, rospkg for ROS packages), ``file:///x`` -> ``/x`` for "path"."""
    if uri_style not in URI_STYLES:
        raise BadInput("uri_style must be one of %s, not %r" % (URI_STYLES, uri_style))
    if uri_style == "package":
        return text
    found = {}  # type: Dict[str, Optional[str]]

    def package(match: "re.Match") -> str:
        name = match.group(1)
        if name not in found:
            found[name] = _package_path(name)
        root = found[name]
        if root is None:
            return match.group(0)
        return ("file://" if uri_style == "file" else "") + root + "/"

    text = re.sub(r"package://([^/\"']+)/", package, text)
    if uri_style == "path":
        text = text.replace("file://", "")
    return text


def urdf_text(model: str = "tiago_dual", uri_style: str = "file",
              source: Optional[str] = None) -> str:
    """The URDF in use (``urdf_source``) with its mesh URIs in ``uri_style``."""
    if uri_style not in URI_STYLES:
        raise BadInput("uri_style must be one of %s, not %r" % (URI_STYLES, uri_style))
    _where, text = urdf_source(model, source)
    return resolve_uris(text, uri_style)


def write_urdf(out_path: Path, model: str = "tiago_dual", uri_style: str = "file",
               source: Optional[str] = None) -> Path:
    """Write the resolved URDF to ``out_path`` (folders created) and return the path."""
    out_path = Path(out_path)
    out_path.parent.mkdir(parents=True, exist_ok=True)
    out_path.write_text(urdf_text(model, uri_style, source))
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
    parser.add_argument("--source", choices=SOURCES, default="wheel",
                        help="wheel (default: never reads /robot_description back), auto, param")
    args = parser.parse_args(argv)
    try:
        sys.stdout.write(urdf_text(args.robot, args.uri_style, args.source))
    except BadInput as exc:
        sys.stderr.write("robot_description: %s\n" % exc)
        sys.exit(2)
