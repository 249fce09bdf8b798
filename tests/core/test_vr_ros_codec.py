"""safe_teleop.vr.ros_codec.cartesian_reference: the one CartesianReference builder (vr_node
and sim_node), checked field by field on a real, serialized message."""

import numpy as np
import rospy
from ros_wire import wire

from safe_teleop.vr.data import Reference
from safe_teleop.vr.ros_codec import cartesian_reference


def test_fields_and_default_twist():
    msg = wire(cartesian_reference("left", np.array([0.5, 0.2, 0.9]), (0.0, 0.0, 0.6, 0.8),
                                    True, "world", rospy.Time(12, 5),
                                    linear=[0.1, -0.2, 0.3]))
    assert msg.arm == "left" and msg.engaged and msg.header.frame_id == "world"
    assert (msg.header.stamp.secs, msg.header.stamp.nsecs) == (12, 5)
    p, q, tw = msg.pose.position, msg.pose.orientation, msg.feedforward
    assert (p.x, p.y, p.z) == (0.5, 0.2, 0.9)
    assert (q.x, q.y, q.z, q.w) == (0.0, 0.0, 0.6, 0.8)
    assert (tw.linear.x, tw.linear.y, tw.linear.z) == (0.1, -0.2, 0.3)
    assert (tw.angular.x, tw.angular.y, tw.angular.z) == (0.0, 0.0, 0.0)
    idle = cartesian_reference("right", [0, 0, 0], [0, 0, 0, 1], False, "odom")
    assert not idle.engaged and idle.feedforward.linear.x == 0.0


def test_vr_node_publishes_the_cores_reference_unchanged():
    from safe_teleop.nodes.vr_node import reference_msg

    ref = Reference(t=1.0, arm="right", position=np.array([0.6, -0.3, 1.0]),
                    orientation=np.array([0.0, 0.0, 0.0, 1.0]),
                    linear=np.array([0.0, 0.05, 0.0]), angular=np.array([0.0, 0.0, 0.2]),
                    engaged=True)
    msg = wire(reference_msg(ref, "world", rospy.Time(3)))
    assert msg.arm == "right" and msg.engaged and msg.header.frame_id == "world"
    assert msg.pose.position.y == -0.3 and msg.pose.orientation.w == 1.0
    assert msg.feedforward.linear.y == 0.05 and msg.feedforward.angular.z == 0.2
