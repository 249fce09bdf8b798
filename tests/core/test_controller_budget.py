"""The pair budget against coal: which pairs become rows, how many are dropped, the minimum.

A crowded scene (20 convex obstacles around the hands, every self pair of the default list)
puts more pairs within d_i than max_pairs allows. At every checked step of a 500 Hz run, coal
(the independent oracle) measures every self pair and every capsule-obstacle pair at the step's
q; by the budget's definition the rows are the max_pairs closest pairs within d_i, the rest of
those are dropped, and min_obstacle_distance_m is the closest obstacle pair. The controller must
agree, whatever it skips to get there.
"""

import coal
import numpy as np
import pytest
from coal_oracle import coal_capsule, coal_convex
from scipy.spatial import ConvexHull

from safe_teleop import controller as C

pytest.importorskip("safe_teleop_core")

DT = 0.002  # s
EE = ("hand_left_grasping_frame", "hand_right_grasping_frame")


def _distance(s1, t1, s2, t2) -> float:
    return coal.distance(s1, t1, s2, t2, coal.DistanceRequest(), coal.DistanceResult())


def _crowded_controller(seed: int = 11, count: int = 20):
    """Default controller with ``count`` random hulls 15-30 cm from the hands (none closer than
    5 cm to the robot at the start). Returns (controller, q, obstacles as (V, F) by id)."""
    ctl = C.make_controller()
    q = C.nominal_q(ctl)
    rng = np.random.default_rng(seed)
    hands = [ctl.link_pose(q, link)[:3, 3] for link in EE]
    meshes = {}
    tries = 0
    while len(meshes) < count and tries < 2000:
        tries += 1
        direction = rng.normal(size=3)
        direction /= np.linalg.norm(direction)
        centre = hands[len(meshes) % 2] + direction * rng.uniform(0.15, 0.30)
        points = centre + rng.normal(size=(16, 3)) * rng.uniform(0.03, 0.07)
        hull = ConvexHull(points)
        used = np.unique(hull.simplices)
        remap = {old: new for new, old in enumerate(used)}
        tris = np.array([[remap[i] for i in tri] for tri in hull.simplices])
        name = "b%d" % len(meshes)
        ctl.set_obstacle(name, points[used], tris)
        if ctl.step(q, DT).min_obstacle_distance_m < 0.05:
            ctl.remove_obstacle(name)
            continue
        meshes[name] = (points[used], tris)
    assert len(meshes) == count
    return ctl, q, meshes


def _oracle(ctl, q, meshes, self_pairs, d_i):
    """coal distances of every pair at q: {(a, b): d} for self pairs and obstacle pairs."""
    caps = {c["name"]: c for c in ctl.capsules_at(q)}
    shapes = {n: coal_capsule(c["a"], c["b"], c["radius"]) for n, c in caps.items()}
    out = {}
    for a, b in self_pairs:
        out[(a, b)] = _distance(*shapes[a], *shapes[b])
    identity = coal.Transform3s()
    for name, (V, F) in meshes.items():
        convex = coal_convex(V, F)
        for n, (s, t) in shapes.items():
            out[(n, "obstacle:" + name)] = _distance(s, t, convex, identity)
    return out


def test_rows_dropped_and_minimum_are_those_of_every_pair():
    ctl, q, meshes = _crowded_controller()
    params = ctl.params
    d_i, budget = params.d_influence_m, params.max_pairs
    self_pairs = ctl.self_pairs()
    T0 = [ctl.link_pose(q, link) for link in EE]
    checked = crowded = compared = 0
    for i in range(300):
        t = i * DT
        for arm, T, sign in (("left", T0[0], 1.0), ("right", T0[1], -1.0)):
            pose = T.copy()  # 6 cm circles at 1 Hz in the y-z plane
            w = 2 * np.pi
            offset = np.array([0.0, sign * (np.cos(w * t) - 1), np.sin(w * t)])
            pose[:3, 3] = T[:3, 3] + 0.06 * offset
            twist = np.zeros(6)
            twist[:3] = 0.06 * w * np.array([0.0, -sign * np.sin(w * t), np.cos(w * t)])
            ctl.set_reference(arm, pose, twist, True)
        r = ctl.step(q, DT)
        assert r.status == "ok", r.message
        if i % 3 == 0:
            truth = _oracle(ctl, q, meshes, self_pairs, d_i)
            near = sorted((d, pair) for pair, d in truth.items() if d < d_i)
            checked += 1
            # pairs within 1e-6 of d_i may fall on either side of it: the count is then not
            # defined to that precision
            if any(abs(d - d_i) < 1e-6 for d in truth.values()):
                continue
            assert r.dropped_pairs == max(0, len(near) - budget), (i, len(near))
            crowded += len(near) > budget
            obstacle = [d for pair, d in truth.items() if pair[1].startswith("obstacle:")]
            assert abs(r.min_obstacle_distance_m - min(obstacle)) < 1e-6
            rows = {(p.a, p.b) for p in r.pairs if p.in_qp}
            assert len(rows) == r.constraint_rows
            kept = near[:budget]
            if len(near) > budget and near[budget][0] - near[budget - 1][0] < 1e-6:
                continue  # a tie at the budget's edge: either pair may be kept
            compared += 1
            # every row is one of the budget's pairs; a kept pair without a row is one no
            # active dof can move (no gradient)
            assert rows <= {pair for _, pair in kept}, rows - {pair for _, pair in kept}
            assert len(rows) >= len(kept) - 2
        q = q + np.asarray(r.qdot) * DT
    assert checked == 100
    assert crowded > 50, crowded  # the budget was binding in most checked steps
    assert compared > 50, compared


def test_pairs_beyond_the_budget_are_not_queried():
    """Speed, not semantics: in the crowded scene, capsule-obstacle pairs that are certainly
    within d_i but beyond the budget are counted as dropped without an exact query, so the
    queries per step stay below the obstacle pairs within d_i (those the budget had to rank)."""
    ctl, q, meshes = _crowded_controller()
    d_i = ctl.params.d_influence_m
    T0 = [ctl.link_pose(q, link) for link in EE]
    fewer = checked = 0
    for i in range(120):
        for arm, T in (("left", T0[0]), ("right", T0[1])):
            ctl.set_reference(arm, T, np.zeros(6), True)
        r = ctl.step(q, DT)
        assert r.status == "ok", r.message
        if i >= 20 and i % 5 == 0:
            truth = _oracle(ctl, q, meshes, [], d_i)
            within = sum(d < d_i for d in truth.values())
            checked += 1
            fewer += r.distance_queries < within
        q = q + np.asarray(r.qdot) * DT
    assert fewer == checked == 20
