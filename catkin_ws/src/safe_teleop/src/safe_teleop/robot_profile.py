"""The robot profile (config/robot*.yaml) against the robot's own URDF, without rospy.

A profile names the frames and joints the stack drives: the base frame, the two end-effector
links (the frames that track the operator's references) and the joints of every trajectory
controller. ``require_match`` refuses a profile whose names are not all in the URDF, naming
each missing link and joint, so a Hey5 profile on a PAL-gripper robot (or the reverse) stops
before anything is fitted, generated or commanded.

``master_param`` reads any parameter (dicts too) from the ROS master at ``ROS_MASTER_URI``
(``safe_teleop.ros_master``) and raises when there is no master; ``robot_model.param_from_master``
reads strings through the same call but answers None then, and caches.
"""

from pathlib import Path
from typing import Any, Dict, List, Optional

import yaml

from safe_teleop import frames, resources, ros_master
from safe_teleop.errors import BadInput

CONFIG = resources.config_dir()
PROFILE_PARAM = "/safe_teleop/robot"
PROFILE_FILES = {"hey5": "robot.yaml", "pal-gripper": "robot_pal_gripper.yaml"}


def master_param(name: str, timeout_s: float = 2.0) -> Optional[Any]:
    """Parameter ``name`` from the master at ROS_MASTER_URI; None when unset.

    Raises BadInput when ROS_MASTER_URI is unset or the master does not answer (the
    commands that need the master's profile say so; see ``robot_model.param_from_master`` for
    the lenient, cached reader)."""
    found, value = ros_master.get_param(name, "/safe_teleop_profile", timeout_s)
    return value if found else None


def profile_file(end_effector: str) -> Path:
    """config/robot.yaml (hey5) or config/robot_pal_gripper.yaml (pal-gripper)."""
    if end_effector not in PROFILE_FILES:
        raise BadInput("unknown end effector %r (one of %s)" % (end_effector,
                                                                sorted(PROFILE_FILES)))
    return CONFIG / PROFILE_FILES[end_effector]


def load_profile(path: Path) -> Dict[str, Any]:
    """The ``robot:`` mapping of a profile file (BadInput when absent or malformed)."""
    try:
        data = yaml.safe_load(Path(path).read_text()) or {}
    except (OSError, yaml.YAMLError) as exc:
        raise BadInput("cannot read robot profile %s: %s" % (path, exc)) from None
    profile = data.get("robot") if isinstance(data, dict) else None
    if not isinstance(profile, dict):
        raise BadInput("%s has no robot: mapping" % path)
    return profile


def required_names(profile: Dict[str, Any]) -> Dict[str, List[str]]:
    """{"links": [base frame, end-effector links], "joints": [every controller's joints]}."""
    ee = profile.get("ee_links") or {}
    if not isinstance(ee, dict) or not {"left", "right"} <= set(ee):
        raise BadInput("robot profile: ee_links must name left and right")
    links = [str(profile.get("base_frame", frames.BASE_FRAME)), str(ee["left"]), str(ee["right"])]
    joints = []  # type: List[str]
    for key in ("controllers", "optional_controllers"):
        for group in (profile.get(key) or {}).values():
            joints += [str(j) for j in group]
    return {"links": links, "joints": joints}


def mismatch(profile: Dict[str, Any], urdf_xml: str) -> Dict[str, List[str]]:
    """The profile's links and joints that the URDF lacks (empty lists: it matches)."""
    from safe_teleop import live_check

    have = live_check.urdf_names(urdf_xml)
    need = required_names(profile)
    return {kind: [n for n in need[kind] if n not in set(have[kind])]
            for kind in ("links", "joints")}


def require_match(profile: Dict[str, Any], urdf_xml: str, profile_where: str,
                  urdf_where: str) -> None:
    """BadInput naming every missing link and joint when the profile does not fit the URDF."""
    missing = mismatch(profile, urdf_xml)
    if not missing["links"] and not missing["joints"]:
        return
    parts = []
    if missing["links"]:
        parts.append("links %s" % ", ".join(missing["links"]))
    if missing["joints"]:
        parts.append("joints %s" % ", ".join(missing["joints"]))
    hint = ""
    if any(n.startswith("gripper_") for n in missing["links"]):
        hint = " (a Hey5 robot? load config/robot.yaml)"
    elif any(n.startswith("hand_") for n in missing["links"]):
        hint = " (a PAL-gripper robot? load config/robot_pal_gripper.yaml)"
    raise BadInput("robot profile %s (end_effector %s) does not match %s: missing %s%s"
                   % (profile_where, profile.get("end_effector", "?"), urdf_where,
                      "; ".join(parts), hint))
