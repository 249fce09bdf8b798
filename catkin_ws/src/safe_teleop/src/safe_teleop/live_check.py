"""``safe-teleop doctor --live``: is the running robot (or the twin) what the bridge needs?

Checks, on the ROS master at ROS_MASTER_URI:

* ``description``: /robot_description is set and parses;
* ``links``: every link the bridge needs is in it: the base frame, the end-effector links
  (the bridge's ``controller/{left,right}_ee_link`` or the robot profile's) and each link its
  capsules are attached to; ``joints``: every joint of the profile's controllers;
* ``tf``: ``<world_frame> -> base_footprint`` and ``-> each end-effector link`` resolve;
* ``controllers``: each trajectory controller's command topic has a subscriber, and
  /joint_states carries every controlled joint (ros_control's controller_manager, when there,
  is asked which controllers run);
* ``coverage``: per link, the fraction of its collision-mesh vertices inside its capsules
  (the capsules the bridge loaded, ``/safe_teleop_bridge/capsules``, else config/capsules.yaml)
  and how far the worst vertex lies outside (m);
* ``pairs``: every self-collision pair pattern (the bridge's ``collision_pairs``, else
  config/collision_pairs.yaml) matches at least one capsule on each side (a pattern that
  matches nothing, e.g. ``hand_*_safety_box`` on a PAL-gripper URDF, is protection missing);
  capsules in no pair are listed;
* ``bridge`` (information): the latest /safe_teleop/controller_status, state by name.

The robot profile (end-effector links, controllers and their joints) is ``/safe_teleop/robot``
(config/robot.yaml or robot_pal_gripper.yaml), else the Hey5 defaults of config/robot.yaml.
"""

import xml.etree.ElementTree as ET
from typing import Any, Dict, List, Optional

import yaml

from safe_teleop import capsules, frames, resources, robot_model
from safe_teleop.errors import BadInput

CONFIG = resources.config_dir()  # source tree or install space
STATE_NAMES = {0: "RUNNING", 1: "IDLE", 2: "WAITING_FOR_STATE", 3: "HALT_STALE_REFERENCE",
               4: "HALT_STALE_JOINT_STATE", 5: "HALT_QP_FAILURE", 6: "HALT_BAD_INPUT",
               7: "HALT_TRACKING_DIVERGED"}  # 7: the controller part's closed-loop check


def default_profile(end_effector: str = "hey5") -> Dict[str, Any]:
    """The robot profile of config/robot.yaml (hey5) or config/robot_pal_gripper.yaml."""
    from safe_teleop import robot_profile

    return robot_profile.load_profile(robot_profile.profile_file(end_effector))


def urdf_names(urdf_xml: str) -> Dict[str, List[str]]:
    """{"links": [...], "joints": [...]} of a URDF string (BadInput if it does not parse)."""
    try:
        root = ET.fromstring(urdf_xml)
    except ET.ParseError as exc:
        raise BadInput("robot_description is not valid XML: %s" % exc) from exc
    return {"links": [e.get("name", "") for e in root.findall("link")],
            "joints": [e.get("name", "") for e in root.findall("joint")]}


def needed_links(profile: Dict[str, Any], ee_links: Dict[str, str],
                 caps: List[Dict[str, Any]]) -> List[str]:
    """Links the bridge needs: base frame, end effectors, every capsule's link."""
    out = {str(profile.get("base_frame", frames.BASE_FRAME))}
    out.update(ee_links.values())
    out.update(str(c["link"]) for c in caps)
    return sorted(out)


def controller_joints(profile: Dict[str, Any]) -> Dict[str, List[str]]:
    """Controller name -> joints (required controllers only)."""
    return {str(k): [str(j) for j in v] for k, v in (profile.get("controllers") or {}).items()}


def check_names(needed: List[str], present: List[str]) -> Dict[str, Any]:
    """ok when every needed name is present; the missing ones listed."""
    missing = sorted(set(needed) - set(present))
    return {"ok": not missing, "needed": len(needed), "missing": missing}


