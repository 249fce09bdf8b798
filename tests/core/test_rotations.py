"""safe_teleop.rotations against rotations known from geometry (quaternions x y z w)."""

import math

import numpy as np
import pytest

from safe_teleop import rotations as rot
from safe_teleop.errors import BadInput

S = math.sqrt(0.5)
RX90 = np.array([S, 0.0, 0.0, S])     # +90 deg about x
RZ90 = np.array([0.0, 0.0, S, S])     # +90 deg about z
RY180 = np.array([0.0, 1.0, 0.0, 0.0])


def test_matrices_of_known_quaternions():
    # +90 deg about z takes x to y and y to -x
    np.testing.assert_allclose(rot.to_matrix(RZ90), [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
                               atol=1e-15)
    # +90 deg about x takes y to z and z to -y
    np.testing.assert_allclose(rot.to_matrix(RX90), [[1, 0, 0], [0, 0, -1], [0, 1, 0]],
                               atol=1e-15)
    np.testing.assert_allclose(rot.to_matrix(RY180), np.diag([-1.0, 1.0, -1.0]), atol=1e-15)
    np.testing.assert_allclose(rot.to_matrix(rot.IDENTITY), np.eye(3))
    # not unit: normalized first
    np.testing.assert_allclose(rot.to_matrix(3 * RZ90), rot.to_matrix(RZ90), atol=1e-15)


def test_from_matrix_inverts_to_matrix_up_to_sign():
    for q in (RX90, RZ90, RY180, rot.normalize([0.1, -0.7, 0.3, 0.2])):
        back = rot.from_matrix(rot.to_matrix(q))
        assert abs(abs(float(np.dot(back, q))) - 1.0) < 1e-12
    # the left hand's fixed orientation of the synthetic operator, diag(1, -1, -1): 180 deg
    # about x
    q = rot.from_matrix(np.diag([1.0, -1.0, -1.0]))
    np.testing.assert_allclose(np.abs(q), [1.0, 0.0, 0.0, 0.0], atol=1e-15)


def test_composition_order_and_inverse():
    # multiply(a, b) applies b first: x --RX90--> x --RZ90--> y
    R = rot.to_matrix(rot.multiply(RZ90, RX90))
    np.testing.assert_allclose(R @ [1, 0, 0], [0, 1, 0], atol=1e-15)
    # z --RX90--> -y --RZ90--> x
    np.testing.assert_allclose(R @ [0, 0, 1], [1, 0, 0], atol=1e-15)
    np.testing.assert_allclose(rot.conjugate(RZ90), [0.0, 0.0, -S, S])
    np.testing.assert_allclose(rot.to_matrix(rot.multiply(RZ90, rot.conjugate(RZ90))),
                               np.eye(3), atol=1e-15)


def test_rotvec_angles_and_slerp():
    np.testing.assert_allclose(rot.to_rotvec(RZ90), [0, 0, math.pi / 2], atol=1e-15)
    # -q is the same rotation: the rotation vector keeps its angle in [0, pi]
    np.testing.assert_allclose(rot.to_rotvec(-RZ90), [0, 0, math.pi / 2], atol=1e-15)
    np.testing.assert_allclose(rot.from_rotvec([math.pi / 2, 0, 0]), RX90, atol=1e-15)
    assert rot.angle_between(rot.IDENTITY, RZ90) == pytest.approx(math.pi / 2)
    assert rot.angle_between(RZ90, -RZ90) == pytest.approx(0.0, abs=1e-7)
    assert rot.angle_between(RX90, RZ90) == pytest.approx(2 * math.pi / 3)  # 120 deg
    # half way from identity to 90 deg about z is 45 deg about z
    half = rot.slerp(rot.IDENTITY, RZ90, 0.5)
    np.testing.assert_allclose(half, [0, 0, math.sin(math.pi / 8), math.cos(math.pi / 8)],
                               atol=1e-15)
    # the shorter arc: -RZ90 as the end gives the same path
    np.testing.assert_allclose(rot.to_matrix(rot.slerp(rot.IDENTITY, -RZ90, 0.5)),
                               rot.to_matrix(half), atol=1e-15)
    np.testing.assert_allclose(rot.slerp(RX90, RZ90, 0.0), RX90, atol=1e-15)
    assert rot.angle_between(rot.slerp(RX90, RZ90, 1.0), RZ90) < 1e-7


def test_yaw():
    for yaw in (0.0, 0.3, -2.0, math.pi / 2, 3.0):
        q = rot.from_yaw(yaw)
        np.testing.assert_allclose(q, [0, 0, math.sin(yaw / 2), math.cos(yaw / 2)],
                                   atol=1e-15)
        assert rot.yaw_of(q) == pytest.approx(yaw)
    # the heading of a tilted base: 30 deg about z after 10 deg about x (ROS zyx order)
    q = rot.multiply(rot.from_yaw(math.radians(30)), rot.from_rotvec([math.radians(10), 0, 0]))
    assert rot.yaw_of(q) == pytest.approx(math.radians(30))
    # ... and the formula the base's heading was read with before (atan2 of the quaternion)
    x, y, z, w = rot.normalize([0.1, 0.2, 0.6, 0.7])
    assert rot.yaw_of([x, y, z, w]) == pytest.approx(
        math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)))


