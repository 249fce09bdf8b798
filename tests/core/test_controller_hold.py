"""Hold semantics of the bridge core (issue 12, item 1), through the pybind module.

A disengaged arm holds the pose it had when it was released, whatever disengaged references
follow; only an engaged reference moves an arm. The node's hold sends an identity pose with
engaged = false: before the fix that became the released arm's target (0.44 m in 1 s).
Integration q <- q + qdot dt at 500 Hz (the bridge's rate).
"""

import numpy as np

from safe_teleop import controller as C

DT = 0.002  # s: the bridge's 500 Hz
MM = 1e-3  # m
EE = {"left": "hand_left_grasping_frame", "right": "hand_right_grasping_frame"}


def _ee(ctl, q, arm):
    return ctl.link_pose(q, EE[arm])[:3, 3]


def test_released_arm_ignores_later_disengaged_poses():
    """Regression: engaged, released, then identity poses with engaged = false for 1 s."""
    ctl = C.make_controller()
    q = C.nominal_q(ctl)
    TL, TR = ctl.link_pose(q, EE["left"]), ctl.link_pose(q, EE["right"])
    ctl.set_reference("right", TR, np.zeros(6), True)  # keeps the QP running (status ok)
    target = TL.copy()
    target[:3, 3] += [0.05, 0.0, 0.0]
    for _ in range(100):  # 0.2 s engaged toward +5 cm
        ctl.set_reference("left", target, np.zeros(6), True)
        r = ctl.step(q, DT)
        assert r.status == "ok", r.message
        q = q + r.qdot * DT
    ctl.set_reference("left", target, np.zeros(6), False)  # released here
    r = ctl.step(q, DT)
    q = q + r.qdot * DT
    released = _ee(ctl, q, "left")
    for _ in range(500):  # 1 s of what the node's hold sends: identity, engaged = false
        ctl.set_reference("left", np.eye(4), np.zeros(6), False)
        r = ctl.step(q, DT)
        assert r.status == "ok", r.message
        q = q + r.qdot * DT
    drift = np.linalg.norm(_ee(ctl, q, "left") - released)
    assert drift <= 1 * MM, "released left hand drifted %.3f m" % drift


def test_random_reference_sequences_never_move_a_held_arm():
    """Property: random engaged / disengaged / bad / stale references on both arms at 500 Hz.

    Each arm picks a mode every 40 steps (80 ms). engaged: a target within 10 cm of its start
    pose; disengaged: a random far pose with engaged = false; bad: a NaN pose (the core rejects
    it, the caller holds the arm, as the node does); stale: nothing sent, and after 0.25 s
    (the node's command_timeout_s) the arm is held. Whenever an arm is held (since release),
    its hand stays within 1 mm of where it was when the hold began.
    """
    ctl = C.make_controller()
    q = C.nominal_q(ctl)
    rng = np.random.default_rng(12)
    start = {arm: ctl.link_pose(q, EE[arm]) for arm in EE}
    modes = ("engaged", "disengaged", "bad", "stale")
    mode = {arm: "disengaged" for arm in EE}
    target = {arm: start[arm].copy() for arm in EE}
    stale_steps = {arm: 0 for arm in EE}
    held_at = {arm: None for arm in EE}  # hand position when the current hold began
    worst, held_steps, moved_steps = 0.0, 0, 0
    stale_limit = int(0.25 / DT)
    for k in range(4000):  # 8 s
        if k % 40 == 0:
            for arm in EE:
                mode[arm] = modes[rng.integers(len(modes))]
                if mode[arm] == "engaged":
                    target[arm] = start[arm].copy()
                    target[arm][:3, 3] += rng.uniform(-0.1, 0.1, 3)
                stale_steps[arm] = 0
        for arm in EE:
            m = mode[arm]
            if m == "engaged":
                ctl.set_reference(arm, target[arm], np.zeros(6), True)
            elif m == "disengaged":
                far = np.eye(4)
                far[:3, 3] = rng.uniform(-2.0, 2.0, 3)
                ctl.set_reference(arm, far, rng.uniform(-1, 1, 6), False)
            elif m == "bad":
                bad = target[arm].copy()
                bad[0, 3] = np.nan
                try:
                    ctl.set_reference(arm, bad, np.zeros(6), True)
                    raise AssertionError("a NaN reference was accepted")
                except ValueError:
                    ctl.hold(arm)
            else:
                stale_steps[arm] += 1
                if stale_steps[arm] > stale_limit:
                    ctl.hold(arm)
        held_now = {arm: not ctl.arm_engaged(arm) for arm in EE}
        for arm in EE:
            if held_now[arm] and held_at[arm] is None:
                held_at[arm] = _ee(ctl, q, arm)  # the pose it has when the hold takes effect
            elif not held_now[arm]:
                held_at[arm] = None
        r = ctl.step(q, DT)
        assert r.status in ("ok", "idle"), r.message
        q = q + r.qdot * DT
        for arm in EE:
            if held_at[arm] is not None:
                held_steps += 1
                worst = max(worst, float(np.linalg.norm(_ee(ctl, q, arm) - held_at[arm])))
            else:
                moved_steps += 1
    assert held_steps > 1000 and moved_steps > 1000  # both kinds of phase happened
    assert worst <= 1 * MM, "a held arm moved %.4f m" % worst


def test_vr_released_clutch_sends_the_current_hand_pose():
    """vr_node publishes, while the clutch is released, the end effector's pose (zero twist),
    never the last engaged pose; engaged references go out unchanged."""
    from safe_teleop.vr.core import outgoing_reference
    from safe_teleop.vr.data import Reference

    held = Reference(1.0, "left", np.array([0.5, 0.2, 0.9]), np.array([0.0, 0.0, 0.0, 1.0]),
                     np.array([0.1, 0, 0]), np.zeros(3), False)
    ee = (np.array([0.4, 0.25, 0.8]), np.array([0.0, 0.0, 0.7071068, 0.7071068]))
    out = outgoing_reference(held, ee)
    assert not out.engaged
    assert np.allclose(out.position, ee[0]) and np.allclose(out.orientation, ee[1])
    assert np.all(out.linear == 0.0) and np.all(out.angular == 0.0)
    engaged = Reference(1.0, "left", held.position, held.orientation, held.linear, held.angular,
                        True)
    assert outgoing_reference(engaged, ee) is engaged
    assert outgoing_reference(held, None) is held  # no tf: the flagged, ignored held pose
