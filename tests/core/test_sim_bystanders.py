"""The bystander layer (docs/sim.md "The bystander layer"): an obstacle that applies to some
capsules only (core ``set_obstacle_excluded_capsules``, pybind), and the twin adapter's layer
(every segmented object an obstacle with its own d_s; dropped when named or grasped).

Expected values come from the geometry: a box straight ahead of the left hand, the reference
driven through it; distances measured independently with coal on the capsules."""

import coal
import numpy as np
import pytest
from coal_oracle import coal_capsule

from safe_teleop import controller as C

DT = 0.01  # s
MM = 1e-3  # m


def _distance(capsule, box, box_tf):
    return coal.distance(*capsule, box, box_tf, coal.DistanceRequest(), coal.DistanceResult())


def _drive_left_hand_through(ctl, q, TL, TR, box, box_tf, seconds=4.0):
    """Push the left reference 0.6 m forward through the box: (closest hand capsule, closest
    other capsule, final grasp frame x) in m."""
    ctl.set_reference("right", TR, np.zeros(6), True)
    hand, other = np.inf, np.inf
    for k in range(int(seconds / DT)):
        ref = TL.copy()
        ref[:3, 3] += [min(0.2 * k * DT, 0.6), 0.0, 0.0]
        ctl.set_reference("left", ref, np.zeros(6), True)
        r = ctl.step(q, DT)
        assert r.status == "ok", r.message
        q = q + r.qdot * DT
        for c in ctl.capsules_at(q):
            d = _distance(coal_capsule(c["a"], c["b"], c["radius"]), box, box_tf)
            if c["name"].startswith("hand_"):
                hand = min(hand, d)
            else:
                other = min(other, d)
    return hand, other, float(ctl.link_pose(q, "hand_left_grasping_frame")[0, 3])


@pytest.fixture()
def scene():
    ctl = C.make_controller()
    q = C.nominal_q(ctl)
    TL = ctl.link_pose(q, "hand_left_grasping_frame")
    TR = ctl.link_pose(q, "hand_right_grasping_frame")
    centre, size = TL[:3, 3] + [0.30, 0.0, 0.0], np.array([0.15, 0.15, 0.15])
    V, F = C.box_mesh(centre, size)
    box, box_tf = coal.Box(*size), coal.Transform3s()
    box_tf.setTranslation(centre)
    return ctl, q, TL, TR, V, F, box, box_tf, centre


def test_an_obstacle_for_every_capsule_holds_the_hand_at_its_own_d_s(scene):
    ctl, q, TL, TR, V, F, box, box_tf, centre = scene
    ctl.set_obstacle("bystander_0", V, F, 0.01)
    assert ctl.obstacle_excluded_capsules("bystander_0") == []
    hand, _, x = _drive_left_hand_through(ctl, q, TL, TR, box, box_tf)
    assert 0.01 - 1 * MM <= hand < 0.01 + 5 * MM
    assert x < centre[0] - 0.075  # in front of the box's near face


def test_an_obstacle_without_the_hands_lets_the_hand_in_and_holds_the_arm(scene):
    ctl, q, TL, TR, V, F, box, box_tf, centre = scene
    ctl.set_obstacle("bystander_0", V, F, 0.01)
    ctl.set_obstacle_excluded_capsules("bystander_0", ["hand_*"])
    assert ctl.obstacle_excluded_capsules("bystander_0") == ["hand_left_safety_box",
                                                             "hand_right_safety_box"]
    hand, other, x = _drive_left_hand_through(ctl, q, TL, TR, box, box_tf)
    assert hand < 0.0  # the hand capsule went into the box (it may touch what it grasps) ...
    assert other >= 0.01 - 1 * MM  # ... the arm behind it kept the layer's 1 cm
    assert x > centre[0] - 0.075  # the grasp frame got past the box's near face


def test_the_filter_is_checked_and_cleared(scene):
    ctl, _, _, _, V, F, _, _, _ = scene
    with pytest.raises(ValueError):
        ctl.set_obstacle_excluded_capsules("nothing", ["hand_*"])
    ctl.set_obstacle("bystander_0", V, F, 0.01)
    with pytest.raises(ValueError):
        ctl.set_obstacle_excluded_capsules("bystander_0", ["gripper_*"])  # matches no capsule
    ctl.set_obstacle_excluded_capsules("bystander_0", ["hand_left_*"])
    assert ctl.obstacle_excluded_capsules("bystander_0") == ["hand_left_safety_box"]
    ctl.set_obstacle("bystander_0", V, F, 0.01)  # set again: every capsule again
    assert ctl.obstacle_excluded_capsules("bystander_0") == []
    ctl.set_obstacle_excluded_capsules("bystander_0", ["hand_*"])
    ctl.remove_obstacle("bystander_0")
    with pytest.raises(ValueError):
        ctl.obstacle_excluded_capsules("bystander_0")


def test_covered_by_and_grasp_drop():
    from safe_teleop.sim.evaluation.core_adapter import CoreAdapter, covered_by
    from safe_teleop.sim.scenes.scene import Reference

    V = np.array([[0.5, 0.0, 0.7], [0.6, 0.1, 0.9]])
    assert covered_by(np.array([0.55, 0.05, 0.8]), V)
    assert covered_by(np.array([0.605, 0.05, 0.8]), V)  # within the 1 cm margin
    assert not covered_by(np.array([0.63, 0.05, 0.8]), V)

    ctl = C.make_controller()
    adapter = CoreAdapter.__new__(CoreAdapter)  # the layer's bookkeeping, a real controller
    adapter.controller = ctl
    adapter.bystanders, adapter.bystander_excluded = {}, {}
    adapter.bystander_events = []
    adapter.T_frame_ee = {}
    for key, centre in (("bystander_0", [0.6, 0.3, 0.8]), ("bystander_1", [0.6, 0.45, 0.8])):
        Vb, Fb = C.box_mesh(np.array(centre), np.array([0.05, 0.05, 0.05]))
        ctl.set_obstacle(key, Vb, Fb, 0.01)
        adapter.bystanders[key] = Vb
        adapter.bystander_excluded[key] = []
    # the left reference 2 cm outside bystander_0's box (< 8 cm): the left hand is freed from it
    ref = Reference(position=np.array([0.6, 0.3 - 0.025 - 0.02, 0.8]),
                    quaternion=np.array([0.0, 0.0, 0.0, 1.0]), engaged=True, gripper="open",
                    linear_velocity=np.zeros(3))
    adapter.reach("left", ref, 1.0)
    assert ctl.obstacle_excluded_capsules("bystander_0") == ["hand_left_safety_box"]
    assert ctl.obstacle_excluded_capsules("bystander_1") == []
    adapter.reach("left", ref, 1.1)  # once
    ref.position = np.array([0.6, 0.3, 0.8 + 0.025 + 0.10])  # 10 cm over it: not reaching for it
    adapter.reach("right", ref, 1.2)
    assert ctl.obstacle_excluded_capsules("bystander_0") == ["hand_left_safety_box"]
    adapter.grasp("left", np.array([0.6, 0.5, 0.8]), 3.0)  # 5 cm from bystander_1
    assert list(ctl.obstacle_ids()) == ["bystander_0"]
    adapter.grasp("left", np.array([0.6, 0.8, 0.8]), 4.0)  # nothing within 15 cm
    assert list(ctl.obstacle_ids()) == ["bystander_0"]
    assert adapter.bystander_events == [
        {"t": 1.0, "released": "bystander_0", "why": "left hand reaches for it"},
        {"t": 3.0, "dropped": "bystander_1", "why": "left hand closes on it"}]
