"""What is commanded is what was certified (issue 12, item 3), measured with coal.

The node publishes q + qdot * H (H = trajectory_lead_s = command_horizon_s, 0.1 s) as the
trajectory point. Every such point (StepResult.q_command) must keep every link at least
d_s - 1 mm from every obstacle, and the hands d_s - 1 mm apart, measured with coal on the
capsules. At the bridge's 500 Hz with the kinematic integration q <- q + qdot dt.
The same runs with the damping written over dt instead (command_horizon_s = 0, the old
controller) show that the published point then lies inside d_s: the check is not vacuous.
"""

import coal
import numpy as np
import pytest
from coal_oracle import coal_capsule, coal_convex

from safe_teleop import controller as C

DT = 0.002  # s: 500 Hz
LEAD = 0.1  # s: the node's trajectory_lead_s
MM = 1e-3


def _distance(s1, t1, s2, t2):
    return coal.distance(s1, t1, s2, t2, coal.DistanceRequest(), coal.DistanceResult())


def _robot_box(ctl, q, box, box_tf):
    return min(_distance(*coal_capsule(c["a"], c["b"], c["radius"]), box, box_tf)
               for c in ctl.capsules_at(q))


def _hands(ctl, q):
    hands = [c for c in ctl.capsules_at(q)
             if c["name"] in ("hand_left_safety_box", "hand_right_safety_box")]
    return _distance(*coal_capsule(hands[0]["a"], hands[0]["b"], hands[0]["radius"]),
                     *coal_capsule(hands[1]["a"], hands[1]["b"], hands[1]["radius"]))


def _through_box(horizon, speed):
    """The left gripper's reference goes straight through a box at ``speed`` (m/s, also fed
    forward); the smallest coal distance of the commanded point q + qdot LEAD over the run."""
    ctl = C.make_controller(C.load_params(command_horizon_s=horizon))
    q = C.nominal_q(ctl)
    TL = ctl.link_pose(q, "hand_left_grasping_frame")
    TR = ctl.link_pose(q, "hand_right_grasping_frame")
    centre, size = TL[:3, 3] + [0.30, 0.0, 0.0], np.array([0.15, 0.15, 0.15])
    V, F = C.box_mesh(centre, size)
    ctl.set_obstacle("box", V, F)
    box, box_tf = coal.Box(*size), coal.Transform3s()
    box_tf.setTranslation(centre)
    ctl.set_reference("right", TR, np.zeros(6), True)
    travel = 0.6
    closest_cmd, closest_q, statuses = np.inf, np.inf, set()
    for k in range(int((travel / speed + 1.0) / DT)):
        s = min(speed * k * DT, travel)
        ref = TL.copy()
        ref[:3, 3] += [s, 0.0, 0.0]
        ctl.set_reference("left", ref, np.array([speed if s < travel else 0.0, 0, 0, 0, 0, 0]),
                          True)
        r = ctl.step(q, DT)
        statuses.add(r.status)
        published = q + r.qdot * LEAD  # what the node sends (trajectory_lead_s)
        if horizon > 0:
            assert np.allclose(r.q_command, published, atol=1e-12)
        if k % 5 == 0 or r.min_obstacle_distance_m < 0.06:
            closest_cmd = min(closest_cmd, _robot_box(ctl, published, box, box_tf))
        q = q + r.qdot * DT
        closest_q = min(closest_q, _robot_box(ctl, q, box, box_tf)) if k % 5 == 0 else closest_q
    return closest_cmd, closest_q, statuses, ctl.params.d_safety_m


@pytest.mark.parametrize("speed", [0.2, 0.5])
def test_published_points_keep_the_safety_distance(speed):
    closest_cmd, closest_q, statuses, d_s = _through_box(LEAD, speed)
    assert statuses == {"ok"}
    assert closest_cmd >= d_s - 1 * MM, "published point %.4f m from the box" % closest_cmd
    assert closest_q < d_s + 10 * MM  # the reference did push the hand up to the box


def test_damping_over_dt_publishes_points_inside_the_safety_distance():
    """The old controller (rows over dt = 2 ms, point sent 0.1 s ahead): not certified."""
    closest_cmd, _, statuses, d_s = _through_box(0.0, 0.5)
    assert statuses == {"ok"}
    assert closest_cmd < d_s - 1 * MM


