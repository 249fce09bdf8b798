"""The gaze task of the stack (issue 12, item 6): the head camera toward the hands.

Intent: with ``gaze`` in level 2 (and the head a QP variable), the camera's optical axis turns
toward the midpoint of the two hands until the angle between them is below 1 degree, while the
hands keep tracking (level 1 is not disturbed); with gaze not configured (the default) the stack
is the one of before and nothing changes. The angle is measured here from the controller's
forward kinematics (camera pose, hand positions), not from the task's own error.
"""

import numpy as np
import pytest

from safe_teleop import controller as C

core = pytest.importorskip("safe_teleop_core")

DT = 0.002  # s: 500 Hz
CAMERA = "xtion_rgb_optical_frame"
HANDS = ("hand_left_grasping_frame", "hand_right_grasping_frame")
GAZE_LEVELS = [["cartesian_left", "cartesian_right"], ["posture", "gaze"]]


def angle_to_hands(ctl, q):
    """Angle (rad) between the camera's optical axis (+z) and the direction to the hands."""
    T = ctl.link_pose(q, CAMERA)
    target = 0.5 * (ctl.link_pose(q, HANDS[0])[:3, 3] + ctl.link_pose(q, HANDS[1])[:3, 3])
    d = target - T[:3, 3]
    d /= np.linalg.norm(d)
    return float(np.arccos(np.clip(T[:3, 2] @ d, -1.0, 1.0)))


def run(ctl, q, seconds, move_left=None):
    """Both arms engaged at their poses (the left one optionally moved); 500 Hz integration."""
    T0 = [ctl.link_pose(q, h) for h in HANDS]
    angles, hand_errors, heads = [], [], []
    names = ctl.joint_names()
    head = [names.index("head_1_joint"), names.index("head_2_joint")]
    for k in range(int(seconds / DT)):
        targets = [T.copy() for T in T0]
        if move_left is not None:
            targets[0][:3, 3] += move_left(k * DT)
        for arm, T in zip(("left", "right"), targets):
            ctl.set_reference(arm, T, np.zeros(6), True)
        r = ctl.step(q, DT)
        assert r.status == "ok", r.message
        q = q + np.asarray(r.qdot) * DT
        angles.append(angle_to_hands(ctl, q))
        hand_errors.append(max(np.linalg.norm(ctl.link_pose(q, h)[:3, 3] - T[:3, 3])
                               for h, T in zip(HANDS, targets)))
        heads.append(np.asarray(r.qdot)[head])
    return q, np.array(angles), np.array(hand_errors), np.array(heads)


def test_gaze_points_the_camera_at_the_hands():
    ctl = C.make_controller(C.load_params(use_head=True, stack_levels=GAZE_LEVELS))
    assert ctl.stack_levels() == GAZE_LEVELS
    q = C.nominal_q(ctl)
    start = angle_to_hands(ctl, q)
    assert start > np.radians(20)  # the camera looks ahead, the hands are low: a real task
    q, angles, hand_errors, _ = run(ctl, q, 3.0)
    assert angles[-1] < np.radians(1.0), "angle %.2f deg" % np.degrees(angles[-1])
    assert angles[-1] < 0.05 * start
    # level 2 cannot disturb level 1: the hands stay where they were
    assert hand_errors.max() < 2e-3


def test_gaze_follows_a_moving_hand():
    ctl = C.make_controller(C.load_params(use_head=True, stack_levels=GAZE_LEVELS))
    q = C.nominal_q(ctl)
    run(ctl, q, 2.0)
    q, angles, _, _ = run(ctl, q, 3.0, move_left=lambda t: np.array(
        [0.0, 0.1 * np.sin(t), 0.1 * min(t, 1.0)]))
    assert angles[-500:].max() < np.radians(3.0)


def test_gaze_off_changes_nothing():
    """The default stack (no gaze) and an explicit stack without gaze give the same steps; the
    head stays at its nominal posture (the posture task's only demand there is zero)."""
    base = C.make_controller(C.load_params(use_head=True))
    assert "gaze" not in sum(base.stack_levels(), [])
    explicit = C.make_controller(C.load_params(
        use_head=True, stack_levels=[["cartesian_left", "cartesian_right"], ["posture"]]))
    q = C.nominal_q(base)
    qa, _, _, heads_a = run(base, q.copy(), 1.0, move_left=lambda t: np.array([0.05 * t, 0, 0]))
    qb, _, _, heads_b = run(explicit, q.copy(), 1.0,
                            move_left=lambda t: np.array([0.05 * t, 0, 0]))
    assert np.array_equal(qa, qb)
    assert np.abs(heads_a).max() < 1e-9


def test_bad_stack_configuration_is_refused():
    with pytest.raises(Exception, match="unknown stack type"):
        C.make_controller(C.load_params(stack_levels=[["cartesian_left", "lookat"]]))
    with pytest.raises(Exception, match="empty|name a task"):
        C.make_controller(C.load_params(stack_levels=[["cartesian_left"], []]))
    with pytest.raises(Exception, match="unknown stack type"):
        C.make_controller(C.load_params(stack_constraints=["joint_velocity_limits", "walls"]))
    with pytest.raises(Exception, match="gaze.gain"):
        C.make_controller(C.load_params(use_head=True, stack_levels=GAZE_LEVELS,
                                        task_options={"gaze.gain": "fast"}))
