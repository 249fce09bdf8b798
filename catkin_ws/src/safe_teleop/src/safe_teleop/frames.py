"""The one world frame every node shares (references, obstacles, tf lookups, the twin's tf).

Resolution, the same in every node (``world_frame(get_param)``):

1. the node's private ``~world_frame``, when set (kept for old launch files);
2. the global ``/safe_teleop/world_frame``, when set (what the recipes set: one place);
3. ``world`` (the twin's frame).

On the robot with a fixed base the frame is ``odom`` (``config/robot.yaml`` sets
``/safe_teleop/world_frame: odom``): the mobile base controller publishes ``odom ->
base_footprint``, and nothing publishes ``world``. In the twin, sim_node publishes
``<world_frame> -> base_footprint`` (default ``world``).

No rospy import here: ``get_param`` is ``rospy.get_param`` (name, default) or a stand-in.
"""

from typing import Any, Callable

from safe_teleop.errors import BadInput

GLOBAL_PARAM = "/safe_teleop/world_frame"
PRIVATE_PARAM = "~world_frame"
TWIN_DEFAULT = "world"
ROBOT_DEFAULT = "odom"  # fixed base on the real TIAGo++ (config/robot.yaml)
BASE_FRAME = "base_footprint"

_UNSET = object()


def world_frame(get_param: Callable[..., Any]) -> str:
    """The world frame name: ``~world_frame``, else ``/safe_teleop/world_frame``, else ``world``.

    Raises BadInput when the value found is not a non-empty frame name (a tf2 frame id has no
    leading slash in ROS 1 Noetic; one is stripped).
    """
    for name in (PRIVATE_PARAM, GLOBAL_PARAM):
        value = get_param(name, _UNSET)
        if value is not _UNSET:
            return _check(value, name)
    return TWIN_DEFAULT


def _check(value: Any, name: str) -> str:
    if not isinstance(value, str) or not value.strip().lstrip("/"):
        raise BadInput("%s must be a tf frame name (e.g. odom or world), got %r" % (name, value))
    return value.strip().lstrip("/")


def missing_frame_message(target: str, source: str, detail: str = "") -> str:
    """One line saying which transform is missing and what usually publishes it."""
    hint = {
        "odom": "the mobile base controller publishes odom -> base_footprint on the robot",
        "world": "only sim_node (the twin) publishes world; on the robot set "
                 "/safe_teleop/world_frame to odom",
    }.get(target, "publish %s -> %s (static_transform_publisher) or set /safe_teleop/world_frame"
          % (target, BASE_FRAME))
    return "no tf %s -> %s%s (%s)" % (target, source, (": " + detail) if detail else "", hint)
