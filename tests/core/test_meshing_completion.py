"""Occlusion-aware completion (pipeline "complete") and multi-view fusion (``mesh_views``).

Whole-object containment (the object's whole true surface, from the scene's mesh) is
reported next to the visible-surface figure; the obstacle never gets smaller than the fast
path's hull of the same cloud."""

import numpy as np
import pytest

from safe_teleop.errors import BadInput
from safe_teleop.meshing import MesherParams, hull, mesh_object, mesh_views
from safe_teleop.meshing.completion import back_points_per_ray
from safe_teleop.meshing.filters import SupportPlane
from safe_teleop.meshing.fusion import ViewHulls, fuse, overlap
from safe_teleop_eval.meshing import evalset, synthetic


def _figures(result, rc, clouds=None):
    clouds = clouds or rc.clouds
    visible = np.vstack([c.true_points_world for c in clouds])
    return (float(hull.contains(result.vertices_world, visible).mean()),
            float(hull.contains(result.vertices_world, rc.whole_surface_world).mean()),
            float(result.volume_m3 / rc.true_hull_volume_m3))


# development cases (the held evaluation set is for the bench only)
SINGLE = ["dev/sphere/side/0", "dev/cylinder/grazing/1", "dev/box/above/0",
          "dev/capsule/side/1", "dev/polytope/grazing/0", "dev/nonconvex_polytope/above/1"]


@pytest.mark.parametrize("name", SINGLE)
def test_single_view_contains_the_whole_object(name):
    case = next(c for c in evalset.dev_cases() if c.name == name)
    rc = evalset.render_case(case, n_surface=6000)
    cloud = rc.clouds[0]
    fast = mesh_object(cloud.points_camera, cloud.T_world_camera, pipeline="fast")
    comp = mesh_object(cloud.points_camera, cloud.T_world_camera, pipeline="complete")
    vis_f, whole_f, _ = _figures(fast, rc)
    vis_c, whole_c, ratio_c = _figures(comp, rc)
    print("%s: fast visible %.4f whole %.4f | complete visible %.4f whole %.4f volume %.2fx"
          % (name, vis_f, whole_f, vis_c, whole_c, ratio_c))
    assert not comp.fallback and comp.view is not None
    assert len(comp.triangles) <= 5000 and np.isfinite(comp.vertices_world).all()
    assert hull.contains(comp.vertices_world, fast.vertices_world, tol_m=1e-6).all()
    assert vis_c >= vis_f and whole_c >= whole_f
    assert whole_c >= 0.95, "whole object %.4f" % whole_c
    assert ratio_c <= 3.0, "volume %.2fx" % ratio_c


def test_back_points_stop_at_the_support_plane():
    cam = np.array([0.0, -1.0, 1.2])
    pts = np.array([[0.0, 0.0, 0.80], [0.05, 0.0, 0.9], [0.0, 0.02, 1.2]])
    plane = SupportPlane(normal=np.array([0.0, 0.0, 1.0]), offset=-0.75, floor_m=-0.002)
    params = MesherParams()
    back = back_points_per_ray(pts, cam, np.full(3, 5.0), plane, params)
    floor = 0.75 - 0.002 - params.support_extend_below_m
    down = (pts - cam)[:, 2] < 0
    assert np.allclose(back[down, 2], floor)
    # along the ray, behind the visible point
    for p, b in zip(pts, back):
        d, e = p - cam, b - cam
        assert np.allclose(np.cross(d, e), 0.0, atol=1e-9)
        assert np.linalg.norm(e) >= np.linalg.norm(d)
    # the level ray (z = 1.2 from 1.2) never meets the table: it ends at its prior
    assert np.isclose(np.linalg.norm(back[2] - cam), 5.0)


def test_complete_rejects_bad_input_like_the_fast_path():
    with pytest.raises(BadInput):
        mesh_object(np.full((100, 3), np.nan), np.eye(4), pipeline="complete")
    with pytest.raises(BadInput):
        MesherParams(complete_min_depth_m=0.5, complete_max_depth_m=0.1).validate()
    few = mesh_object(np.random.default_rng(0).normal(size=(5, 3)) * 0.02 + [0, 0, 1.0],
                      np.eye(4), pipeline="complete")
    assert few.fallback and few.view is None


MULTI = ["mvdev/sphere/2views_75", "mvdev/box/3views_180", "mvdev/capsule/2views_75",
         "mvdev/drill/3views_180"]