def test_crossing_hands_published_points_keep_apart():
    ctl = C.make_controller()
    q = C.nominal_q(ctl)
    TL = ctl.link_pose(q, "hand_left_grasping_frame")
    TR = ctl.link_pose(q, "hand_right_grasping_frame")
    closest = np.inf
    for k in range(int(2.5 / DT)):
        a = min(k * DT / 1.5, 1.0)
        ref_l, ref_r = TL.copy(), TR.copy()
        ref_l[:3, 3] = (1 - a) * TL[:3, 3] + a * TR[:3, 3]
        ref_r[:3, 3] = (1 - a) * TR[:3, 3] + a * TL[:3, 3]
        ctl.set_reference("left", ref_l, np.zeros(6), True)
        ctl.set_reference("right", ref_r, np.zeros(6), True)
        r = ctl.step(q, DT)
        assert r.status == "ok", r.message
        if k % 5 == 0 or r.min_self_distance_m < 0.06:
            closest = min(closest, _hands(ctl, r.q_command))
        q = q + r.qdot * DT
    assert closest >= ctl.params.d_safety_m - 1 * MM


def test_random_obstacles_and_targets_published_points_keep_the_safety_distance():
    """Five random boxes around the hands, random hand targets every 0.4 s, 6 s at 500 Hz."""
    ctl = C.make_controller()
    q = C.nominal_q(ctl)
    rng = np.random.default_rng(7)
    T0 = [ctl.link_pose(q, link) for link in ("hand_left_grasping_frame",
                                               "hand_right_grasping_frame")]
    boxes = []
    for i in range(5):
        side = T0[i % 2][:3, 3]
        while True:
            centre = side + rng.uniform([0.1, -0.3, -0.3], [0.45, 0.3, 0.2])
            size = rng.uniform(0.05, 0.15, 3)
            box, tf = coal.Box(*size), coal.Transform3s()
            tf.setTranslation(centre)
            if _robot_box(ctl, q, box, tf) > 0.08:  # not on the robot at the start
                break
        V, F = C.box_mesh(centre, size)
        ctl.set_obstacle("box%d" % i, V, F)
        boxes.append((box, tf))
    targets = [T.copy() for T in T0]
    closest = np.inf
    for k in range(int(6.0 / DT)):
        if k % 200 == 0:
            for i in range(2):
                targets[i] = T0[i].copy()
                targets[i][:3, 3] += rng.uniform([-0.1, -0.25, -0.25], [0.4, 0.25, 0.2])
        for i, arm in enumerate(("left", "right")):
            ctl.set_reference(arm, targets[i], np.zeros(6), True)
        r = ctl.step(q, DT)
        assert r.status == "ok", r.message
        if k % 5 == 0 or r.min_obstacle_distance_m < 0.06:
            closest = min(closest, min(_robot_box(ctl, r.q_command, b, t) for b, t in boxes))
        q = q + r.qdot * DT
    assert closest >= ctl.params.d_safety_m - 1 * MM, "published point %.4f m" % closest



@pytest.mark.slow
def test_replay_published_points_keep_each_obstacles_safety_distance(monkeypatch):
    """Along the pick_place_000 replay (lockstep, the twin, the obstacle pipeline): every
    point the node would publish, q + qdot * 0.1 s, keeps every capsule at least its obstacle's
    d_s - 1 mm from every obstacle the controller holds (coal on the controller's meshes)."""
    from pathlib import Path

    from safe_teleop.sim.evaluation import core_adapter
    from safe_teleop.sim.evaluation.replay import core_available, run_replay
    from safe_teleop.sim.scenes.scene import load_scene

    if not core_available():
        pytest.skip("safe_teleop_core is not built")
    scene = load_scene(Path(__file__).resolve().parents[2] /
                       "catkin_ws/src/safe_teleop/scenes/pick_place_000.yaml")
    seen = {"checked": 0, "worst": np.inf, "rates": set()}
    original = core_adapter.CoreAdapter.step

    def step(self, references, dt):
        out = original(self, references, dt)
        r = self.last_result
        seen["rates"].add(round(1.0 / dt))
        if r is None or r.status != "ok" or r.min_obstacle_distance_m > 0.08:
            return out
        ctl = self.controller
        assert np.allclose(r.q_command, self.q() + np.asarray(r.qdot) * r.command_horizon_s)
        at = ctl.capsules_at(r.q_command)
        for oid in ctl.obstacle_ids():
            # an obstacle applies to the capsules it does not exclude (the bystander layer)
            excluded = set(ctl.obstacle_excluded_capsules(oid))
            caps = [coal_capsule(c["a"], c["b"], c["radius"]) for c in at
                    if c["name"] not in excluded]
            shape = coal_convex(*ctl.obstacle_mesh(oid))
            d = min(_distance(s, t, shape, coal.Transform3s()) for s, t in caps)
            seen["worst"] = min(seen["worst"], d - (ctl.obstacle_d_safety(oid) - 1 * MM))
        seen["checked"] += 1
        return out

    monkeypatch.setattr(core_adapter.CoreAdapter, "step", step)
    result, _, _ = run_replay(scene, avoidance=True)
    print("replay at %s Hz: %d published points within 8 cm checked, worst margin %.4f m"
          % (sorted(seen["rates"]), seen["checked"], seen["worst"]))
    assert seen["checked"] > 50
    assert seen["worst"] >= 0.0
    assert not result["collided"]
