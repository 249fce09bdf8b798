"""The controller's own segment-polytope GJK against libccd's (FCL), which it replaced.

``capsule_convex_distance(..., libccd=True)`` runs the same distance with libccd's GJK in the
separated case. Both are exact to rounding, so distances agree to 1e-10 m and, where the
witness points are unique (no segment parallel to the nearest face or edge), so do the points.
Cases: random hulls (the bench's obstacles), rotated boxes (faces parallel to each other and
to segments), thin plates, near-touching capsules and 400-point hulls (whose support walks
the edges).
"""

import numpy as np
import pytest
from scipy.spatial import ConvexHull

import safe_teleop_core


def _hull(points):
    hull = ConvexHull(points)
    used = np.unique(hull.simplices)
    remap = {old: new for new, old in enumerate(used)}
    tris = np.array([[remap[i] for i in tri] for tri in hull.simplices])
    return points[used], tris


def _rotation(rng):
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    return q * np.sign(np.linalg.det(q))


def _box(rng, thin=False):
    half = rng.uniform(0.02, 0.3, 3)
    if thin:
        half[rng.integers(3)] = rng.uniform(0.002, 0.01)
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    pts = corners * half
    if rng.uniform() < 0.5:  # half of them axis-aligned, like the scenes' boxes
        pts = pts @ _rotation(rng).T
    return _hull(pts + rng.uniform(-0.2, 0.2, 3))


def _random_hull(rng, n=20):
    pts = rng.normal(size=(n, 3)) * rng.uniform(0.04, 0.3, size=3) + rng.uniform(-0.2, 0.2, 3)
    return _hull(pts)


def _compare(V, F, a0, a1, r, stats):
    ours = safe_teleop_core.capsule_convex_distance(a0, a1, r, V, F)
    ref = safe_teleop_core.capsule_convex_distance(a0, a1, r, V, F, libccd=True)
    err = abs(ours["distance"] - ref["distance"])
    stats["worst"] = max(stats["worst"], err)
    assert err <= 1e-10, (ours, ref)
    stats["n"] += 1
    # the witness points: unique unless the segment is parallel to the nearest feature; the
    # distance at the other's points is the same then (both are nearest points)
    pa_err = np.abs(ours["point_a"] - ref["point_a"]).max()
    pb_err = np.abs(ours["point_b"] - ref["point_b"]).max()
    if max(pa_err, pb_err) > 1e-8:
        stats["other_points"] += 1
        gap_ours = np.linalg.norm(ours["point_b"] - ours["point_a"])
        gap_ref = np.linalg.norm(ref["point_b"] - ref["point_a"])
        assert abs(gap_ours - gap_ref) <= 1e-10
    else:
        stats["worst_point"] = max(stats["worst_point"], pa_err, pb_err)


@pytest.mark.parametrize("kind", ["hull", "box", "plate", "big_hull"])
def test_own_gjk_matches_libccd(kind):
    rng = np.random.default_rng({"hull": 11, "box": 12, "plate": 13, "big_hull": 14}[kind])
    stats = {"worst": 0.0, "worst_point": 0.0, "n": 0, "other_points": 0}
    for _ in range(1500):
        if kind == "hull":
            V, F = _random_hull(rng)
        elif kind == "big_hull":
            V, F = _random_hull(rng, 400)
        else:
            V, F = _box(rng, thin=kind == "plate")
        a0, a1 = rng.uniform(-0.7, 0.7, 3), rng.uniform(-0.7, 0.7, 3)
        if rng.uniform() < 0.3:  # short segments, near-spheres
            a1 = a0 + rng.normal(size=3) * 0.02
        if rng.uniform() < 0.3 and kind in ("box", "plate"):  # parallel to a box axis
            a1 = a0.copy()
            a1[rng.integers(3)] += rng.uniform(-0.5, 0.5)
        r = rng.uniform(0.02, 0.12)
        _compare(V, F, a0, a1, r, stats)
    assert stats["n"] == 1500
    assert stats["worst"] <= 1e-10
    assert stats["worst_point"] <= 1e-8


def test_near_touching_and_far_agree():
    """Segments from 1e-6 m to 1 m off a hull's face, along its outward normal."""
    rng = np.random.default_rng(15)
    stats = {"worst": 0.0, "worst_point": 0.0, "n": 0, "other_points": 0}
    for _ in range(400):
        V, F = _random_hull(rng)
        tri = V[F[rng.integers(len(F))]]
        n = np.cross(tri[1] - tri[0], tri[2] - tri[0])
        n /= np.linalg.norm(n)
        if np.dot(n, tri[0] - V.mean(axis=0)) < 0:
            n = -n
        centre = tri.mean(axis=0) + n * 10 ** rng.uniform(-6, 0)
        direction = np.cross(n, rng.normal(size=3))
        direction /= np.linalg.norm(direction)
        half = rng.uniform(0.0, 0.2)
        _compare(V, F, centre - half * direction, centre + half * direction, 0.05, stats)
    assert stats["n"] == 400
