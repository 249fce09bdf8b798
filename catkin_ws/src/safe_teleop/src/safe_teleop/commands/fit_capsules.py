"""``safe-teleop fit-capsules``: capsules around a URDF's collision meshes (the bridge's shapes).

    safe-teleop fit-capsules --urdf ROBOT.urdf --out CAPSULES.yaml   # any URDF file
    safe-teleop fit-capsules ROBOT.urdf --out CAPSULES.yaml          # the same (old spelling)
    safe-teleop fit-capsules --from-param --set-param /safe_teleop_bridge
        # the running robot's /robot_description, fitted once and cached by its hash in
        # ~/.ros/safe_teleop/capsules/, loaded as /safe_teleop_bridge/capsules for the bridge;
        # a robot profile on the master (/safe_teleop/robot) must match that URDF (exit 2
        # naming every missing link and joint)

Mesh URIs: ``package://`` resolves through rospkg (ROS_PACKAGE_PATH) or the example-robot-data
wheel, ``file://`` and plain paths as they are. Prints the capsules and, with --coverage, the
fraction of each link's collision-mesh vertices inside its capsules.
"""

import argparse
from pathlib import Path
from typing import Any, Dict

from safe_teleop import capsules, robot_model, ros_master
from safe_teleop.errors import BadInput

NAME = "fit-capsules"
HELP = "fit one conservative capsule per link collision element of a URDF, write them as YAML"
DEFAULT_CACHE = Path("~/.ros/safe_teleop/capsules")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("urdf_file", type=Path, nargs="?", metavar="URDF",
                        help="URDF file (same as --urdf)")
    parser.add_argument("--urdf", type=Path, default=None, help="URDF file to fit")
    parser.add_argument("--from-param", action="store_true",
                        help="fit the URDF in /robot_description on the ROS master")
    parser.add_argument("--out", type=Path, default=None,
                        help="capsules YAML to write (default: the cache file)")
    parser.add_argument("--cache", type=Path, default=DEFAULT_CACHE,
                        help="cache folder, files named by the URDF's hash (default %(default)s)")
    parser.add_argument("--set-param", default="", metavar="NS",
                        help="also set NS/capsules on the ROS master (e.g. /safe_teleop_bridge)")
    parser.add_argument("--coverage", action="store_true",
                        help="report the capsule coverage of each link's collision mesh")
    parser.add_argument("--include", nargs="+", default=["*"], metavar="GLOB",
                        help="link name patterns to fit (default: all)")
    parser.add_argument("--exclude", nargs="*", default=list(capsules.DEFAULT_EXCLUDE),
                        metavar="GLOB", help="link name patterns to skip (default: fingers, "
                        "palm, tool/sensor discs, antennas, wheels, casters)")


def set_master_param(name: str, value: Any) -> None:
    """Set one parameter on the ROS master at ROS_MASTER_URI (BadInput when unreachable)."""
    ros_master.set_param(name, value, "/safe_teleop_fit_capsules")


def run(args: argparse.Namespace) -> Dict[str, Any]:
    chosen = [x for x in (args.urdf_file, args.urdf) if x is not None]
    if len(chosen) + int(args.from_param) != 1:
        raise BadInput("give exactly one of URDF, --urdf FILE or --from-param")
    if args.from_param:
        where, raw = "/robot_description", robot_model.urdf_source(source="param")[1]
        _check_profile(raw)
    else:
        path = chosen[0]
        if not path.is_file():
            raise BadInput("URDF not found: %s" % path)
        where, raw = str(path), path.read_text()
    text = robot_model.resolve_uris(raw, "path")
    label = "/robot_description" if args.from_param else chosen[0].name
    cache_path, caps, hit = capsules.fit_cached(text, args.cache, args.include, args.exclude,
                                                source=label)
    out = cache_path
    if args.out is not None:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(cache_path.read_text())
        out = args.out
    result = {"out": str(out), "urdf": where, "urdf_sha256_16": robot_model.urdf_hash(raw),
              "cache": str(cache_path), "cached": hit, "count": len(caps),
              "capsules": caps}  # type: Dict[str, Any]
    if args.set_param:
        name = args.set_param.rstrip("/") + "/capsules"
        set_master_param(name, caps)
        result["param"] = name
    if args.coverage:
        cover = capsules.coverage(text, caps, links=sorted({str(c["link"]) for c in caps}))
        result["coverage"] = cover
        result["min_inside"] = min((v["inside"] for v in cover.values()), default=0.0)
    return result


def _check_profile(raw: str) -> None:
    """The robot profile on the master, when loaded, must name links and joints of ``raw``
    (BadInput naming each missing one): a Hey5 profile on a PAL-gripper URDF stops here."""
    from safe_teleop import robot_profile

    profile = robot_profile.master_param(robot_profile.PROFILE_PARAM)
    if isinstance(profile, dict):
        robot_profile.require_match(profile, raw, robot_profile.PROFILE_PARAM,
                                    "/robot_description")

