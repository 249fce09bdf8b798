"""The bridge's QP stack: tracking, hierarchy, limits, optimality against osqp, failure paths."""

import numpy as np
import osqp
import pytest
import scipy.sparse as sp

from safe_teleop import controller as C

DT = 0.01  # s


@pytest.fixture(scope="module")
def ctl():
    return C.make_controller()


@pytest.fixture(autouse=True)
def _reset(ctl):
    ctl.clear_references()
    ctl.clear_obstacles()
    ctl.set_avoidance(True)
    yield


def _poses(ctl, q):
    return (ctl.link_pose(q, "hand_left_grasping_frame"),
            ctl.link_pose(q, "hand_right_grasping_frame"))


def _rot_z(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def _osqp(H, g, G, h):
    prob = osqp.OSQP()
    prob.setup(sp.csc_matrix(H), g, sp.csc_matrix(G), np.full(len(h), -np.inf), h,
               eps_abs=1e-11, eps_rel=1e-11, max_iter=200000, polishing=True, verbose=False)
    res = prob.solve(raise_error=False)
    return res.x, str(res.info.status)


def test_tracks_a_pose_offset(ctl):
    q = C.nominal_q(ctl)
    TL, TR = _poses(ctl, q)
    target = TL.copy()
    target[:3, 3] += [0.05, -0.03, 0.04]
    target[:3, :3] = _rot_z(0.2) @ target[:3, :3]
    ctl.set_reference("left", target, np.zeros(6), True)
    ctl.set_reference("right", TR, np.zeros(6), True)
    for _ in range(300):
        r = ctl.step(q, DT)
        assert r.status == "ok", r.message
        q = q + r.qdot * DT
    TL2, TR2 = _poses(ctl, q)
    assert np.linalg.norm(TL2[:3, 3] - target[:3, 3]) < 1e-3
    R_err = TL2[:3, :3].T @ target[:3, :3]
    assert np.arccos(np.clip((np.trace(R_err) - 1) / 2, -1, 1)) < 1e-2
    assert np.linalg.norm(TR2[:3, 3] - TR[:3, 3]) < 1e-3


def test_posture_does_not_change_level_one(ctl):
    q = C.nominal_q(ctl)
    q[3:] += 0.05  # away from the nominal posture: the postural task is busy
    TL, TR = _poses(ctl, q)
    ctl.set_reference("left", TL, np.array([0.05, 0, 0, 0, 0, 0.1]), True)
    ctl.set_reference("right", TR, np.array([0, 0.05, 0, 0, 0, 0]), True)
    # From rest the acceleration bounds (max_joint_acceleration * DT) are tight on most joints
    # and leave level 2 nothing; a few steps in, they are not: check the hierarchy every step.
    mask = np.array(ctl.active_mask())
    level2_moved = 0
    for _ in range(10):
        r = ctl.step(q, DT)
        assert r.status == "ok"
        x1 = np.zeros(ctl.dof)
        x1[mask] = ctl.last_qp(1)["x"]
        level2_moved += np.linalg.norm(r.qdot - x1) > 1e-3  # level 2 did move the null space
        for link in ("hand_left_grasping_frame", "hand_right_grasping_frame"):
            J = ctl.link_jacobian(q, link)
            assert np.allclose(J @ r.qdot, J @ x1, atol=1e-9)
        q = q + r.qdot * DT
    assert level2_moved >= 5


def test_joint_position_and_velocity_limits_hold(ctl):
    q = C.nominal_q(ctl)
    TL, TR = _poses(ctl, q)
    far = TL.copy()
    far[:3, 3] += [1.5, 1.0, 0.8]  # far outside the workspace
    ctl.set_reference("left", far, np.zeros(6), True)
    ctl.set_reference("right", TR, np.zeros(6), True)
    lo, hi, vmax = ctl.lower_limits(), ctl.upper_limits(), ctl.velocity_limits()
    for _ in range(300):
        r = ctl.step(q, DT)
        assert r.status == "ok", r.message
        assert np.all(np.abs(r.qdot) <= vmax + 1e-9)
        q = q + r.qdot * DT
        assert np.all(q[3:] >= lo[3:] - 1e-9) and np.all(q[3:] <= hi[3:] + 1e-9)
    # The limit rows are written over the commanded horizon H (command_horizon_s, 0.1 s): a
    # joint closes its gap to the limit by at most DT / H per step, so it ends just short of it.
    assert np.any(np.isclose(q[3:], lo[3:], atol=1e-3) | np.isclose(q[3:], hi[3:], atol=1e-3))


def _collect_qps(ctl):
    """QPs of a run that drives the left hand into a box: collision rows near/at activity."""
    q = C.nominal_q(ctl)
    TL, TR = _poses(ctl, q)
    V, F = C.box_mesh(TL[:3, 3] + [0.25, 0, 0], [0.15, 0.15, 0.15])
    ctl.set_obstacle("box", V, F)
    ctl.set_reference("right", TR, np.zeros(6), True)
    qps, near_active = [], 0
    for k in range(150):
        ref = TL.copy()
        ref[:3, 3] += [min(0.004 * k, 0.5), 0, 0]
        ctl.set_reference("left", ref, np.array([0.4, 0, 0, 0, 0, 0]), True)
        r = ctl.step(q, DT)
        assert r.status == "ok", r.message
        if r.constraint_rows and k % 5 == 0:
            qps.append(ctl.last_qp(1))
            qps.append(ctl.last_qp(2))
        near_active += any(p.active for p in r.pairs)
        q = q + r.qdot * DT
    return qps, near_active


def test_qp_solutions_are_feasible_and_optimal_against_osqp(ctl):
    qps, near_active = _collect_qps(ctl)
    assert near_active > 20, "the run must exercise active collision constraints"
    assert len(qps) > 10
    for qp in qps:
        H, g, G, h, x = qp["H"], qp["g"], qp["G"], qp["h"], qp["x"]
        if H.size == 0:
            continue
        assert qp["status"] == "optimal"
        assert np.all(G @ x <= h + 1e-9)
        x_ref, status = _osqp(H, g, G, h)
        assert "solved" in status
        f = 0.5 * x @ H @ x + g @ x
        f_ref = 0.5 * x_ref @ H @ x_ref + g @ x_ref
        assert f <= f_ref + 1e-8 * (1 + abs(f_ref))
        assert np.allclose(x, x_ref, atol=1e-5)


def test_solver_agrees_with_osqp_on_nearly_active_random_qps():
    import safe_teleop_core

    rng = np.random.default_rng(5)
    compared = 0
    for _ in range(200):
        n, m = 18, 30
        M = rng.normal(size=(n, n))
        H = M @ M.T + 1e-3 * np.eye(n)
        g = rng.normal(size=n)
        G = rng.normal(size=(m, n))
        x0 = rng.normal(size=n) * 0.1
        h = G @ x0 + rng.uniform(0, 1e-7, m)  # every row within 1e-7 of active at x0
        x, status = safe_teleop_core.solve_qp(H, g, G, h)
        assert status == "optimal"
        assert np.all(G @ x <= h + 1e-9)
        x_ref, osqp_status = _osqp(H, g, G, h)
        if "solved" not in osqp_status:  # osqp ran out of iterations: no reference
            continue
        compared += 1
        f, f_ref = 0.5 * x @ H @ x + g @ x, 0.5 * x_ref @ H @ x_ref + g @ x_ref
        assert f <= f_ref + 1e-7 * (1 + abs(f_ref))
    assert compared >= 190


def test_deep_penetration_allows_every_motion_that_does_not_approach(ctl):
    """The hand 25 cm deep in a box (deeper than max_recovery_depth_m): it used to freeze
    (qp_infeasible, zero velocity); now every motion that does not approach is allowed, and a
    reference out of the box drives it out without any pair ever getting closer."""
    q = C.nominal_q(ctl)
    TL, TR = _poses(ctl, q)
    centre = TL[:3, 3] + [0.05, 0.0, 0.0]
    V, F = C.box_mesh(centre, [0.5, 0.5, 0.5])  # the hand is deep inside
    ctl.set_obstacle("box", V, F)
    out = TL.copy()
    out[:3, 3] += [-0.1, 0.0, 0.0]  # toward the nearest face (-x), outside the box
    ctl.set_reference("left", out, np.zeros(6), True)
    ctl.set_reference("right", TR, np.zeros(6), True)
    r = ctl.step(q, DT)
    assert r.status == "ok", r.message
    assert "deeper than max_recovery_depth_m" in r.message
    d0 = r.min_obstacle_distance_m
    assert d0 < -ctl.params.max_recovery_depth_m
    prev = {}
    for _ in range(300):
        r = ctl.step(q, DT)
        assert r.status == "ok", r.message
        for p in r.pairs:  # no pair in the QP gets closer than it was (first order, 1e-6)
            if p.obstacle and (p.a, p.b) in prev:
                assert p.distance >= prev[(p.a, p.b)] - 1e-4, (p.a, p.distance)
        prev = {(p.a, p.b): p.distance for p in r.pairs if p.obstacle}
        q = q + r.qdot * DT
    assert r.min_obstacle_distance_m > d0 + 0.05  # it did move out
    ctl.set_avoidance(False)
    assert ctl.step(q, DT).status == "ok"


def test_bad_input_commands_zero(ctl):
    q = C.nominal_q(ctl)
    TL, _ = _poses(ctl, q)
    assert ctl.step(q, DT).status == "idle"  # nothing engaged: hold still
    ctl.set_reference("left", TL, np.zeros(6), True)
    bad = q.copy()
    bad[5] = np.nan
    for args, word in (((bad, DT), "finite"), ((q, 0.0), "dt"), ((q[:5], DT), "entries"),
                       ((q, float("nan")), "dt")):
        r = ctl.step(*args)
        assert r.status == "bad_input" and word in r.message
        assert np.all(r.qdot == 0)
    nan_pose = TL.copy()
    nan_pose[0, 3] = np.nan
    with pytest.raises(ValueError, match="finite"):
        ctl.set_reference("left", nan_pose, np.zeros(6), True)
    sheared = TL.copy()
    sheared[:3, :3] *= 1.5
    with pytest.raises(ValueError, match="rigid"):
        ctl.set_reference("left", sheared, np.zeros(6), True)
    with pytest.raises(ValueError, match="left"):
        ctl.set_reference("middle", TL, np.zeros(6), True)
    with pytest.raises(ValueError, match="out of range"):
        ctl.set_obstacle("x", np.eye(4, 3), np.array([[0, 1, 9]] * 4))
    assert ctl.obstacle_ids() == []
    assert ctl.step(q, DT).status == "ok"  # the last valid state is kept


def test_bad_params_are_rejected():
    with pytest.raises(Exception, match="d_influence_m"):
        C.load_params(d_influence_m=0.01, d_safety_m=0.05)
    with pytest.raises(Exception, match="unknown controller parameter"):
        C.load_params(no_such_gain=1.0)
    with pytest.raises(Exception, match="epsilon"):
        C.load_params(epsilon=2.0)


def test_virtual_base_moves_only_when_enabled():
    far_x = 0.8  # m ahead of the left hand: out of the arm's reach
    for use_base in (False, True):
        ctl = C.make_controller(C.load_params(use_base=use_base))
        q = C.nominal_q(ctl)
        TL, TR = _poses(ctl, q)
        target_l, target_r = TL.copy(), TR.copy()
        target_l[0, 3] += far_x
        target_r[0, 3] += far_x
        ctl.set_reference("left", target_l, np.zeros(6), True)
        ctl.set_reference("right", target_r, np.zeros(6), True)
        vmax = ctl.velocity_limits()
        for _ in range(400):
            r = ctl.step(q, DT)
            assert r.status == "ok", r.message
            assert np.all(np.abs(r.qdot[:3]) <= vmax[:3] + 1e-9)
            q = q + r.qdot * DT
        reached = np.linalg.norm(_poses(ctl, q)[0][:3, 3] - target_l[:3, 3])
        if use_base:
            assert q[0] > 0.5 and reached < 5e-3
        else:
            assert np.all(q[:3] == 0.0) and reached > 0.1
