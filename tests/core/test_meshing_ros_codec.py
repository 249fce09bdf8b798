"""safe_teleop.meshing.ros_codec: CollisionObject, markers and transforms, with real
moveit_msgs / visualization_msgs / geometry_msgs messages (no ROS master)."""

import numpy as np
import pytest
from geometry_msgs.msg import Pose, Quaternion, Transform, Vector3
from moveit_msgs.msg import CollisionObject
from visualization_msgs.msg import Marker

from safe_teleop.errors import BadInput
from safe_teleop.meshing import MeshResult
from safe_teleop.meshing import ros_codec as codec
from safe_teleop.meshing.fallback import oriented_box
from safe_teleop.meshing.registry import Registry

S = np.sqrt(0.5)


def _box():
    return oriented_box(np.random.default_rng(0).uniform(-0.1, 0.1, (50, 3)), 0.0, 0.0)


def test_collision_object_round_trip():
    V, T = _box()
    co = codec.mesh_to_collision_object("ketchup", MeshResult(V, T, {}), "world")
    assert co.operation == CollisionObject.ADD and co.id == "ketchup"
    assert co.header.frame_id == "world" and len(co.meshes[0].triangles) == 12
    mesh = codec.collision_object_to_mesh(co)
    np.testing.assert_allclose(mesh.vertices_world, V)
    np.testing.assert_array_equal(mesh.triangles, T)
    rm = codec.remove_collision_object("ketchup", "world")
    assert rm.operation == CollisionObject.REMOVE and rm.id == "ketchup"
    with pytest.raises(BadInput, match="no mesh"):
        codec.collision_object_to_mesh(rm)


def test_collision_object_poses_are_applied():
    """Object pose: 90 deg about z and 1 m along x; mesh pose: 0.5 m along z. The vertex
    (1, 0, 0) lands at R_z(90) ((1, 0, 0) + (0, 0, 0.5)) + (1, 0, 0) = (1, 1, 0.5)."""
    V = np.array([[1.0, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 0]])
    T = np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])
    co = codec.mesh_to_collision_object("tetra", MeshResult(V, T, {}), "world")
    co.pose = Pose()
    co.pose.position.x = 1.0
    co.pose.orientation = Quaternion(x=0.0, y=0.0, z=S, w=S)
    co.mesh_poses[0].position.z = 0.5
    got = codec.collision_object_to_mesh(co).vertices_world
    np.testing.assert_allclose(got[0], [1.0, 1.0, 0.5], atol=1e-12)
    np.testing.assert_allclose(got[1], [0.0, 0.0, 0.5], atol=1e-12)
    # an unset pose (all-zero quaternion) is the identity
    co.pose = Pose()
    co.mesh_poses = []
    np.testing.assert_allclose(codec.collision_object_to_mesh(co).vertices_world, V)


def test_transform_to_matrix_known_rotations():
    tf = Transform(translation=Vector3(x=0.1, y=-0.2, z=0.3),
                   rotation=Quaternion(x=S, y=0.0, z=0.0, w=S))   # 90 deg about x
    M = codec.transform_to_matrix(tf)
    np.testing.assert_allclose(M[:3, :3], [[1, 0, 0], [0, 0, -1], [0, 1, 0]], atol=1e-12)
    np.testing.assert_allclose(M[:3, 3], [0.1, -0.2, 0.3])
    np.testing.assert_allclose(M[3], [0, 0, 0, 1])
    # a non-unit quaternion is normalized: 2 x (180 deg about y)
    M = codec.transform_to_matrix(Transform(rotation=Quaternion(x=0.0, y=2.0, z=0.0, w=0.0)))
    np.testing.assert_allclose(M[:3, :3], np.diag([-1.0, 1.0, -1.0]), atol=1e-12)
    with pytest.raises(BadInput, match="no direction"):
        codec.transform_to_matrix(Transform())


def test_markers_for_an_entry():
    reg = Registry()
    V, T = _box()
    entry = reg.put("mug", MeshResult(V, T, {}))
    hull_marker, text = codec.markers_for(entry, "world")
    assert hull_marker.type == Marker.TRIANGLE_LIST and len(hull_marker.points) == 36
    assert hull_marker.ns == codec.MARKER_NS and hull_marker.id == 2 * entry.marker_id
    assert text.type == Marker.TEXT_VIEW_FACING and text.text == "mug"
    assert text.pose.position.z == pytest.approx(V[:, 2].max() + 0.05)
    before = codec.before_markers(entry, "world")
    assert {m.ns for m in before} == {codec.BEFORE_NS} and before[1].text == "mug (before)"
    assert {m.action for m in codec.delete_markers(entry, "world")} == {Marker.DELETE}