def check_pairs(caps: List[Dict[str, Any]], pairs: List[List[str]],
                exclude: List[List[str]]) -> Dict[str, Any]:
    """Pattern pairs against capsule names: empty patterns (fail) and unpaired capsules (info).

    Semantics of collision_pairs.yaml: every capsule matching A is paired with every capsule
    matching B, never two capsules of one link; ``exclude`` removes pairs (either order).
    """
    import fnmatch

    names = {str(c["name"]): str(c["link"]) for c in caps}
    empty = sorted({pat for pair in pairs for pat in pair[:2]
                    if not fnmatch.filter(list(names), pat)})
    expanded = set()
    for a_pat, b_pat in (tuple(pr[:2]) for pr in pairs):
        for a in fnmatch.filter(list(names), a_pat):
            for b in fnmatch.filter(list(names), b_pat):
                if a == b or names[a] == names[b]:
                    continue
                if any((fnmatch.fnmatch(a, x) and fnmatch.fnmatch(b, y))
                       or (fnmatch.fnmatch(b, x) and fnmatch.fnmatch(a, y))
                       for x, y in (tuple(e[:2]) for e in exclude)):
                    continue
                expanded.add(tuple(sorted((a, b))))
    paired = {n for pr in expanded for n in pr}
    return {"ok": not empty and bool(expanded), "pairs": len(expanded),
            "patterns_matching_nothing": empty,
            "capsules_in_no_pair": sorted(set(names) - paired)}


def run_live(timeout_s: float = 5.0, min_coverage: float = 1.0,
             end_effector: Optional[str] = None) -> Dict[str, Any]:
    """Every check above against the running graph (the rospy shell of this module)."""
    import rosgraph
    import rospy
    import tf2_ros

    master = rosgraph.Master("/safe_teleop_doctor")
    try:
        master.getPid()
    except Exception as exc:  # noqa: BLE001 - socket errors of every kind
        raise BadInput("no ROS master at %s: %s" % (rosgraph.get_master_uri(), exc)) from None
    rospy.init_node("safe_teleop_doctor", anonymous=True, disable_signals=True)
    result = {}  # type: Dict[str, Any]
    # -- profile, description
    profile = rospy.get_param("/safe_teleop/robot", None)
    profile_source = "/safe_teleop/robot"
    if not isinstance(profile, dict) or end_effector:
        profile = default_profile(end_effector or "hey5")
        profile_source = "config (%s)" % (end_effector or "hey5")
    world = frames.world_frame(lambda name, default: default if name.startswith("~")
                               else rospy.get_param(name, default))
    try:
        raw = robot_model.urdf_source(source="param")[1]
        names = urdf_names(raw)
        result["description"] = {"ok": True, "links": len(names["links"]),
                                 "joints": len(names["joints"]),
                                 "sha256_16": robot_model.urdf_hash(raw)}
    except BadInput as exc:
        result["description"] = {"ok": False, "error": str(exc)}
        result["ok"] = False
        return result
    ee = dict(profile.get("ee_links") or {})
    for arm in ("left", "right"):
        value = rospy.get_param("/safe_teleop_bridge/controller/%s_ee_link" % arm, None)
        if isinstance(value, str) and value:
            ee[arm] = value
    caps_param = rospy.get_param("/safe_teleop_bridge/capsules", None)
    if isinstance(caps_param, list) and caps_param:
        caps, caps_source = caps_param, "/safe_teleop_bridge/capsules"
    else:
        caps = capsules.load_capsules(CONFIG / "capsules.yaml")
        caps_source = "config/capsules.yaml (the bridge is not running or has none)"
    result["profile"] = {"source": profile_source, "world_frame": world, "ee_links": ee,
                         "capsules": caps_source}
    result["links"] = check_names(needed_links(profile, ee, caps), names["links"])
    groups = controller_joints(profile)
    result["joints"] = check_names(sorted({j for js in groups.values() for j in js}),
                                   names["joints"])
    # -- tf
    buffer = tf2_ros.Buffer(rospy.Duration(10.0))
    tf2_ros.TransformListener(buffer)
    base = str(profile.get("base_frame", frames.BASE_FRAME))
    tf_out = {}
    for child in [base] + sorted(set(ee.values())):
        try:
            buffer.lookup_transform(world, child, rospy.Time(0), rospy.Duration(timeout_s))
            tf_out["%s -> %s" % (world, child)] = "ok"
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException,
                tf2_ros.ExtrapolationException, tf2_ros.TimeoutException) as exc:
            tf_out["%s -> %s" % (world, child)] = frames.missing_frame_message(world, child,
                                                                                str(exc))
    result["tf"] = {"ok": all(v == "ok" for v in tf_out.values()), "transforms": tf_out}
    # -- controllers
    _pubs, subs, _srvs = master.getSystemState()
    subscribers = {topic: nodes for topic, nodes in subs}
    pattern = str(profile.get("command_topic", "/{controller}/command"))
    ctrl = {}
    for name in sorted(groups):
        topic = pattern.format(controller=name)
        ctrl[name] = {"topic": topic, "subscribers": sorted(subscribers.get(topic, []))}
    from sensor_msgs.msg import JointState

    try:
        js = rospy.wait_for_message("/joint_states", JointState, timeout=timeout_s)
        missing = sorted({j for js_ in groups.values() for j in js_} - set(js.name))
        joint_states = {"ok": not missing, "joints": len(js.name), "missing": missing}
    except rospy.ROSException:
        joint_states = {"ok": False, "error": "no /joint_states within %.1f s" % timeout_s}
    manager = _controller_manager(rospy, timeout_s)
    result["controllers"] = {
        "ok": all(c["subscribers"] for c in ctrl.values()) and joint_states["ok"],
        "command_topics": ctrl, "joint_states": joint_states, "controller_manager": manager}
    # -- coverage
    text = robot_model.resolve_uris(raw, "path")
    cap_links = sorted({str(c["link"]) for c in caps})
    try:
        cover = capsules.coverage(text, caps, links=cap_links)
        worst = min((v["inside"] for v in cover.values()), default=0.0)
        result["coverage"] = {"ok": worst >= min_coverage and bool(cover), "min_inside": worst,
                              "required": min_coverage, "per_link": cover}
    except BadInput as exc:
        result["coverage"] = {"ok": False, "error": str(exc)}
    # -- self-collision pairs
    pairs_param = rospy.get_param("/safe_teleop_bridge/collision_pairs", None)
    if isinstance(pairs_param, dict) and pairs_param.get("pairs"):
        pairs_data, pairs_source = pairs_param, "/safe_teleop_bridge/collision_pairs"
    else:
        pairs_data = yaml.safe_load((CONFIG / "collision_pairs.yaml").read_text()) or {}
        pairs_source = "config/collision_pairs.yaml"
    result["pairs"] = dict(check_pairs(caps, list(pairs_data.get("pairs") or []),
                                       list(pairs_data.get("exclude") or [])),
                           source=pairs_source)
    # -- bridge status (information)
    result["bridge"] = _bridge_status(rospy, min(timeout_s, 2.0))
    result["ok"] = all(result[k]["ok"] for k in ("description", "links", "joints", "tf",
                                                 "controllers", "coverage", "pairs"))
    return result


