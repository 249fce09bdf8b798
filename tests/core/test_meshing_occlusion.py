"""Occluder-aware completion (issue 16, session 5): the part hidden behind something nearer.

Expected values come from the scene: the object's whole surface (the truth of the rendered
case), the occluder the renderer placed, and the rule that the obstacle never shrinks.
Development cases only (``occludedset.dev_occluded_cases``); the held set is measured by
``bench mesh --set occluded``.
"""

import numpy as np
import pytest

from safe_teleop.errors import BadInput
from safe_teleop.meshing import MesherParams, hull, mesh_object
from safe_teleop.meshing.occlusion import scene_points
from safe_teleop_eval.meshing import occludedset, synthetic

POINTS = 20000


def _case(name):
    (oc,) = [c for c in occludedset.dev_occluded_cases() if c.name == name]
    return occludedset.render_occluded(oc, n_points=POINTS)


@pytest.mark.parametrize("name", ["occdev/box/above/0", "occdev/cylinder/side/0",
                                  "occdev/capsule/side/0"])
def test_hidden_part_behind_an_occluder_is_in_the_hull(name):
    rc = _case(name)
    cloud = rc.clouds[0]
    without = mesh_object(cloud.points_camera, cloud.T_world_camera, pipeline="complete")
    with_scene = mesh_object(cloud.points_camera, cloud.T_world_camera, pipeline="complete",
                             scene_camera=cloud.scene_camera)
    whole = rc.whole_surface_world
    c_without = hull.contains(without.vertices_world, whole).mean()
    c_with = hull.contains(with_scene.vertices_world, whole).mean()
    assert with_scene.stats["counts"]["occlusion_points"] > 0
    assert c_with >= 0.95 and c_with > c_without
    # never smaller: the obstacle without the scene lies inside the one with it
    assert hull.contains(with_scene.vertices_world, without.vertices_world, tol_m=1e-6).all()
    # bounded: the far bound lies occlusion_depth_m behind the median visible range, and the
    # hull stays above the table; its volume grows by less than the size prior's frustum
    cam = cloud.T_world_camera[:3, 3]
    r_vis = np.median(np.linalg.norm(cloud.true_points_world - cam, axis=1))
    p = MesherParams()
    far = with_scene.stats["completion"]["occlusion_far_m"]
    assert abs(far - (r_vis + p.occlusion_depth_m)) < 0.03
    assert with_scene.vertices_world[:, 2].min() >= synthetic.TABLE_TOP_Z - 0.02
    extent = np.ptp(without.vertices_world, axis=0).max() + 2 * p.occlusion_extend_m
    assert with_scene.volume_m3 - without.volume_m3 < extent ** 2 * (p.occlusion_depth_m
                                                                      + p.occlusion_near_m)


def test_no_occluder_no_change():
    # an object alone on the table: the table in front of it and the wall behind are no
    # occluders, so the scene adds nothing
    cloud = synthetic.render("box", n_points=POINTS, elevation_deg=12.0, seed=5, scene=True)
    a = mesh_object(cloud.points_camera, cloud.T_world_camera, pipeline="complete")
    b = mesh_object(cloud.points_camera, cloud.T_world_camera, pipeline="complete",
                    scene_camera=cloud.scene_camera)
    assert b.stats["counts"]["occlusion_points"] == 0
    np.testing.assert_allclose(a.volume_m3, b.volume_m3, rtol=1e-12)


def test_scene_flat_or_organized_and_bad_scene():
    rc = _case("occdev/box/above/0")
    cloud = rc.clouds[0]
    flat = cloud.scene_camera.reshape(-1, 3)
    a = mesh_object(cloud.points_camera, cloud.T_world_camera, pipeline="complete",
                    scene_camera=cloud.scene_camera)
    b = mesh_object(cloud.points_camera, cloud.T_world_camera, pipeline="complete",
                    scene_camera=flat)
    assert a.stats["counts"]["occlusion_points"] > 0 and b.stats["counts"]["occlusion_points"] > 0
    with pytest.raises(BadInput):
        mesh_object(cloud.points_camera, cloud.T_world_camera, pipeline="complete",
                    scene_camera=np.zeros((10, 2)))
    # a scene of NaN only: no evidence, nothing added, no error
    nan = np.full((40, 30, 3), np.nan)
    c = mesh_object(cloud.points_camera, cloud.T_world_camera, pipeline="complete",
                    scene_camera=nan)
    assert c.stats["counts"]["occlusion_points"] == 0
    # the fast path ignores the scene
    f1 = mesh_object(cloud.points_camera, cloud.T_world_camera, pipeline="fast")
    f2 = mesh_object(cloud.points_camera, cloud.T_world_camera, pipeline="fast",
                     scene_camera=cloud.scene_camera)
    np.testing.assert_array_equal(f1.vertices_world, f2.vertices_world)


def test_scene_points_thins_and_drops_invalid():
    s = np.random.default_rng(0).normal(size=(600, 500, 3))
    s[..., 2] = np.abs(s[..., 2]) + 0.5
    s[0, 0] = np.nan
    out = scene_points(s, 50000)
    assert len(out) <= 50000 and np.isfinite(out).all() and (out[:, 2] > 0).all()
    assert scene_points(None, 100) is None
