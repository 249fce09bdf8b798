"""Single-view partial clouds of known shapes (virtual depth camera with 2-5 mm noise, flying
pixels and a leaked band of table): the obstacle contains >= 99 % of the true visible surface,
its volume is below 3x the true object's convex hull, at most 5000 triangles."""

import numpy as np
import pytest

from safe_teleop.meshing import MesherParams, hull, mesh_object
from safe_teleop_eval.meshing import synthetic

VIEWS = [  # (noise_m, azimuth_deg, elevation_deg, yaw_deg, seed)
    (0.002, 25.0, 35.0, 20.0, 1),
    (0.005, -40.0, 55.0, 65.0, 2),
]


def _cloud(kind, view):
    noise, az, el, yaw, seed = view
    return synthetic.render(kind, noise_m=noise, azimuth_deg=az, elevation_deg=el,
                            yaw_deg=yaw, seed=seed)


def _check(cloud, result, min_containment=0.99, max_volume_ratio=3.0):
    V, T = result.vertices_world, result.triangles
    assert np.isfinite(V).all()
    assert len(T) <= 5000
    assert T.min() >= 0 and T.max() < len(V)
    inside = hull.contains(V, cloud.true_points_world).mean()
    whole = hull.contains(V, cloud.whole_surface_world()).mean()
    # issue 16: the whole object next to the visible surface (the fast path holds only the
    # visible side; the pipeline "complete" is held to the whole object in
    # test_meshing_completion.py)
    print("%s: visible %.4f, whole object %.4f" % (result.stats.get("pipeline"), inside,
                                                   whole))
    ratio = result.volume_m3 / cloud.true_hull_volume_m3
    assert inside >= min_containment, "contains %.4f of the visible surface" % inside
    assert ratio < max_volume_ratio, "volume %.2f x the true hull" % ratio
    return inside, ratio


@pytest.mark.parametrize("kind", synthetic.shapes())
@pytest.mark.parametrize("view", VIEWS, ids=["near-2mm", "steep-5mm"])
def test_fast_pipeline_is_conservative_and_tight(kind, view):
    cloud = _cloud(kind, view)
    assert cloud.n_leak > 0  # the leaked table band really is there
    if kind != "flat_box":  # a 2.5 cm book has no depth edge big enough for flying pixels
        assert cloud.n_flying > 0
    result = mesh_object(cloud.points_camera, cloud.T_world_camera, pipeline="fast")
    assert not result.fallback
    _check(cloud, result)


@pytest.mark.parametrize("kind", synthetic.shapes())
def test_paper_pipeline_with_points_is_conservative(kind):
    cloud = _cloud(kind, VIEWS[0])
    params = MesherParams(paper_hull_with_points=True)
    result = mesh_object(cloud.points_camera, cloud.T_world_camera, params, pipeline="paper")
    _check(cloud, result)


@pytest.mark.parametrize("kind", ["box", "cylinder", "small_box", "mug"])
def test_fast_is_at_least_as_conservative_as_the_paper(kind):
    """The paper's own pipeline (Poisson, density pruning, decimation, hull, scale 1.05)
    leaves part of a single view outside: the fast path must never contain less."""
    cloud = _cloud(kind, VIEWS[0])
    fast = mesh_object(cloud.points_camera, cloud.T_world_camera, pipeline="fast")
    paper = mesh_object(cloud.points_camera, cloud.T_world_camera, pipeline="paper")
    assert len(paper.triangles) <= 5000 and np.isfinite(paper.vertices_world).all()
    c_fast = hull.contains(fast.vertices_world, cloud.true_points_world).mean()
    c_paper = hull.contains(paper.vertices_world, cloud.true_points_world).mean()
    assert c_fast >= c_paper
    assert paper.stats["stages"].keys() >= {"dbscan", "filters", "hull"}


def test_small_object_survives_paper_dbscan():
    """minPts = 50 on 2 cm voxels loses a 5 cm cube: the paper pipeline keeps it anyway."""
    cloud = _cloud("small_box", VIEWS[0])
    result = mesh_object(cloud.points_camera, cloud.T_world_camera, pipeline="paper")
    assert result.fallback and "DBSCAN" in result.stats["fallback_reason"]
    _check(cloud, result)


def test_leakage_filters_matter():
    """Without the filters the flying pixels and the table band blow the hull up."""
    cloud = _cloud("cylinder", VIEWS[1])
    raw = mesh_object(cloud.points_camera, cloud.T_world_camera,
                      MesherParams(filters_enabled=False))
    filtered = mesh_object(cloud.points_camera, cloud.T_world_camera)
    assert filtered.volume_m3 < 0.7 * raw.volume_m3
    assert filtered.stats["extended_to_support"]


def test_triangle_budget_is_kept_and_still_contains():
    cloud = _cloud("sphere", VIEWS[0])
    result = mesh_object(cloud.points_camera, cloud.T_world_camera,
                         MesherParams(max_triangles=60, scale=1.0))
    assert len(result.triangles) <= 60
    kept = mesh_object(cloud.points_camera, cloud.T_world_camera, MesherParams(scale=1.0))
    # the budgeted polytope contains the unbudgeted hull
    assert hull.contains(result.vertices_world, kept.vertices_world, tol_m=1e-7).all()


def test_same_cloud_same_mesh():
    cloud = _cloud("lshape", VIEWS[0])
    a = mesh_object(cloud.points_camera, cloud.T_world_camera)
    b = mesh_object(cloud.points_camera, cloud.T_world_camera)
    np.testing.assert_array_equal(a.vertices_world, b.vertices_world)


@pytest.mark.slow
@pytest.mark.parametrize("n_points", [100_000, 300_000])
def test_big_clouds_both_pipelines(n_points):
    cloud = synthetic.render("box", n_points=n_points, noise_m=0.003, seed=n_points)
    for pipeline in ("fast", "paper"):
        params = MesherParams(paper_hull_with_points=True)
        result = mesh_object(cloud.points_camera, cloud.T_world_camera, params,
                             pipeline=pipeline)
        _check(cloud, result)


def test_random_views_sweep():
    """Wider than the issue's setting: 20 random views per shape at 0.6-1.6 m, 1-5 px of
    mask leakage, 30-100 % flying pixels at depth edges. At least 97 % of the clouds meet
    the containment / volume / triangle criteria, and none loses more than 10 % of its
    visible surface."""
    results = []
    for kind in synthetic.shapes():
        for s in range(20):
            rng = np.random.default_rng(100 + s)
            cloud = synthetic.render(
                kind, noise_m=rng.uniform(0.002, 0.005), seed=100 + s,
                azimuth_deg=rng.uniform(-80, 80), elevation_deg=rng.uniform(15, 70),
                yaw_deg=rng.uniform(0, 90), distance_m=rng.uniform(0.6, 1.6),
                leak_px=int(rng.integers(1, 6)), flying_prob=rng.uniform(0.3, 1.0))
            r = mesh_object(cloud.points_camera, cloud.T_world_camera)
            inside = hull.contains(r.vertices_world, cloud.true_points_world).mean()
            ratio = r.volume_m3 / cloud.true_hull_volume_m3
            results.append((inside, ratio, len(r.triangles)))
    inside, ratio, tris = (np.array(v) for v in zip(*results))
    ok = (inside >= 0.99) & (ratio < 3.0) & (tris <= 5000)
    assert ok.mean() >= 0.97, "%d of %d clouds fail" % ((~ok).sum(), len(ok))
    assert inside.min() >= 0.9
