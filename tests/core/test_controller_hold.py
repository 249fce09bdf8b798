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
