"""safe_teleop_msgs/CartesianReference built from numpy, the one builder of the package (vr_node
publishes the operator's references with it, sim_node a scene's replayed operator). No rospy:
the message classes are imported when a message is built."""

from typing import Any, Optional, Sequence

import numpy as np


def cartesian_reference(arm: str, position: Sequence[float], orientation: Sequence[float],
                        engaged: bool, frame_id: str, stamp: Any = None,
                        linear: Optional[Sequence[float]] = None,
                        angular: Optional[Sequence[float]] = None) -> Any:
    """CartesianReference of one arm: position (m) and orientation (x y z w) of T_r in
    ``frame_id``; the feedforward twist ``linear`` (m/s) and ``angular`` (rad/s) in the same
    frame (zero when not given); ``engaged`` is the clutch."""
    from safe_teleop_msgs.msg import CartesianReference

    msg = CartesianReference()
    if stamp is not None:
        msg.header.stamp = stamp
    msg.header.frame_id = frame_id
    msg.arm = arm
    p, q = msg.pose.position, msg.pose.orientation
    p.x, p.y, p.z = (float(v) for v in np.asarray(position, dtype=float).reshape(3))
    q.x, q.y, q.z, q.w = (float(v) for v in np.asarray(orientation, dtype=float).reshape(4))
    tw = msg.feedforward
    if linear is not None:
        tw.linear.x, tw.linear.y, tw.linear.z = (float(v) for v in
                                                 np.asarray(linear, dtype=float).reshape(3))
    if angular is not None:
        tw.angular.x, tw.angular.y, tw.angular.z = (float(v) for v in
                                                    np.asarray(angular, dtype=float).reshape(3))
    msg.engaged = bool(engaged)
    return msg
