"""Regression: obstacles that arrive with a link already inside d_s (issue 3 follow-up).

The live bridge (500 Hz) stopped for good with "level 1 QP: infeasible" when the table was
named in pick_place_000: the mesher's box for the table top (planar points -> the fallback box,
z 0.697-0.737 m) arrived while the left hand was lowering to the apple, its safety capsule
already 15 mm inside the box. The damping row then asked the hand to separate at
eps (d_s - d) / dt = 0.5 * 0.045 / 0.002 = 11 m/s, beyond the joint velocity limits; at 50 Hz
(in-process replay) the same row asks 1.1 m/s, which was feasible. With zero velocity commanded
the next step is the same QP, so the robot never moved again.

The fix (controller.cpp): the separation demanded from a pair inside d_s is capped to
``max_separation_velocity_mps``; if level 1 is still infeasible, only the rows of pairs inside
d_s are relaxed (slack penalised by ``violation_weight``, and "do not approach", n^T J qdot <= 0,
stays hard); every other row stays hard.
"""

import numpy as np
import pytest

from safe_teleop import controller as C

safe_teleop_core = pytest.importorskip("safe_teleop_core")

#: /safe_teleop/joint_command of the live run at the first infeasible step (controller order).
Q_LIVE_FAIL = [0.0, 0.0, 0.0, 0.20578, 0.411265, 0.449015, 1.559227, 2.021894, -1.800053,
               -0.817941, -0.231811, 0.424575, -0.148451, 1.34725, 2.198863, -1.270404,
               -1.083033, -0.102604, 0.0, -0.75]

#: The mesher's table obstacle of that run (world frame, m).
TABLE_LO = np.array([0.46647, -0.43254, 0.69672])
TABLE_HI = np.array([0.88545, 0.47654, 0.73672])


def box_mesh(lo, hi):
    """Vertices (8 x 3, m) and outward triangles (12 x 3) of an axis-aligned box."""
    lo = np.asarray(lo, dtype=float)
    hi = np.asarray(hi, dtype=float)
    V = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                  for z in (lo[2], hi[2])])
    F = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                  [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]],
                 dtype=np.int32)
    return V, F


def hold_hands(ctl, q):
    """Both arms engaged, reference = where the hands are (zero feedforward)."""
    for arm in ("left", "right"):
        ctl.set_reference(arm, ctl.link_pose(q, "hand_%s_grasping_frame" % arm), np.zeros(6), True)


def pair_distance(result, a, b):
    for p in result.pairs:
        if p.a == a and p.b == b:
            return p.distance
    raise AssertionError("pair %s|%s not evaluated" % (a, b))


def table_controller(**overrides):
    ctl = C.make_controller(C.load_params(**overrides))
    ctl.set_obstacle("table", *box_mesh(TABLE_LO, TABLE_HI))
    q = np.array(Q_LIVE_FAIL)
    hold_hands(ctl, q)
    return ctl, q


def test_uncapped_rows_were_infeasible_at_500hz():
    """The cause: without the cap the hard level-1 QP of the live step has no solution."""
    ctl, q = table_controller(max_separation_velocity_mps=1e3)
    r = ctl.step(q, 0.002)
    d = pair_distance(r, "hand_left_safety_box", "obstacle:table")
    assert -0.02 < d < -0.01  # the hand capsule is inside the table box (as live: -0.0154 m)
    qp = ctl.last_qp(1)  # the hard problem (the relaxed one solved it)
    _, status = safe_teleop_core.solve_qp(qp["H"], qp["g"], qp["G"], qp["h"])
    assert status == "infeasible"
    assert r.status == "ok" and r.qp_status == "relaxed" and r.relaxed_rows == 1
    # At 50 Hz the same row is ten times milder and was feasible (the in-process replay).
    r50 = ctl.step(q, 0.02)
    assert r50.status == "ok" and r50.qp_status == "optimal"


