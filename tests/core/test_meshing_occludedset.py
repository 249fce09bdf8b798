"""The occluded evaluation set (issue 16, session 5): fixed case lists, real occluders.

The truths come from the scene (the object's mesh and the occluder the camera sees), never
from a mesher: every view has an occluder that hides part of the object, the organized scene
cloud holds it, and a view rendered without occluders is the one ``evalset`` renders.
"""

import numpy as np
import pytest

from safe_teleop.meshing import hull
from safe_teleop_eval.meshing import evalset, occludedset, synthetic


def test_case_lists_are_fixed_and_apart():
    occ, dev = occludedset.occluded_cases(), occludedset.dev_occluded_cases()
    assert (len(occ), len(dev)) == (56, 21)
    names = [c.name for c in occ + dev]
    assert len(set(names)) == len(names)
    assert {c.shape for c in occ} == set(evalset.EVAL_SHAPES)
    assert {c.angle for c in occ} == set(evalset.ELEVATIONS)
    assert {c.occluder for c in occ} == set(occludedset.OCCLUDERS)
    # a board above the object only where the camera is above it
    assert all(c.angle in ("above", "oblique") for c in occ if c.occluder == "board_top")
    # no view shared with the development set, nor with the unoccluded sets
    views = {(c.shape, v) for c in occ for v in c.case.views}
    others = evalset.dev_cases() + evalset.eval_cases()
    assert not views & {(c.shape, v) for c in dev for v in c.case.views}
    assert not views & {(c.shape, v) for c in others for v in c.views}
    assert all(0.0 < c.frac < 1.0 and c.side in (-1, 1) for c in occ + dev)


def test_scene_flag_changes_no_draw():
    a = synthetic.render("cylinder", n_points=3000, seed=3)
    b = synthetic.render("cylinder", n_points=3000, seed=3, scene=True)
    assert a.scene_camera is None and b.scene_camera.ndim == 3
    np.testing.assert_array_equal(a.points_camera, b.points_camera)
    # every object point is a pixel of the scene (same depth, camera frame)
    scene = b.scene_camera.reshape(-1, 3)
    scene = scene[np.isfinite(scene).all(axis=1)]
    from scipy.spatial import cKDTree

    assert cKDTree(scene).query(b.points_camera)[0].max() < 1e-9


@pytest.mark.parametrize("index", [0, 3, 7, 12])
def test_occluder_hides_part_of_the_object(index):
    from scipy.spatial import cKDTree

    oc = occludedset.occluded_cases()[index]
    rc = occludedset.render_occluded(oc, n_points=4000)
    bare = synthetic.render(mesh=evalset.shape_mesh(oc.shape, oc.case.variant, oc.case.scale),
                            n_points=None, distance_m=oc.case.views[0].distance_m,
                            azimuth_deg=oc.case.views[0].azimuth_deg,
                            elevation_deg=oc.case.views[0].elevation_deg,
                            yaw_deg=oc.case.yaw_deg, seed=oc.case.views[0].seed)
    whole = rc.whole_surface_world

    def seen(cloud):
        return float((cKDTree(cloud.true_points_world).query(whole)[0] < 0.004).mean())

    cloud = rc.clouds[0]
    assert seen(cloud) < seen(bare) - 0.05  # the occluder hides a part of what was seen
    # the scene cloud sees the occluder (its pixels lie on the occluder's box)
    T = cloud.T_world_camera
    scene = cloud.scene_camera.reshape(-1, 3)
    scene = scene[np.isfinite(scene).all(axis=1)] @ T[:3, :3].T + T[:3, 3]
    (box,) = occludedset.occluder_meshes(oc.occluder, oc.frac, oc.side,
                                         cloud.object_mesh_world, T[:3, 3])
    assert hull.contains(np.asarray(box.vertices), scene, tol_m=0.012).sum() > 50
    # the whole-surface truth lies on the object
    assert len(whole) > 10000


def test_bench_mesh_occluded_set(capsys):
    import json

    from safe_teleop.cli import main as cli_main

    assert cli_main(["bench", "mesh", "--set", "occdev", "--cases", "box/above", "--points",
                     "3000", "--repeats", "1", "--paper-repeats", "0", "--pipelines",
                     "fast,complete", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    row = out["cases"]["occdev/box/above/0"]
    assert row["occluder"].startswith("board_top")
    assert 0.0 <= row["complete"]["whole_containment"] <= 1.0
    assert out["goal"]["complete"]["cases"] == 1
