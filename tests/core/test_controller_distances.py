"""Bridge distances (closed-form capsule-capsule, FCL capsule-convex) against coal, the oracle."""

import coal
import numpy as np
import pytest
from coal_oracle import coal_capsule, coal_convex
from scipy.spatial import ConvexHull

import safe_teleop_core


def _coal_distance(s1, t1, s2, t2):
    req, res = coal.DistanceRequest(), coal.DistanceResult()
    d = coal.distance(s1, t1, s2, t2, req, res)
    return d, res.getNearestPoint1(), res.getNearestPoint2()


def _random_hull(rng):
    pts = rng.normal(size=(30, 3)) * rng.uniform(0.05, 0.3, size=3) + rng.uniform(-0.2, 0.2, 3)
    hull = ConvexHull(pts)
    used = np.unique(hull.simplices)
    remap = {old: new for new, old in enumerate(used)}
    tris = np.array([[remap[i] for i in tri] for tri in hull.simplices])
    return pts[used], tris


def test_capsule_capsule_matches_coal():
    rng = np.random.default_rng(3)
    worst = 0.0
    for _ in range(2000):
        a0, a1, b0, b1 = (rng.uniform(-0.4, 0.4, 3) for _ in range(4))
        ra, rb = rng.uniform(0.01, 0.15, 2)
        ours = safe_teleop_core.capsule_capsule_distance(a0, a1, ra, b0, b1, rb)
        s1, t1 = coal_capsule(a0, a1, ra)
        s2, t2 = coal_capsule(b0, b1, rb)
        d, p1, p2 = _coal_distance(s1, t1, s2, t2)
        worst = max(worst, abs(ours["distance"] - d))
        if d > 1e-3:  # witness points are unique for separated capsules
            assert np.allclose(ours["point_a"], p1, atol=1e-6)
            assert np.allclose(ours["point_b"], p2, atol=1e-6)
            n = (p2 - p1) / np.linalg.norm(p2 - p1)
            assert np.allclose(ours["normal"], n, atol=1e-6)
    assert worst < 1e-6


def test_capsule_convex_matches_coal():
    """Exact (1e-6) while the capsule's axis is outside the obstacle, conservative inside it.

    Three regimes: separated (FCL GJK), overlapping with the axis outside (exact segment-polytope
    distance minus the radius), axis inside (face-normal depth: never shallower than coal's EPA).
    """
    rng = np.random.default_rng(4)
    worst, counts = 0.0, {"separated": 0, "shallow": 0, "deep": 0}
    for _ in range(1500):
        V, F = _random_hull(rng)
        a0, a1 = rng.uniform(-0.6, 0.6, 3), rng.uniform(-0.6, 0.6, 3)
        r = rng.uniform(0.02, 0.12)
        ours = safe_teleop_core.capsule_convex_distance(a0, a1, r, V, F)
        s1, t1 = coal_capsule(a0, a1, r)
        d, p1, p2 = _coal_distance(s1, t1, coal_convex(V, F), coal.Transform3s())
        if d > 0:
            counts["separated"] += 1
            worst = max(worst, abs(ours["distance"] - d))
            assert np.allclose(ours["point_a"], p1, atol=1e-4)
            assert np.allclose(ours["point_b"], p2, atol=1e-4)
            assert abs(np.linalg.norm(ours["point_b"] - ours["point_a"]) - d) < 1e-6
        elif d > -r + 1e-6:
            counts["shallow"] += 1
            worst = max(worst, abs(ours["distance"] - d))
        elif ours["distance"] <= -r:
            counts["deep"] += 1
            assert ours["distance"] <= d + 1e-9
    assert worst < 1e-6
    assert min(counts.values()) > 20, counts


def test_obstacle_input_is_checked():
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    F = np.array([[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]])
    a0, a1 = np.zeros(3) + 2, np.array([2.0, 2.0, 3.0])
    assert safe_teleop_core.capsule_convex_distance(a0, a1, 0.1, V, F)["distance"] > 0
    with pytest.raises(ValueError, match="out of range"):
        safe_teleop_core.capsule_convex_distance(a0, a1, 0.1, V, F + 10)
    bad = V.copy()
    bad[0, 0] = np.nan
    with pytest.raises(ValueError, match="finite"):
        safe_teleop_core.capsule_convex_distance(a0, a1, 0.1, bad, F)
    with pytest.raises(ValueError, match="at least 4"):
        safe_teleop_core.capsule_convex_distance(a0, a1, 0.1, V[:3], F[:1])
    with pytest.raises(ValueError, match="N x 3"):
        safe_teleop_core.capsule_convex_distance(a0, a1, 0.1, V[:, :2], F)
