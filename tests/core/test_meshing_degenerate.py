"""Degenerate input: a clear BadInput or a safe inflated box, never a crash, never a NaN."""

import numpy as np
import pytest

from safe_teleop.errors import BadInput
from safe_teleop.meshing import MesherParams, hull, mesh_object
from safe_teleop.meshing.result import mesh_volume
from safe_teleop_eval.meshing import synthetic

PIPELINES = ("fast", "paper", "complete")
EYE = np.eye(4)


def _assert_safe(result, points):
    V = result.vertices_world
    assert np.isfinite(V).all()
    assert len(result.triangles) >= 4
    assert mesh_volume(V, result.triangles) > 0
    finite = points[np.isfinite(points).all(axis=1)]
    assert hull.contains(V, finite, tol_m=1e-9).all()


@pytest.mark.parametrize("pipeline", PIPELINES)
def test_empty_cloud_is_bad_input(pipeline):
    with pytest.raises(BadInput, match="empty"):
        mesh_object(np.zeros((0, 3)), EYE, pipeline=pipeline)


@pytest.mark.parametrize("pipeline", PIPELINES)
@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_all_non_finite_is_bad_input(pipeline, bad):
    with pytest.raises(BadInput, match="NaN or inf"):
        mesh_object(np.full((1000, 3), bad), EYE, pipeline=pipeline)


@pytest.mark.parametrize("pipeline", PIPELINES)
def test_some_non_finite_rows_are_dropped(pipeline):
    cloud = synthetic.render("cylinder", seed=4)
    points = cloud.points_camera.copy()
    points[::7, 1] = np.nan
    points[::11, 2] = np.inf
    result = mesh_object(points, cloud.T_world_camera, pipeline=pipeline)
    assert np.isfinite(result.vertices_world).all()
    assert result.stats["counts"]["non_finite_dropped"] > 0
    assert not result.fallback


@pytest.mark.parametrize("pipeline", PIPELINES)
@pytest.mark.parametrize("n", [1, 2, 3, 9])
def test_fewer_than_min_points_gives_the_inflated_box(pipeline, n):
    points = np.random.default_rng(n).normal(0.0, 0.01, (n, 3)) + [0.5, 0.0, 1.0]
    result = mesh_object(points, EYE, pipeline=pipeline)
    assert result.fallback and "min_points" in result.stats["fallback_reason"]
    assert len(result.vertices_world) == 8 and len(result.triangles) == 12
    _assert_safe(result, points)
    extent = result.vertices_world.max(axis=0) - result.vertices_world.min(axis=0)
    assert extent.min() >= 0.04 - 1e-9  # fallback_min_extent_m


@pytest.mark.parametrize("pipeline", PIPELINES)
def test_only_a_few_dozen_points_still_give_an_obstacle(pipeline):
    """Fewer points than the paper's minPts (50) on a small object."""
    cloud = synthetic.render("small_box", seed=5)
    rng = np.random.default_rng(5)
    surface = cloud.true_points_world[rng.choice(len(cloud.true_points_world), 40)]
    points = surface + rng.normal(0.0, 0.002, surface.shape)
    result = mesh_object(points, EYE, pipeline=pipeline)
    _assert_safe(result, points)


@pytest.mark.parametrize("pipeline", PIPELINES)
def test_all_noise_is_bad_input(pipeline):
    points = np.random.default_rng(0).uniform(-1.0, 1.0, (5000, 3)) + [0.0, 0.0, 2.0]
    with pytest.raises(BadInput, match="noise"):
        mesh_object(points, EYE, pipeline=pipeline)


@pytest.mark.parametrize("pipeline", PIPELINES)
def test_planar_points_give_a_thin_safe_box(pipeline):
    rng = np.random.default_rng(1)
    xy = rng.uniform(-0.1, 0.1, (4000, 2))
    points = np.c_[xy, np.full(len(xy), 0.8)]  # an exactly flat sheet
    result = mesh_object(points, EYE, pipeline=pipeline)
    assert result.fallback
    _assert_safe(result, points)
    extent = result.vertices_world.max(axis=0) - result.vertices_world.min(axis=0)
    assert extent[2] >= 0.04 - 1e-9


@pytest.mark.parametrize("pipeline", PIPELINES)
def test_collinear_points_give_a_safe_box(pipeline):
    t = np.linspace(0.0, 0.3, 3000)
    points = np.c_[0.5 + t, 0.2 * t, 0.9 + 0.1 * t]
    result = mesh_object(points, EYE, pipeline=pipeline)
    assert result.fallback
    _assert_safe(result, points)


@pytest.mark.parametrize("pipeline", PIPELINES)
def test_identical_points_give_a_safe_box(pipeline):
    points = np.tile([0.3, -0.2, 0.9], (500, 1))
    result = mesh_object(points, EYE, pipeline=pipeline)
    assert result.fallback
    _assert_safe(result, points)


def test_a_million_points_fast():
    cloud = synthetic.render("box", n_points=1_000_000, noise_m=0.003, seed=6)
    assert len(cloud.points_camera) >= 900_000
    result = mesh_object(cloud.points_camera, cloud.T_world_camera, pipeline="fast")
    assert not result.fallback and len(result.triangles) <= 5000
    assert hull.contains(result.vertices_world, cloud.true_points_world).mean() >= 0.99


@pytest.mark.slow
def test_a_million_points_paper():
    cloud = synthetic.render("box", n_points=1_000_000, noise_m=0.003, seed=6)
    result = mesh_object(cloud.points_camera, cloud.T_world_camera, pipeline="paper")
    assert np.isfinite(result.vertices_world).all() and len(result.triangles) <= 5000


def test_too_many_points_is_bad_input():
    with pytest.raises(BadInput, match="max_points"):
        mesh_object(np.zeros((200, 3)), EYE, MesherParams(max_points=100, min_points=10))


@pytest.mark.parametrize("points", [np.zeros((10, 2)), np.zeros(30), np.array([["a", "b", "c"]]),
                                    np.zeros((4, 3, 1))])
def test_wrong_shape_or_type_is_bad_input(points):
    with pytest.raises(BadInput):
        mesh_object(points, EYE)


NOT_RIGID = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [1, 0, 0, 1.0]])


@pytest.mark.parametrize("T", [np.eye(3), np.full((4, 4), np.nan), 2.0 * np.eye(4), NOT_RIGID])
def test_bad_transform_is_bad_input(T):
    with pytest.raises(BadInput, match="T_world_camera"):
        mesh_object(np.random.default_rng(0).normal(size=(100, 3)), T)


def test_cloud_spanning_kilometres_is_bad_input():
    points = np.random.default_rng(0).normal(size=(100, 3))
    points[0] = [500.0, 0.0, 0.0]
    with pytest.raises(BadInput, match="max_extent_m"):
        mesh_object(points, EYE)


def test_unknown_pipeline_is_bad_input():
    with pytest.raises(BadInput, match="pipeline"):
        mesh_object(np.zeros((100, 3)), EYE, pipeline="poisson")


def test_object_as_flat_as_the_band_is_kept_whole():
    """A 6 mm tablet lies in the table band: the band removal must not erase it."""
    import trimesh

    tablet = trimesh.creation.box(extents=(0.15, 0.10, 0.006))
    cloud = synthetic.render(mesh=tablet, noise_m=0.002, seed=8, elevation_deg=50.0)
    result = mesh_object(cloud.points_camera, cloud.T_world_camera)
    assert hull.contains(result.vertices_world, cloud.true_points_world).mean() >= 0.99