@pytest.mark.parametrize("rate_hz", [50.0, 500.0])
def test_live_failure_now_recovers(rate_hz):
    """Default parameters: the live step solves, and the hand leaves the table box steadily."""
    ctl, q = table_controller()
    dt = 1.0 / rate_hz
    cap = ctl.params.max_separation_velocity_mps
    r = ctl.step(q, dt)
    assert r.status == "ok", r.message
    d_prev = pair_distance(r, "hand_left_safety_box", "obstacle:table")
    steps = int(round(0.2 / dt))
    for _ in range(steps):
        q = q + r.qdot * dt
        r = ctl.step(q, dt)
        assert r.status == "ok", r.message
        d = pair_distance(r, "hand_left_safety_box", "obstacle:table")
        assert d >= d_prev - 1e-6  # never deeper
        # no violent escape: the capped demand (plus the second-order term of one step)
        assert d - d_prev <= cap * dt * 1.5 + 1e-4
        d_prev = d
    d0 = pair_distance(table_controller()[0].step(np.array(Q_LIVE_FAIL), dt),
                       "hand_left_safety_box", "obstacle:table")
    assert d_prev - d0 > 0.5 * cap * 0.2  # it did separate (about cap m/s for 0.2 s)
    assert float(np.max(np.abs(r.qdot))) > 0  # not stopped


def sandwich_controller():
    """The left hand's safety capsule between two small cubes, 10 mm from each (d_s = 30 mm)."""
    ctl = C.make_controller()
    q = C.nominal_q(ctl)
    caps = {c["name"]: c for c in ctl.capsules_at(q)}
    hand = caps["hand_left_safety_box"]
    mid = 0.5 * (np.asarray(hand["a"]) + np.asarray(hand["b"]))
    axis = np.asarray(hand["b"]) - np.asarray(hand["a"])
    side = np.cross(axis, [0.0, 0.0, 1.0])
    if np.linalg.norm(side) < 1e-6:
        side = np.cross(axis, [1.0, 0.0, 0.0])
    side /= np.linalg.norm(side)
    gap = hand["radius"] + 0.010 + 0.01  # cube centre: 10 mm clearance + half of a 20 mm cube
    for name, sign in (("plus", 1.0), ("minus", -1.0)):
        c = mid + sign * gap * side
        # a cube aligned with `side` is enough: use its axis-aligned bounding cube, shrunk so
        # its clearance stays inside d_s
        ctl.set_obstacle(name, *box_mesh(c - 0.01, c + 0.01))
    hold_hands(ctl, q)
    return ctl, q


def test_relaxed_when_capped_rows_still_conflict():
    """Two pairs inside d_s with opposite normals: relaxed, and no row is broken."""
    ctl, q = sandwich_controller()
    dt = 0.002
    r = ctl.step(q, dt)
    names = ("obstacle:plus", "obstacle:minus")
    d0 = [pair_distance(r, "hand_left_safety_box", n) for n in names]
    assert all(0.0 < d < ctl.params.d_safety_m for d in d0), d0
    assert r.status == "ok", r.message
    assert r.qp_status == "relaxed" and r.relaxed_rows >= 2
    assert "hand_left_safety_box|obstacle:plus" in r.message
    qp = ctl.last_qp(1)
    gx = qp["G"] @ qp["x"]
    h = qp["h"]
    hard = h >= 0
    assert np.all(gx[hard] <= h[hard] + 1e-6)   # limits and pairs outside d_s: hard
    assert np.all(gx[~hard] <= 1e-6)             # pairs inside d_s: never approach
    # The right arm still tracks a reference: it is not stopped by the left hand's trouble.
    T = ctl.link_pose(q, "hand_right_grasping_frame")
    T[:3, 3] += [0.0, -0.05, 0.0]
    ctl.set_reference("right", T, np.zeros(6), True)
    start = ctl.link_pose(q, "hand_right_grasping_frame")[:3, 3]
    d_min = list(d0)
    for _ in range(250):
        r = ctl.step(q, dt)
        assert r.status == "ok", r.message
        q = q + r.qdot * dt
        for k, n in enumerate(names):
            d_min[k] = min(d_min[k], pair_distance(r, "hand_left_safety_box", n))
    assert all(d_min[k] >= d0[k] - 1e-4 for k in range(2)), (d0, d_min)
    moved = ctl.link_pose(q, "hand_right_grasping_frame")[:3, 3] - start
    assert moved[1] < -0.03


def test_bad_relaxation_parameters_are_rejected():
    for key, value in (("max_separation_velocity_mps", 0.0), ("violation_weight", -1.0),
                       ("max_separation_velocity_mps", float("nan"))):
        with pytest.raises(Exception, match=key):
            C.load_params(**{key: value})
