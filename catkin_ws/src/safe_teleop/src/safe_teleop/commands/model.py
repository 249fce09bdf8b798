"""``safe-teleop model``: where the robot description is, its actuated joints and limits."""

import argparse
from pathlib import Path
from typing import Any, Dict

from safe_teleop import robot_model

NAME = "model"
HELP = "show the robot model (URDF path, actuated joints, limits); optionally write it resolved"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--robot", default="tiago_dual", help="model name (default tiago_dual)")
    parser.add_argument("--write", metavar="URDF", type=Path,
                        help="write the URDF with mesh URIs resolved to this file")
    parser.add_argument("--uri-style", choices=robot_model.URI_STYLES, default="file",
                        help="mesh URIs of the written URDF: file:// (rviz), plain paths "
                             "(pybullet) or package:// (default file)")


def run(args: argparse.Namespace) -> Dict[str, Any]:
    path = robot_model.urdf_path(args.robot)
    limits = robot_model.joint_limits_from_urdf(path.read_text())
    result = {
        "robot": args.robot,
        "urdf": str(path),
        "package_dir": str(robot_model.share_dir()),
        "actuated_joints": len(limits),
        "joints": [j.as_dict() for j in limits],
    }
    if args.write:
        result["written"] = str(robot_model.write_urdf(args.write, args.robot, args.uri_style))
    return result