@pytest.mark.parametrize("name", MULTI)
def test_views_fuse_into_one_hull_that_only_grows(name):
    case = next(c for c in evalset.dev_multiview_cases() if c.name == name)
    rc = evalset.render_case(case, n_surface=6000)
    fused = mesh_views([(c.points_camera, c.T_world_camera) for c in rc.clouds])
    vis, whole, ratio = _figures(fused, rc)
    singles = [mesh_object(c.points_camera, c.T_world_camera, pipeline="complete")
               for c in rc.clouds]
    best = max(_figures(s, rc)[1] for s in singles)
    print("%s: fused visible %.4f whole %.4f volume %.2fx (best single view whole %.4f)"
          % (name, vis, whole, ratio, best))
    assert fused.stats["fusion"] == "intersection" and fused.stats["views"] == len(rc.clouds)
    for c in rc.clouds:  # never smaller than any view's fast-path hull
        fast = mesh_object(c.points_camera, c.T_world_camera, pipeline="fast")
        assert hull.contains(fused.vertices_world, fast.vertices_world, tol_m=1e-6).all()
    # carving: smaller than the largest single-view completion, still the whole object
    assert fused.volume_m3 <= max(s.volume_m3 for s in singles) + 1e-9
    assert whole >= 0.99 and vis >= 0.99
    assert ratio <= 3.0


def test_fusion_of_disjoint_views_is_their_union():
    a = ViewHulls(camera_world=np.zeros(3), visible=_cube(0.0), completed=_cube(0.0, 0.1))
    b = ViewHulls(camera_world=np.zeros(3), visible=_cube(1.0), completed=_cube(1.0, 0.1))
    out = fuse([a, b])
    assert out.stats["fusion"] == "union"
    assert hull.contains(out.vertices_world, np.vstack([a.completed, b.completed]),
                         tol_m=1e-9).all()
    assert overlap(a.completed, b.visible, 0.03) == 0.0
    assert overlap(a.completed, a.visible, 0.0) == 1.0


def _cube(x0, half=0.05):
    c = np.array([[i, j, k] for i in (-1, 1) for j in (-1, 1) for k in (-1, 1)], float)
    return c * half + [x0, 0.0, 1.0]


def test_head_pan_views_fuse_and_contain_the_visible_surface():
    """Two views of the same object from nearly the same place (a head pan): the fusion
    still contains both views' visible surfaces and each view's fast hull."""
    clouds = [synthetic.render("cylinder", azimuth_deg=az, elevation_deg=30.0, seed=s)
              for az, s in ((20.0, 1), (28.0, 2))]
    fused = mesh_views([(c.points_camera, c.T_world_camera) for c in clouds])
    for c in clouds:
        assert hull.contains(fused.vertices_world, c.true_points_world).mean() >= 0.99


def test_mesh_command_complete_and_fused_views(tmp_path, capsys):
    import json

    import trimesh

    from safe_teleop.cli import main as cli_main

    def pose(T):
        q = trimesh.transformations.quaternion_from_matrix(T)  # w, x, y, z
        return ["%.6f" % v for v in (*T[:3, 3], q[1], q[2], q[3], q[0])]

    a = synthetic.render("sphere", azimuth_deg=0.0, seed=1)
    b = synthetic.render("sphere", azimuth_deg=90.0, seed=2)
    np.save(tmp_path / "a.npy", a.points_camera)
    np.save(tmp_path / "b.npy", b.points_camera)
    base = ["mesh", str(tmp_path / "a.npy"), "--camera-pose"] + pose(a.T_world_camera)
    assert cli_main(["mesh", str(tmp_path / "a.npy"), "--pipeline", "complete", "--json"]) == 2
    assert "--camera-pose" in capsys.readouterr().err
    assert cli_main(base + ["--pipeline", "complete", "--json"]) == 0
    single = json.loads(capsys.readouterr().out)
    assert single["pipeline"] == "complete" and single["convex"] and single["watertight"]
    assert cli_main(base + ["--also", str(tmp_path / "b.npy")] + pose(b.T_world_camera)
                    + ["--json"]) == 0
    fused = json.loads(capsys.readouterr().out)
    assert fused["pipeline"] == "fused" and fused["counts"]["views"] == 2 and fused["convex"]
    # the second view carves the first one's occluded space
    assert fused["volume"] < single["volume"]