def _controller_manager(rospy: Any, timeout_s: float) -> Any:
    """Running ros_control controllers, or why not asked (the twin has no controller_manager)."""
    try:
        from controller_manager_msgs.srv import ListControllers
    except ImportError:
        return "controller_manager_msgs not installed: not asked"
    try:
        rospy.wait_for_service("/controller_manager/list_controllers", timeout=min(timeout_s, 1.0))
        reply = rospy.ServiceProxy("/controller_manager/list_controllers", ListControllers)()
        return {c.name: c.state for c in reply.controller}
    except Exception:  # noqa: BLE001 - absent service or failed call: information only
        return "no /controller_manager/list_controllers"


def _bridge_status(rospy: Any, timeout_s: float) -> Dict[str, Any]:
    from safe_teleop_msgs.msg import ControllerStatus

    try:
        msg = rospy.wait_for_message("/safe_teleop/controller_status", ControllerStatus,
                                     timeout=timeout_s)
    except rospy.ROSException:
        return {"ok": True, "running": False,
                "note": "no /safe_teleop/controller_status (bridge not started)"}
    return {"ok": True, "running": True, "state": STATE_NAMES.get(msg.state, str(msg.state)),
            "message": msg.message, "obstacles": msg.obstacle_count,
            "min_self_distance_m": msg.min_self_distance_m}
