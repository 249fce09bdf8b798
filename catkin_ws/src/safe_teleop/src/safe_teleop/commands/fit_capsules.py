"""``safe-teleop fit-capsules URDF --out CAPSULES.yaml``: capsules around the collision meshes."""

import argparse
from pathlib import Path
from typing import Any, Dict

from safe_teleop import capsules, robot_model
from safe_teleop.errors import BadInput

NAME = "fit-capsules"
HELP = "fit one conservative capsule per link collision element of a URDF, write them as YAML"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("urdf", type=Path,
                        help="URDF file (package:// URIs of example-robot-data are resolved)")
    parser.add_argument("--out", type=Path, required=True, help="capsules YAML to write")
    parser.add_argument("--include", nargs="+", default=["*"], metavar="GLOB",
                        help="link name patterns to fit (default: all)")
    parser.add_argument("--exclude", nargs="*", default=list(capsules.DEFAULT_EXCLUDE),
                        metavar="GLOB", help="link name patterns to skip (default: fingers, "
                        "palm, tool/sensor discs, antennas, wheels, casters)")


def run(args: argparse.Namespace) -> Dict[str, Any]:
    if not args.urdf.is_file():
        raise BadInput("URDF not found: %s" % args.urdf)
    text = args.urdf.read_text()
    # Resolve the wheel's package:// URIs to paths, as robot_model does for its own URDF.
    text = text.replace(robot_model.PACKAGE_URI_PREFIX,
                        str(robot_model.share_dir() / "example-robot-data") + "/")
    fits = capsules.fit_urdf(text, include=args.include, exclude=args.exclude)
    capsules.write_capsules(fits, args.out, source=args.urdf.name)
    return {"out": str(args.out), "count": len(fits),
            "capsules": [dict(f.as_dict(), points=f.points) for f in fits]}
