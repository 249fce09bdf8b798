"""robot_bridge: the README robot recipe's setup steps, then the bridge (launch/robot.launch).

Run as the bridge node itself (``<node type="robot_bridge" name="safe_teleop_bridge">``), so
roslaunch starts these steps strictly before the bridge and stops the launch when one fails:

1. the robot profile (``/safe_teleop/robot``, loaded by the launch file) must match
   /robot_description: every missing link and joint is named, exit 2;
2. the bridge's end-effector links (``~controller/{left,right}_ee_link``) are the profile's;
3. capsules fitted to /robot_description (``fit-capsules --from-param``, cached by the URDF's
   hash) are set as ``~capsules``;
4. ``~collision_pairs``: generated from those capsules (``generate-pairs --from-param``,
   cached; ``--generate-args`` adds generator settings), or ``--pairs FILE``, checked against
   them (exit 2 naming the names that match no capsule);
5. the process becomes ``safe_teleop_bridge_node`` (exec, same pid) with roslaunch's
   remappings (``__name:=``, ``__log:=``), so roslaunch supervises the bridge itself.

The node name gives the namespace of steps 2-4 (``/<name>``; only a top-level node, as in the
launch file). No rospy: the master is reached over XML-RPC.
"""

import argparse
import os
import shlex
import sys
from typing import List, Optional, Sequence

from safe_teleop import cli
from safe_teleop.errors import BadInput

BRIDGE = ["rosrun", "safe_teleop_bridge", "safe_teleop_bridge_node"]


def node_namespace(argv: List[str]) -> str:
    """``/<name>`` from roslaunch's ``__name:=<name>`` (default ``/safe_teleop_bridge``)."""
    for arg in argv:
        if arg.startswith("__name:="):
            name = arg.split(":=", 1)[1].strip("/")
            if not name or "/" in name:
                raise BadInput("robot_bridge runs as a top-level node, not %r" % name)
            return "/" + name
    ns = os.environ.get("ROS_NAMESPACE", "").strip("/")
    if ns:
        raise BadInput("robot_bridge runs as a top-level node (ROS_NAMESPACE=%s)" % ns)
    return "/safe_teleop_bridge"


def _step(argv: List[str]) -> None:
    parser = cli.build_parser()
    args = parser.parse_args(argv)
    result = args._run(args)
    shown = {k: v for k, v in result.items() if k not in ("capsules", "coverage")}
    print("robot_bridge: safe-teleop %s -> %s" % (" ".join(argv), shown), flush=True)


def setup(ns: str, pairs: Optional[str], generate_args: Sequence[str] = ()) -> None:
    """Steps 1-4 (see the module docstring) for the bridge in namespace ``ns``."""
    from safe_teleop import robot_model, robot_profile
    from safe_teleop.commands.fit_capsules import set_master_param

    profile = robot_profile.master_param(robot_profile.PROFILE_PARAM)
    if not isinstance(profile, dict):
        raise BadInput("%s is not set: load config/robot.yaml (or robot_pal_gripper.yaml) "
                       "into /safe_teleop first" % robot_profile.PROFILE_PARAM)
    raw = robot_model.urdf_source(source="param")[1]
    robot_profile.require_match(profile, raw, robot_profile.PROFILE_PARAM, "/robot_description")
    ee = robot_profile.required_names(profile)["links"][1:]
    for arm, link in zip(("left", "right"), ee):
        set_master_param("%s/controller/%s_ee_link" % (ns, arm), link)
    _step(["fit-capsules", "--from-param", "--set-param", ns])  # checks the profile first
    gen = ["generate-pairs", "--from-param", "--set-param", ns]
    _step(gen + (["--use", pairs] if pairs else list(generate_args)))


def main(argv: Optional[List[str]] = None) -> None:
    argv = list(sys.argv[1:] if argv is None else argv)
    ros_args = [a for a in argv if ":=" in a]
    parser = argparse.ArgumentParser(prog="robot_bridge", description=__doc__.split("\n")[0])
    parser.add_argument("--pairs", default="",
                        help="pair list to use (checked); empty: generate the robot's own")
    parser.add_argument("--generate-args", default="",
                        help="more generate-pairs arguments, one string (e.g. '--samples 3000')")
    args = parser.parse_args([a for a in argv if ":=" not in a])
    try:
        setup(node_namespace(ros_args), args.pairs or None, shlex.split(args.generate_args))
    except BadInput as exc:
        print("robot_bridge: %s" % str(exc).replace("\n", " "), file=sys.stderr, flush=True)
        sys.exit(2)
    sys.stdout.flush()
    os.execvp(BRIDGE[0], BRIDGE + ros_args)
