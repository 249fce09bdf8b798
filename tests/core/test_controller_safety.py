"""Safety of the bridge, measured independently with coal on the robot's capsules.

* A reference that drives the left gripper straight through a box never brings any link closer
  than d_s - 1 mm to the true box; with avoidance off the same reference penetrates it.
* References that cross the two hands never let the hand capsules come closer than d_s - 1 mm.
Kinematic integration q <- q + qdot dt through the pybind module (the C++ controller).
"""

import coal
import numpy as np
import pytest

from safe_teleop import controller as C

DT = 0.01  # s
MM = 1e-3  # m


def _coal_capsule(a, b, radius):
    axis = b - a
    length = np.linalg.norm(axis)
    u = axis / length
    z = np.array([0.0, 0.0, 1.0])
    v = np.cross(z, u)
    s, c = np.linalg.norm(v), float(z @ u)
    if s < 1e-12:
        R = np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    else:
        k = v / s
        K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        R = np.eye(3) + s * K + (1 - c) * K @ K
    tf = coal.Transform3s()
    tf.setRotation(R)
    tf.setTranslation(0.5 * (a + b))
    return coal.Capsule(radius, length), tf


def _distance(s1, t1, s2, t2):
    return coal.distance(s1, t1, s2, t2, coal.DistanceRequest(), coal.DistanceResult())


def _robot_box_distance(ctl, q, box, box_tf):
    return min(_distance(*_coal_capsule(c["a"], c["b"], c["radius"]), box, box_tf)
               for c in ctl.capsules_at(q))


def _drive_through_box(avoidance):
    ctl = C.make_controller(C.load_params(avoidance=avoidance))
    q = C.nominal_q(ctl)
    TL = ctl.link_pose(q, "hand_left_grasping_frame")
    TR = ctl.link_pose(q, "hand_right_grasping_frame")
    centre, size = TL[:3, 3] + [0.30, 0.0, 0.0], np.array([0.15, 0.15, 0.15])
    V, F = C.box_mesh(centre, size)
    ctl.set_obstacle("box", V, F)
    box, box_tf = coal.Box(*size), coal.Transform3s()
    box_tf.setTranslation(centre)
    ctl.set_reference("right", TR, np.zeros(6), True)
    speed, travel = 0.2, 0.6  # m/s, m: the reference ends beyond the box
    closest, statuses = np.inf, set()
    for k in range(int(4.0 / DT)):
        s = min(speed * k * DT, travel)
        ref = TL.copy()
        ref[:3, 3] += [s, 0.0, 0.0]
        ctl.set_reference("left", ref, np.array([speed if s < travel else 0.0, 0, 0, 0, 0, 0]),
                          True)
        r = ctl.step(q, DT)
        statuses.add(r.status)
        q = q + r.qdot * DT
        closest = min(closest, _robot_box_distance(ctl, q, box, box_tf))
    return closest, statuses, ctl.params.d_safety_m


def test_gripper_through_box_keeps_safety_distance():
    closest, statuses, d_s = _drive_through_box(avoidance=True)
    assert statuses == {"ok"}
    assert closest >= d_s - 1 * MM


def test_gripper_through_box_penetrates_without_avoidance():
    closest, statuses, _ = _drive_through_box(avoidance=False)
    assert statuses == {"ok"}
    assert closest < 0.0


@pytest.mark.parametrize("avoidance", [True, False])
def test_crossing_hands_keep_capsules_apart(avoidance):
    ctl = C.make_controller(C.load_params(avoidance=avoidance))
    q = C.nominal_q(ctl)
    TL = ctl.link_pose(q, "hand_left_grasping_frame")
    TR = ctl.link_pose(q, "hand_right_grasping_frame")
    names = {"hand_left_safety_box", "hand_right_safety_box"}
    closest = np.inf
    duration = 2.0  # s: each hand's reference goes to the other hand's start
    for k in range(int(3.0 / DT)):
        a = min(k * DT / duration, 1.0)
        ref_l, ref_r = TL.copy(), TR.copy()
        ref_l[:3, 3] = (1 - a) * TL[:3, 3] + a * TR[:3, 3]
        ref_r[:3, 3] = (1 - a) * TR[:3, 3] + a * TL[:3, 3]
        ctl.set_reference("left", ref_l, np.zeros(6), True)
        ctl.set_reference("right", ref_r, np.zeros(6), True)
        r = ctl.step(q, DT)
        assert r.status == "ok", r.message
        q = q + r.qdot * DT
        hands = [c for c in ctl.capsules_at(q) if c["name"] in names]
        d = _distance(*_coal_capsule(hands[0]["a"], hands[0]["b"], hands[0]["radius"]),
                      *_coal_capsule(hands[1]["a"], hands[1]["b"], hands[1]["radius"]))
        closest = min(closest, d)
    if avoidance:
        assert closest >= ctl.params.d_safety_m - 1 * MM
    else:
        assert closest < 0.0  # the test is not vacuous: without avoidance they collide
