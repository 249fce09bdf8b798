"""``safe-teleop doctor``: check that this installation is whole, or (``--live``) the robot.

Loads the robot model through pinocchio, pybullet and urdfdom and checks they agree, checks
that the messages import and that moveit_msgs/CollisionObject has the ROS Noetic md5sum.
With ``--live``: the checks of ``safe_teleop.live_check`` on the running graph (links, tf,
controllers, capsule coverage per link). Exits 0 when everything is fine and 1 (with the same
JSON) when something is not.
"""

import argparse
import sys
import tempfile
import time
from pathlib import Path
from typing import Any, Dict

from safe_teleop import model_check, robot_model

NAME = "doctor"
HELP = "check the installation: messages, md5sums, robot model across pinocchio/pybullet/urdfdom"

# moveit_msgs 0.11.x (ROS Noetic): what `rosmsg md5 moveit_msgs/CollisionObject` prints there.
NOETIC_COLLISION_OBJECT_MD5 = "dbba710596087da521c07564160dfccb"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--robot", default="tiago_dual", help="model name (default tiago_dual)")
    parser.add_argument("--live", action="store_true",
                        help="check the running robot or twin (ROS_MASTER_URI): links, tf, "
                        "controllers, capsule coverage per link")
    parser.add_argument("--timeout", type=float, default=5.0,
                        help="seconds to wait for tf and /joint_states with --live")
    parser.add_argument("--min-coverage", type=float, default=1.0,
                        help="fraction of each link's collision-mesh vertices its capsules "
                        "must contain (--live, default 1.0)")
    parser.add_argument("--end-effector", choices=["hey5", "pal-gripper"], default=None,
                        help="robot profile to check against (default: /safe_teleop/robot, "
                        "else hey5)")


def _check_messages() -> Dict[str, Any]:
    try:
        from moveit_msgs.msg import CollisionObject

        import safe_teleop_msgs.msg  # noqa: F401
    except ImportError as exc:
        return {"ok": False, "error": "messages do not import (%s): run scripts/setup.sh" % exc}
    md5 = CollisionObject._md5sum
    return {"ok": md5 == NOETIC_COLLISION_OBJECT_MD5, "collision_object_md5": md5,
            "expected_md5": NOETIC_COLLISION_OBJECT_MD5}


def _check_model(robot: str) -> Dict[str, Any]:
    text = robot_model.urdf_path(robot).read_text()  # /robot_description when a master has it
    reference = {j.name: j for j in robot_model.joint_limits_from_urdf(text)}
    problems = []
    timings = {}
    with tempfile.TemporaryDirectory() as tmp:
        path_urdf = robot_model.write_urdf(Path(tmp) / "robot.urdf", robot, "path")
        loaders = [("pinocchio", lambda: model_check.limits_pinocchio(path_urdf)),
                   ("pybullet", lambda: model_check.limits_pybullet(path_urdf)),
                   ("urdfdom", lambda: model_check.limits_urdfdom(text))]
        for label, load in loaders:
            start = time.perf_counter()
            try:
                loaded = load()
            except ImportError as exc:
                problems.append("%s does not import: %s" % (label, exc))
                continue
            timings[label] = round(time.perf_counter() - start, 3)
            # pinocchio has no velocity limit for continuous joints without <limit>.
            problems += model_check.compare(reference, loaded, label)
    return {"ok": not problems, "actuated_joints": len(reference), "problems": problems,
            "load_seconds": timings}


def run(args: argparse.Namespace) -> Dict[str, Any]:
    if args.live:
        from safe_teleop import live_check

        result = live_check.run_live(args.timeout, args.min_coverage, args.end_effector)
        if not result["ok"]:
            import json
            print(json.dumps(result), file=sys.stdout if getattr(args, "json", False)
                  else sys.stderr)
            sys.exit(1)
        return result
    result = {"messages": _check_messages(), "model": _check_model(args.robot)}
    result["ok"] = all(part["ok"] for part in result.values())
    if not result["ok"]:
        # Still a JSON answer on stdout, but a failing exit code for scripts.
        import json
        print(json.dumps(result), file=sys.stdout if args.json else sys.stderr)
        sys.exit(1)
    return result
