"""support_surface_node: the table plane from the head cloud -> the obstacle "support_surface",
and a shelf's board and back panel over and behind it -> "support_board", "support_back".

Subscribes
  /xtion/depth_registered/points  sensor_msgs/PointCloud2 (head camera; ~cloud_topic)
  /safe_teleop/obstacle_command   safe_teleop_msgs/ObstacleCommand: a ``disable`` naming the
                                  table ("you may touch the table", SUPPORT_NAMES) removes the
                                  support surface and the shelf parts, an ``enable`` naming it
                                  brings them back
Publishes
  /collision_object               moveit_msgs/CollisionObject ADD id ``support_surface`` (a
                                  thin slab under the detected plane, world frame) and, with
                                  ~furniture, ``support_board`` / ``support_back`` (boxes of the
                                  shelf seen over / behind it, meshing/support_surface.py
                                  ``detect_furniture``), again every ~resend_period_s while on
                                  (a restarted bridge gets them); REMOVE when switched off
  /safe_teleop/markers            visualization_msgs/MarkerArray, ns ``safe_teleop_support``
                                  (translucent grey-blue slabs + labels)
  /safe_teleop/support_status     std_msgs/String JSON: detected, removed, enabled, rejected

Parameters: ~enabled (default true; read again at each resend, so ``rosparam set`` switches it),
~furniture (default true: the shelf's board and back panel too),
~resend_period_s (2.0), ~redetect_period_s (0: detect once), ~cloud_topic, ~world_frame
(default safe_teleop.frames). The bridge gives this id its own safety distance
(``~node/obstacle_d_safety_m: {support_surface: 0.01, support_board: 0.01, support_back: 0.01}``).
Detection: meshing/support_surface.py.
"""

import json
import threading
from typing import Any, Dict, List, Optional, Tuple

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.meshing.support_surface import (
    SUPPORT_ID,
    SUPPORT_IDS,
    SUPPORT_NAMES,
    SupportParams,
    detect_furniture,
    detect_support,
    support_mesh,
)
from safe_teleop.rotations import yaw_of

MARKER_NS = "safe_teleop_support"


def support_command(enable: List[str], disable: List[str]) -> Optional[bool]:
    """False when ``disable`` names the support surface, True when ``enable`` does, else
    None (names compared lower-case)."""
    if any(n.strip().lower() in SUPPORT_NAMES for n in disable):
        return False
    if any(n.strip().lower() in SUPPORT_NAMES for n in enable):
        return True
    return None


def support_markers(vertices: np.ndarray, triangles: np.ndarray, frame_id: str,
                    delete: bool = False, part: str = SUPPORT_ID) -> List[Any]:
    """rviz markers of one support-like slab ``part`` (TRIANGLE_LIST) and its label, or their
    DELETEs (marker ids 2 k and 2 k + 1, k = the part's index in SUPPORT_IDS)."""
    from geometry_msgs.msg import Point
    from std_msgs.msg import ColorRGBA
    from visualization_msgs.msg import Marker

    out = []
    base = 2 * SUPPORT_IDS.index(part)
    for k in (0, 1):
        m = Marker()
        m.header.frame_id = frame_id
        m.ns, m.id = MARKER_NS, base + k
        m.pose.orientation.w = 1.0
        if delete:
            m.action = Marker.DELETE
            out.append(m)
            continue
        m.action = Marker.ADD
        if k == 0:
            m.type = Marker.TRIANGLE_LIST
            m.scale.x = m.scale.y = m.scale.z = 1.0
            m.color = ColorRGBA(r=0.45, g=0.55, b=0.75, a=0.3)
            m.points = [Point(x=float(p[0]), y=float(p[1]), z=float(p[2]))
                        for p in vertices[triangles.reshape(-1)]]
        else:
            m.type = Marker.TEXT_VIEW_FACING
            c = vertices.mean(axis=0)
            m.pose.position.x, m.pose.position.y = float(c[0]), float(c[1])
            m.pose.position.z = float(vertices[:, 2].max() + 0.03)
            m.scale.z = 0.04
            m.color = ColorRGBA(r=0.8, g=0.85, b=1.0, a=1.0)
            m.text = part
        out.append(m)
    return out