def test_pose_matrix_and_bad_input():
    T = rot.pose_matrix([1.0, 2.0, 3.0], RZ90)
    np.testing.assert_allclose(T @ [1, 0, 0, 1], [1, 3, 3, 1], atol=1e-15)
    np.testing.assert_allclose(T[3], [0, 0, 0, 1])
    assert np.array_equal(rot.same_hemisphere(-RZ90, RZ90), RZ90)
    with pytest.raises(BadInput, match="no direction"):
        rot.to_matrix([0, 0, 0, 0])
    with pytest.raises(BadInput, match="no direction"):
        rot.normalize([math.nan, 0, 0, 1])
    with pytest.raises(BadInput, match="finite"):
        rot.pose_matrix([math.inf, 0, 0], rot.IDENTITY)
    with pytest.raises(BadInput, match="3x3"):
        rot.from_matrix(np.eye(4))


def test_closed_forms_agree_with_scipy():
    """The numpy closed forms against scipy's Rotation (the maintained implementation) on 200
    random rotations (seeded), signs compared as rotations."""
    from scipy.spatial.transform import Rotation, Slerp

    rng = np.random.default_rng(7)
    A, B = Rotation.random(200, random_state=rng), Rotation.random(200, random_state=rng)
    for ra, rb, t in zip(A, B, rng.uniform(0, 1, 200)):
        a, b = ra.as_quat(), rb.as_quat()
        np.testing.assert_allclose(rot.to_matrix(a), ra.as_matrix(), atol=1e-14)
        np.testing.assert_allclose(rot.to_matrix(rot.multiply(a, b)), (ra * rb).as_matrix(),
                                   atol=1e-14)
        np.testing.assert_allclose(rot.to_matrix(rot.conjugate(a)), ra.inv().as_matrix(),
                                   atol=1e-14)
        np.testing.assert_allclose(rot.to_rotvec(a), ra.as_rotvec(), atol=1e-12)
        v = ra.as_rotvec()
        np.testing.assert_allclose(rot.to_matrix(rot.from_rotvec(v)),
                                   Rotation.from_rotvec(v).as_matrix(), atol=1e-14)
        assert rot.angle_between(a, b) == pytest.approx((rb * ra.inv()).magnitude(), abs=1e-12)
        want = Slerp([0.0, 1.0], Rotation.concatenate([ra, rb]))([t])[0]
        np.testing.assert_allclose(rot.to_matrix(rot.slerp(a, b, t)), want.as_matrix(),
                                   atol=1e-12)
        np.testing.assert_allclose(rot.to_matrix(rot.from_matrix(ra.as_matrix())),
                                   ra.as_matrix(), atol=1e-14)
