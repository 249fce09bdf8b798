"""StepResult.limiting_joints: the dofs held at a position limit at the QP solution.

The bridge publishes it as ControllerStatus.limiting_joints, so a user (and vr_bridge.test) can
tell a hand that stops short because its reference is out of reach from one that does not
follow. Expected values come from the geometry: a reference 1.5 m away from the right hand is out
of reach, so after 2 s some right-arm or torso joint must sit at its position limit and be listed;
a reference 3 cm away is in free space and nothing is listed. Integration at 500 Hz.
"""

import numpy as np

from safe_teleop import controller as C

DT = 0.002  # s: the bridge's 500 Hz
EE_RIGHT = "hand_right_grasping_frame"


def _run(offset_m, seconds):
    ctl = C.make_controller()
    q = C.nominal_q(ctl)
    target = ctl.link_pose(q, EE_RIGHT)
    target[:3, 3] += offset_m
    r = None
    for _ in range(int(seconds / DT)):
        ctl.set_reference("right", target, np.zeros(6), True)
        r = ctl.step(q, DT)
        assert r.status == "ok", r.message
        q = q + r.qdot * DT
    return ctl, q, r


def test_out_of_reach_reference_lists_the_joints_at_their_limits():
    ctl, q, r = _run(np.array([0.0, -1.5, 0.0]), 2.0)  # 1.5 m to the robot's right
    names = list(ctl.joint_names())
    lo, hi = np.asarray(ctl.lower_limits()), np.asarray(ctl.upper_limits())
    assert r.limiting_joints, "an out-of-reach reference and no joint at its limit"
    for name in r.limiting_joints:
        i = names.index(name)
        gap = min(q[i] - lo[i], hi[i] - q[i])
        # held: q + qdot H lands on the limit, so q is at most v_max H from it
        v_max = float(np.asarray(ctl.velocity_limits())[i])
        assert gap <= v_max * ctl.params.command_horizon_s + 1e-6, (name, gap)
        assert "left" not in name, "the left arm has no reference, %s listed" % name


def test_reference_in_free_space_lists_nothing():
    _, _, r = _run(np.array([0.03, 0.0, 0.0]), 0.5)
    assert list(r.limiting_joints) == []
