"""ROS messages <-> the meshing core, for mesher_node and support_surface_node (no rospy).

Message classes are imported only when a message is built; decoding reads fields only, so
everything here is unit-tested without a ROS master. Point clouds are decoded with the
package's one PointCloud2 codec, ``safe_teleop.ros_codecs.pointcloud2``.

* ``transform_to_matrix(transform)`` / ``pose_to_matrix(pose)``: geometry_msgs/Transform or
  Pose -> (4, 4), through ``safe_teleop.rotations`` (scipy's Rotation).
* ``mesh_to_collision_object`` / ``remove_collision_object``: moveit_msgs/CollisionObject
  ADD (one shape_msgs/Mesh, world-frame vertices) / REMOVE.
* ``collision_object_to_mesh(co)``: a CollisionObject's meshes (poses applied) -> MeshResult.
* ``markers_for`` / ``before_markers`` / ``delete_markers``: the rviz markers of a held
  obstacle (hull TRIANGLE_LIST + id TEXT, ns ``MARKER_NS``; the hull from before a look
  again, ns ``BEFORE_NS``; their DELETE).
"""

from typing import Any, List

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.meshing.registry import Entry
from safe_teleop.meshing.result import MeshResult
from safe_teleop.rotations import IDENTITY, pose_matrix

MARKER_NS = "safe_teleop_obstacles"
BEFORE_NS = "safe_teleop_hull_before"


def transform_to_matrix(transform) -> np.ndarray:
    """(4, 4) of a geometry_msgs/Transform (translation m + quaternion, normalized here);
    BadInput for a zero or non-finite quaternion."""
    t, q = transform.translation, transform.rotation
    return pose_matrix((t.x, t.y, t.z), (q.x, q.y, q.z, q.w))


def pose_to_matrix(pose) -> np.ndarray:
    """(4, 4) of a geometry_msgs/Pose; an unset pose (all-zero quaternion) is the identity."""
    p, q = pose.position, pose.orientation
    quat = (q.x, q.y, q.z, q.w)
    return pose_matrix((p.x, p.y, p.z), IDENTITY if quat == (0.0, 0.0, 0.0, 0.0) else quat)


def mesh_to_collision_object(object_id: str, mesh: MeshResult, frame_id: str, stamp=None):
    """moveit_msgs/CollisionObject ADD: one shape_msgs/Mesh (world-frame vertices, identity
    object and mesh poses), id = object_id."""
    from geometry_msgs.msg import Point, Pose
    from moveit_msgs.msg import CollisionObject
    from shape_msgs.msg import Mesh, MeshTriangle

    co = _collision_object(object_id, frame_id, stamp, CollisionObject.ADD)
    shape = Mesh()
    shape.vertices = [Point(x=float(v[0]), y=float(v[1]), z=float(v[2]))
                      for v in mesh.vertices_world]
    shape.triangles = [MeshTriangle(vertex_indices=[int(a), int(b), int(c)])
                       for a, b, c in mesh.triangles]
    pose = Pose()
    pose.orientation.w = 1.0
    co.meshes = [shape]
    co.mesh_poses = [pose]
    return co


def _collision_object(object_id: str, frame_id: str, stamp, operation: int):
    """A CollisionObject with its header, id, identity object pose and ``operation``."""
    from moveit_msgs.msg import CollisionObject

    co = CollisionObject()
    co.header.frame_id = frame_id
    if stamp is not None:
        co.header.stamp = stamp
    co.id = object_id
    co.pose.orientation.w = 1.0
    co.operation = operation
    return co


def collision_object_to_mesh(co) -> MeshResult:
    """MeshResult of a CollisionObject's meshes (object pose and mesh poses applied)."""
    if not co.meshes:
        raise BadInput("CollisionObject %r has no mesh" % co.id)
    T_obj = pose_to_matrix(co.pose)
    vertices, triangles = [], []
    offset = 0
    for i, shape in enumerate(co.meshes):
        pose = co.mesh_poses[i] if i < len(co.mesh_poses) else None
        T = T_obj @ (pose_to_matrix(pose) if pose else np.eye(4))
        V = np.array([[p.x, p.y, p.z] for p in shape.vertices], dtype=float).reshape(-1, 3)
        vertices.append(V @ T[:3, :3].T + T[:3, 3])
        triangles.append(np.array([t.vertex_indices for t in shape.triangles],
                                  dtype=np.int32).reshape(-1, 3) + offset)
        offset += len(V)
    return MeshResult(vertices_world=np.vstack(vertices), triangles=np.vstack(triangles),
                      stats={"source": "CollisionObject", "id": co.id})


def remove_collision_object(object_id: str, frame_id: str, stamp=None):
    """moveit_msgs/CollisionObject REMOVE for ``object_id``."""
    from moveit_msgs.msg import CollisionObject

    return _collision_object(object_id, frame_id, stamp, CollisionObject.REMOVE)


def markers_for(entry: Entry, frame_id: str, stamp=None, alpha: float = 0.4) -> List[Any]:
    """rviz markers of one held obstacle: the hull (TRIANGLE_LIST) and its id (TEXT)."""
    from geometry_msgs.msg import Point
    from std_msgs.msg import ColorRGBA
    from visualization_msgs.msg import Marker

    V, T = entry.mesh.vertices_world, entry.mesh.triangles
    hull = Marker()
    hull.header.frame_id = frame_id
    if stamp is not None:
        hull.header.stamp = stamp
    hull.ns, hull.id, hull.type, hull.action = MARKER_NS, 2 * entry.marker_id, \
        Marker.TRIANGLE_LIST, Marker.ADD
    hull.pose.orientation.w = 1.0
    hull.scale.x = hull.scale.y = hull.scale.z = 1.0
    hull.color = ColorRGBA(r=1.0, g=0.45, b=0.1, a=float(alpha))
    hull.points = [Point(x=float(p[0]), y=float(p[1]), z=float(p[2])) for p in V[T.reshape(-1)]]
    text = Marker()
    text.header = hull.header
    text.ns, text.id, text.type, text.action = MARKER_NS, 2 * entry.marker_id + 1, \
        Marker.TEXT_VIEW_FACING, Marker.ADD
    top = V.mean(axis=0)
    text.pose.position.x, text.pose.position.y = float(top[0]), float(top[1])
    text.pose.position.z = float(V[:, 2].max() + 0.05)
    text.pose.orientation.w = 1.0
    text.scale.z = 0.05
    text.color = ColorRGBA(r=1.0, g=1.0, b=1.0, a=1.0)
    text.text = entry.object_id + (" (box)" if entry.mesh.fallback else "")
    return [hull, text]


def before_markers(entry: Entry, frame_id: str, stamp=None) -> List[Any]:
    """The hull an obstacle had before a look again (ns safe_teleop_hull_before, blue, the
    same marker ids as its live hull), for rviz's before / after."""
    from std_msgs.msg import ColorRGBA

    hull, text = markers_for(entry, frame_id, stamp, alpha=0.25)
    for m in (hull, text):
        m.ns = BEFORE_NS
    hull.color = ColorRGBA(r=0.2, g=0.4, b=1.0, a=0.25)
    text.text = entry.object_id + " (before)"
    return [hull, text]


def delete_markers(entry: Entry, frame_id: str) -> List[Any]:
    """DELETE markers for both markers of ``entry``."""
    from visualization_msgs.msg import Marker

    out = []
    for k in (0, 1):
        m = Marker()
        m.header.frame_id = frame_id
        m.ns, m.id, m.action = MARKER_NS, 2 * entry.marker_id + k, Marker.DELETE
        out.append(m)
    return out