class SupportSurfaceNode:
    """Detects the support plane once (or every ~redetect_period_s) and keeps it published."""

    def __init__(self) -> None:
        import rospy
        import tf2_ros
        from moveit_msgs.msg import CollisionObject
        from sensor_msgs.msg import PointCloud2
        from std_msgs.msg import String
        from visualization_msgs.msg import MarkerArray

        from safe_teleop import frames
        from safe_teleop_msgs.msg import ObstacleCommand

        self.rospy = rospy
        self.enabled_param = bool(rospy.get_param("~enabled", True))
        self.furniture = bool(rospy.get_param("~furniture", True))
        self.commanded: Optional[bool] = None  # by voice; None: follow the parameter
        self.resend_s = float(rospy.get_param("~resend_period_s", 2.0))
        self.redetect_s = float(rospy.get_param("~redetect_period_s", 0.0))
        self.world_frame = frames.world_frame(rospy.get_param)
        self.params = SupportParams()
        self.lock = threading.Lock()
        self.mesh: Optional[Any] = None  # (vertices, triangles)
        self.parts: Dict[str, Tuple[np.ndarray, np.ndarray]] = {}  # furniture id -> mesh
        self.last_detect = None
        self.published = False
        self.tf_buffer = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.pub_objects = rospy.Publisher("/collision_object", CollisionObject, queue_size=10)
        self.pub_markers = rospy.Publisher("/safe_teleop/markers", MarkerArray, queue_size=5)
        self.pub_status = rospy.Publisher("/safe_teleop/support_status", String, queue_size=10)
        self.MarkerArray, self.String = MarkerArray, String
        rospy.Subscriber(rospy.get_param("~cloud_topic", "/xtion/depth_registered/points"),
                         PointCloud2, self._on_cloud, queue_size=1, buff_size=2 ** 24)
        rospy.Subscriber("/safe_teleop/obstacle_command", ObstacleCommand, self._on_command,
                         queue_size=10)
        rospy.Timer(rospy.Duration(self.resend_s), self._resend)

    def _status(self, data: dict) -> None:
        self.pub_status.publish(self.String(data=json.dumps(data)))

    def enabled(self) -> bool:
        if self.commanded is not None:
            return self.commanded
        return bool(self.rospy.get_param("~enabled", self.enabled_param))

    def _on_command(self, msg: Any) -> None:
        wanted = support_command(list(msg.enable), list(msg.disable))
        if wanted is None:
            return
        with self.lock:
            self.commanded = wanted
        self.rospy.loginfo("support_surface_node: %s by voice (%r)",
                           "on" if wanted else "off", msg.transcript)
        self._status({"event": "enabled" if wanted else "removed", "by": "voice",
                      "transcript": msg.transcript})
        self._publish()

    def _on_cloud(self, msg: Any) -> None:
        now = self.rospy.get_time()
        with self.lock:
            if self.mesh is not None and (self.redetect_s <= 0 or self.last_detect is not None
                                          and now - self.last_detect < self.redetect_s):
                return
        from safe_teleop.meshing.ros_codec import transform_to_matrix
        from safe_teleop.ros_codecs.pointcloud2 import cloud_to_xyz

        try:
            points = cloud_to_xyz(msg, remove_nans=True)
            try:
                t = self.tf_buffer.lookup_transform(self.world_frame, msg.header.frame_id,
                                                    msg.header.stamp,
                                                    self.rospy.Duration(0.5))
            except Exception as exc:  # tf2 exceptions: unknown frame, extrapolation
                raise BadInput("no transform %s -> %s: %s" % (msg.header.frame_id,
                                                               self.world_frame, exc)) from None
            T = transform_to_matrix(t.transform)
            world = points @ T[:3, :3].T + T[:3, 3]
            base = self._base_xy_yaw()
            surface = detect_support(world, self.params, base)
            if surface is None:
                raise BadInput("no support plane in the head cloud (%d points)" % len(world))
            mesh = support_mesh(surface, self.params)
            parts = detect_furniture(world, surface, base_xy_yaw=base) if self.furniture \
                else {}
        except BadInput as exc:
            self.rospy.logwarn_throttle(5.0, "support_surface_node: %s" % exc)
            self._status({"event": "rejected", "reason": str(exc)})
            return
        with self.lock:
            self.mesh = mesh
            self.parts = parts
            self.last_detect = now
        self.rospy.loginfo("support_surface_node: support plane at %.3f m (%d points)%s",
                           surface.height_m, surface.inliers,
                           "; furniture: %s" % ", ".join(sorted(parts)) if parts else "")
        self._status({"event": "detected", "height_m": round(surface.height_m, 4),
                      "inliers": surface.inliers, "frame": self.world_frame,
                      "furniture": {k: {"min": [round(float(v), 3) for v in V.min(axis=0)],
                                        "max": [round(float(v), 3) for v in V.max(axis=0)]}
                                    for k, (V, _) in parts.items()}})
        self._publish()

    def _base_xy_yaw(self) -> Any:
        """The robot base's planar pose in the world frame (zeros when tf has none)."""
        try:
            t = self.tf_buffer.lookup_transform(self.world_frame, "base_footprint",
                                                self.rospy.Time(0), self.rospy.Duration(0.2))
        except Exception:
            return (0.0, 0.0, 0.0)
        q = t.transform.rotation
        yaw = yaw_of((q.x, q.y, q.z, q.w))
        return (t.transform.translation.x, t.transform.translation.y, yaw)

    def _publish(self) -> None:
        from safe_teleop.meshing.result import MeshResult
        from safe_teleop.meshing.ros_codec import (
            mesh_to_collision_object,
            remove_collision_object,
        )

        with self.lock:
            mesh, on = self.mesh, self.enabled()
            meshes = dict(self.parts)
        stamp = self.rospy.Time.now()
        if on and mesh is not None:
            meshes[SUPPORT_ID] = mesh
            markers: List[Any] = []
            for part in SUPPORT_IDS:
                if part not in meshes:
                    continue
                V, T = meshes[part]
                result = MeshResult(vertices_world=V, triangles=T, stats={"source": part})
                self.pub_objects.publish(mesh_to_collision_object(part, result,
                                                                  self.world_frame, stamp))
                markers += support_markers(V, T, self.world_frame, part=part)
            self.pub_markers.publish(self.MarkerArray(markers=markers))
            self.published = True
        elif self.published or not on:
            markers = []
            for part in SUPPORT_IDS:
                self.pub_objects.publish(remove_collision_object(part, self.world_frame, stamp))
                markers += support_markers(np.zeros((1, 3)), np.zeros((0, 3), int),
                                           self.world_frame, delete=True, part=part)
            self.pub_markers.publish(self.MarkerArray(markers=markers))
            self.published = False

    def _resend(self, _event: Any) -> None:
        self._publish()


def main(argv: Optional[List[str]] = None) -> None:
    import rospy

    rospy.init_node("support_surface_node", argv=argv)
    SupportSurfaceNode()
    rospy.spin()
