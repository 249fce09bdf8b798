"""The whole-object evaluation set (issue 16): fixed case lists, sound truth.

The truths come from the scene (the object's mesh), not from any mesher: the whole-surface
samples lie on the object's surface and cover all of it, the visible samples are a part of it.
"""

import numpy as np
import pytest

from safe_teleop.meshing import hull
from safe_teleop_eval.meshing import evalset


def test_case_lists_are_fixed_and_apart():
    ev, dev = evalset.eval_cases(), evalset.dev_cases()
    mv, mvdev = evalset.multiview_cases(), evalset.dev_multiview_cases()
    assert (len(ev), len(dev), len(mv), len(mvdev)) == (56, 42, 21, 14)
    names = [c.name for c in ev + dev + mv + mvdev]
    assert len(set(names)) == len(names)
    assert {c.shape for c in ev} == set(evalset.EVAL_SHAPES)
    assert {c.angle for c in ev} == set(evalset.ELEVATIONS)
    # the development set shares no view with the evaluation set
    ev_views = {(c.shape, v) for c in ev + mv for v in c.views}
    assert not ev_views & {(c.shape, v) for c in dev + mvdev for v in c.views}
    assert all(len(c.views) >= 2 for c in mv + mvdev)


def _world_parts(case):
    import math

    import trimesh

    rot = trimesh.transformations.rotation_matrix(math.radians(case.yaw_deg), (0, 0, 1))
    out = []
    for p in evalset.shape_parts(case.shape, case.variant, case.scale):
        p.apply_transform(rot)
        p.apply_translation((0.0, 0.0, evalset.synthetic.TABLE_TOP_Z))
        out.append(p.convex_hull)
    return out


def _part_distances(parts, points):
    """(N, parts): the largest facet-plane signed distance of each point to each convex
    part (0 on its boundary, < 0 inside; m)."""
    cols = []
    for p in parts:
        n = p.face_normals
        d = np.einsum("ij,ij->i", n, p.triangles[:, 0])
        cols.append((points @ n.T - d).max(axis=1))
    return np.stack(cols, axis=1)


@pytest.mark.parametrize("shape", evalset.EVAL_SHAPES)
def test_whole_surface_truth_is_on_the_object(shape):
    case = next(c for c in evalset.eval_cases() if c.shape == shape and c.angle == "side")
    rc = evalset.render_case(case, n_surface=4000)
    mesh = rc.object_mesh_world
    surf = rc.whole_surface_world
    assert len(surf) > 3000 and np.isfinite(surf).all()
    parts = _world_parts(case)
    # every sample lies on the boundary of one convex part (within 0.1 mm) ...
    assert (np.abs(_part_distances(parts, surf)).min(axis=1) < 1e-4).all()
    # ... and not inside any part
    assert (_part_distances(parts, surf).min(axis=1) > -1e-4).all()
    # and the samples cover the object: its convex hull is (nearly) theirs
    V = np.asarray(mesh.convex_hull.vertices)
    assert hull.contains(V, surf, tol_m=1e-6).all()
    cloud = rc.clouds[0]
    assert len(cloud.points_camera) > 500
    # the visible surface is on the object too, and is not the whole of it
    dvis = _part_distances(parts, cloud.true_points_world)
    assert np.percentile(np.abs(dvis).min(axis=1), 99) < 1e-3
    vis_hull = cloud.true_points_world
    assert hull.contains(vis_hull, surf).mean() < 0.97  # one side hides part of the object


def test_bench_mesh_case_set_reports_whole_and_visible(capsys):
    import json

    from safe_teleop.cli import main as cli_main

    assert cli_main(["bench", "mesh", "--set", "eval", "--cases", "box/above/0", "--points",
                     "3000", "--repeats", "1", "--paper-repeats", "0", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    row = out["cases"]["eval/box/above/0"]
    fast = row["fast"]
    assert 0.0 <= fast["whole_containment"] <= 1.0 and 0.0 <= fast["visible_containment"] <= 1.0
    assert fast["volume_ratio"] > 0.0 and "paper" not in row
    assert out["goal"]["fast"]["cases"] == 1
    assert out["summary"]["fast"]["box"]["cases"] == 1
    # the time goal read twice: on the wall p50 (the original field) and on the CPU p50
    g = out["goal"]["complete"]
    assert g["max_p50_ms"] == row["complete"]["p50_ms"]
    assert g["max_cpu_p50_ms"] == row["complete"]["cpu_p50_ms"]
    assert g["time_met_40ms_per_100k"] == (row["complete"]["p50_ms"] <= 40.0)
    assert g["time_met_40ms_per_100k_cpu"] == (row["complete"]["cpu_p50_ms"] <= 40.0)
    assert row["complete"]["cpu_p99_ms"] >= row["complete"]["cpu_p50_ms"] > 0.0
