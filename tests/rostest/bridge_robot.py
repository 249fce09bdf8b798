"""A kinematic stand-in robot for the bridge rostests (no rospy node of its own).

``EchoRobot`` publishes ``/joint_states`` at ``rate_hz`` with the positions of the last
``/safe_teleop/joint_command`` (the bridge's stream), starting from ``q0``: an ideal robot that
follows the command with one publishing period of latency. Faults for the fault-injection
tests: ``pause()`` stops the stream (stale joint states), ``block(joints)`` keeps those joints
where they are (an arm stopped by an obstacle or the e-stop), ``push(joint, delta)`` moves a
joint by ``delta`` (rad) at once, ``nan(joint)`` publishes NaN for it.

Also the two things every bridge rostest sets up alike: ``pose_msg`` (a 4x4 world pose as a
geometry_msgs/Pose) and ``publish_world_base`` (the identity tf world -> base_footprint that the
bridge waits for).
"""

import threading
from typing import Dict, Iterable, Optional, Sequence

import numpy as np
import rospy
from geometry_msgs.msg import Pose, TransformStamped
from sensor_msgs.msg import JointState

BASE_DOFS = 3


def pose_msg(T: np.ndarray) -> Pose:
    """A 4x4 homogeneous transform (m) as a geometry_msgs/Pose."""
    from scipy.spatial.transform import Rotation

    p = Pose()
    p.position.x, p.position.y, p.position.z = T[:3, 3]
    x, y, z, w = Rotation.from_matrix(T[:3, :3]).as_quat()
    p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w = x, y, z, w
    return p


def publish_world_base(world_frame: str = "world"):
    """Latch the identity transform ``world_frame`` -> base_footprint (odom on the robot);
    returns the broadcaster (keep it)."""
    import tf2_ros

    broadcaster = tf2_ros.StaticTransformBroadcaster()
    world = TransformStamped()
    world.header.stamp = rospy.Time.now()
    world.header.frame_id, world.child_frame_id = world_frame, "base_footprint"
    world.transform.rotation.w = 1.0
    broadcaster.sendTransform(world)
    return broadcaster


class EchoRobot:
    """/joint_states that follow /safe_teleop/joint_command (see the module docstring)."""

    def __init__(self, names: Sequence[str], q0: np.ndarray, rate_hz: float = 100.0) -> None:
        self.names = list(names)[BASE_DOFS:]
        self.lock = threading.Lock()
        self.q: Dict[str, float] = dict(zip(self.names, (float(v) for v in q0[BASE_DOFS:])))
        self.blocked: set = set()
        self.paused = False
        self.nan_joint: Optional[str] = None
        self.commands = 0
        self.pub = rospy.Publisher("/joint_states", JointState, queue_size=5)
        self.sub = rospy.Subscriber("/safe_teleop/joint_command", JointState, self._on_command,
                                    queue_size=5)
        self.timer = rospy.Timer(rospy.Duration(1.0 / rate_hz), self._publish)

    def _on_command(self, msg: JointState) -> None:
        with self.lock:
            self.commands += 1
            for name, value in zip(msg.name, msg.position):
                if name in self.q and name not in self.blocked:
                    self.q[name] = float(value)

    def _publish(self, _event) -> None:
        with self.lock:
            if self.paused:
                return
            positions = [self.q[n] for n in self.names]
            if self.nan_joint is not None:
                positions[self.names.index(self.nan_joint)] = float("nan")
        js = JointState(name=self.names, position=positions)
        js.header.stamp = rospy.Time.now()
        self.pub.publish(js)

    def positions(self) -> Dict[str, float]:
        with self.lock:
            return dict(self.q)

    def pause(self, on: bool = True) -> None:
        with self.lock:
            self.paused = on

    def block(self, joints: Iterable[str] = ()) -> None:
        with self.lock:
            self.blocked = set(joints)

    def push(self, joint: str, delta: float) -> None:
        with self.lock:
            self.q[joint] += delta

    def nan(self, joint: Optional[str]) -> None:
        with self.lock:
            self.nan_joint = joint
