"""The meshing building blocks: hull, fallback box, voxel grid, registry, the ``safe-teleop
mesh`` command and ``bench mesh`` (the message helpers: test_meshing_ros_codec.py)."""

import json
import threading

import numpy as np
import pytest

from safe_teleop.cli import main as cli_main
from safe_teleop.meshing import MeshResult, hull
from safe_teleop.meshing.fallback import oriented_box
from safe_teleop.meshing.registry import Registry
from safe_teleop.meshing.result import mesh_volume
from safe_teleop.meshing.voxels import VoxelGrid
from safe_teleop_eval.meshing import synthetic


def _cube(n=2000, seed=0):
    return np.random.default_rng(seed).uniform(-0.1, 0.1, (n, 3))


def test_hull_is_outward_and_contains_its_points():
    p = _cube()
    V, T = hull.convex_hull(p)
    assert mesh_volume(V, T) > 0  # outward triangles give a positive volume
    assert hull.contains(V, p, tol_m=1e-12).all()
    assert not hull.contains(V, np.array([[0.2, 0.0, 0.0]])).any()


def test_hull_of_coplanar_points_raises():
    with pytest.raises(hull.HullError):
        hull.convex_hull(np.c_[np.random.rand(50, 2), np.zeros(50)])
    with pytest.raises(hull.HullError):
        hull.convex_hull(np.zeros((3, 3)))


def test_vertex_candidates_give_the_same_hull():
    cloud = synthetic.render("cylinder", n_points=30000, seed=1)
    p = cloud.points_camera
    keep = hull.vertex_candidates(p)
    assert keep.mean() < 0.5
    V_all, _ = hull.convex_hull(p)
    V_few, _ = hull.convex_hull(p[keep])
    np.testing.assert_allclose(np.sort(V_all, axis=0), np.sort(V_few, axis=0))


def test_vertex_candidates_refined_on_a_round_object_give_the_same_hull():
    # a sphere's noisy shell leaves most points outside the 26-direction polytope: the
    # second, 64-direction test runs (more than _REFINE_ABOVE points pass the first) and
    # must still keep every hull vertex
    cloud = synthetic.render("sphere", n_points=60000, seed=3)
    p = cloud.points_camera
    keep = hull.vertex_candidates(p)
    saved = hull._REFINE_ABOVE
    try:
        hull._REFINE_ABOVE = 10 ** 9
        coarse = hull.vertex_candidates(p)
    finally:
        hull._REFINE_ABOVE = saved
    assert coarse.sum() > hull._REFINE_ABOVE  # the refinement did run
    assert keep.sum() < 0.6 * coarse.sum()
    assert not (keep & ~coarse).any()
    V_all, _ = hull.convex_hull(p)
    V_few, _ = hull.convex_hull(p[keep])
    np.testing.assert_allclose(np.sort(V_all, axis=0), np.sort(V_few, axis=0))


def test_offset_and_scale_grow_the_hull():
    p = _cube()
    V, T = hull.convex_hull(p)
    V2, T2 = hull.offset_outward(V, 0.01)
    assert mesh_volume(V2, T2) > mesh_volume(V, T)
    assert hull.contains(V2, p).all()
    # facet centres pushed out by just under the margin stay inside, just over do not
    eq = hull.hull_equations(V)
    centres = V[T].mean(axis=1)
    normals = np.cross(V[T[:, 1]] - V[T[:, 0]], V[T[:, 2]] - V[T[:, 0]])
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    assert hull.contains(V2, centres + 0.0099 * normals, tol_m=1e-9).all()
    assert not hull.contains(V2, centres + 0.0175 * normals, tol_m=1e-9).any()  # > sqrt(3) cm
    assert len(eq) > 0
    V3 = hull.scale_about(V, V.mean(axis=0), 1.05)
    assert hull.contains(V3, V).all()


def _same_hull(V_a, T_a, V_b, T_b):
    """Two hulls with the same vertex set (as sets of rows) and the same volume."""
    assert len(V_a) == len(V_b)
    np.testing.assert_array_equal(np.unique(V_a, axis=0), np.unique(V_b, axis=0))
    assert abs(mesh_volume(V_a, T_a) - mesh_volume(V_b, T_b)) <= 1e-12 * mesh_volume(V_a, T_a)


@pytest.mark.parametrize("shape", ["box", "sphere", "cylinder", "lshape", "cube"])
def test_offset_with_the_hull_triangles_is_the_same_hull(shape):
    # offset_outward(V, m, T) hands Qhull only the cube corners that can be vertices of the
    # Minkowski sum: the same hull as from all 8 V moved copies, from fewer points
    if shape == "cube":  # axis-aligned faces: many normal components exactly 0
        p = np.array([[x, y, z] for x in (0.0, 0.1) for y in (0.0, 0.2) for z in (0.0, 0.05)])
    else:
        p = synthetic.render(shape, n_points=20000, seed=5).points_camera
    V, T = hull.convex_hull(p)
    V_all, T_all = hull.offset_outward(V, 0.007)
    V_few, T_few = hull.offset_outward(V, 0.007, T)
    _same_hull(V_all, T_all, V_few, T_few)
    if shape != "cube":  # (the cube's zero normal components rule no corner out: all kept)
        assert hull._minkowski_corners(V, T).sum() < 0.5 * 8 * len(V)


@pytest.mark.parametrize("shape", ["box", "sphere", "cylinder", "lshape"])
def test_extension_with_the_hull_triangles_is_the_same_hull(shape):
    from safe_teleop.meshing.filters import SupportPlane
    from safe_teleop.meshing.obstacle import extend_to_support
    from safe_teleop.meshing.params import MesherParams

    cloud = synthetic.render(shape, n_points=20000, seed=6)
    p = cloud.points_camera
    V, T = hull.convex_hull(p)
    # a tilted plane just under the lowest point, the object resting on it
    n = np.array([0.05, -0.03, 1.0])
    n /= np.linalg.norm(n)
    support = SupportPlane(normal=n, offset=-float((V @ n).min()) + 0.002, floor_m=-0.001)
    params = MesherParams()
    E_all, ext_all = extend_to_support(V, support, params)
    E_few, ext_few = extend_to_support(V, support, params, T)
    assert ext_all and ext_few and len(E_few) < len(E_all)
    _same_hull(*hull.convex_hull(E_all), *hull.convex_hull(E_few))


@pytest.mark.parametrize("size", [0.005, 0.0123, 0.04])
def test_voxel_keys_in_float_are_the_integer_keys(size):
    # VoxelGrid packs the cell keys column by column in float64: the same keys as packing
    # the integer cell coordinates
    rng = np.random.default_rng(7)
    for scale in (0.002, 0.1, 0.6):
        p = rng.normal(size=(30000, 3)) * scale + rng.uniform(-2, 2, 3)
        g = VoxelGrid(p, size)
        ijk = np.floor((p - g.origin) * (1.0 / g.size_m)).astype(np.int64) + 1
        np.testing.assert_array_equal(g._float_keys(p, 1.0 / g.size_m), g._pack(ijk))
        np.testing.assert_array_equal(g.keys[g.inverse], g._pack(ijk))


def test_limit_triangles_contains_and_fits_the_budget():
    p = np.random.default_rng(3).normal(size=(5000, 3))
    p /= np.linalg.norm(p, axis=1, keepdims=True)  # on a sphere: thousands of facets
    V, T = hull.convex_hull(p)
    assert len(T) > 5000
    V2, T2 = hull.limit_triangles(V, T, 5000)
    assert len(T2) <= 5000
    assert hull.contains(V2, p, tol_m=1e-9).all()


@pytest.mark.parametrize("points", [np.zeros((1, 3)), np.tile([1.0, 2.0, 3.0], (5, 1)),
                                    np.c_[np.linspace(0, 1, 20), np.zeros(20), np.zeros(20)],
                                    _cube(500)])
def test_fallback_box_contains_and_is_finite(points):
    V, T = oriented_box(points, 0.01, 0.04)
    assert V.shape == (8, 3) and T.shape == (12, 3) and np.isfinite(V).all()
    assert mesh_volume(V, T) >= 0.04 ** 3 * 0.999
    assert hull.contains(V, points, tol_m=1e-9).all()


def test_upright_box_is_tight_for_a_rotated_box():
    import trimesh

    box = trimesh.creation.box(extents=(0.3, 0.1, 0.2))
    box.apply_transform(trimesh.transformations.rotation_matrix(0.6, (0, 0, 1)))
    V, T = oriented_box(np.asarray(box.vertices), 0.0, 0.0)
    assert mesh_volume(V, T) == pytest.approx(0.3 * 0.1 * 0.2, rel=1e-6)


def test_voxel_grid_counts_and_neighbours():
    p = np.array([[0.001, 0.001, 0.001], [0.002, 0.002, 0.002], [0.015, 0.001, 0.001],
                  [0.5, 0.5, 0.5]])
    g = VoxelGrid(p, 0.01)
    assert len(g) == 3 and sorted(g.counts.tolist()) == [1, 1, 2]
    n = g.neighbour_counts()
    assert sorted(n.tolist()) == [0, 1, 1]
    np.testing.assert_allclose(g.centroids[g.inverse[0]], [0.0015, 0.0015, 0.0015])
    lone = g.inverse[3]
    assert g.dilate(np.arange(3) == lone).sum() == 1


def test_voxel_grid_sparse_path_matches_dense():
    rng = np.random.default_rng(0)
    p = np.vstack([rng.uniform(0, 0.05, (500, 3)), [[30.0, 30.0, 30.0]]])  # huge extent
    g = VoxelGrid(p, 0.005)
    assert g._lut is None
    ref = VoxelGrid(p[:-1], 0.005)
    assert ref._lut is not None
    assert sorted(g.neighbour_counts()[g.inverse[:-1]].tolist()) == \
        sorted(ref.neighbour_counts()[ref.inverse].tolist())


def test_registry_is_thread_safe_and_keeps_marker_ids():
    reg = Registry()
    V, T = oriented_box(_cube(10), 0.0, 0.0)
    mesh = MeshResult(V, T, {})

    def writer(k):
        for i in range(200):
            reg.put("obj%d" % (i % 5), mesh)
            reg.snapshot()
    threads = [threading.Thread(target=writer, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert reg.ids() == ["obj%d" % i for i in range(5)]
    marker = reg.get("obj3").marker_id
    assert reg.remove("obj3").object_id == "obj3" and reg.remove("obj3") is None
    assert reg.put("obj3", mesh).marker_id == marker
    with pytest.raises(ValueError):
        reg.put("", mesh)


def test_mesh_command(tmp_path, capsys):
    cloud = synthetic.render("box", seed=2)
    T = cloud.T_world_camera
    path = tmp_path / "box.npy"
    np.save(path, cloud.points_camera @ T[:3, :3].T + T[:3, 3])
    out = tmp_path / "box.stl"
    assert cli_main(["mesh", str(path), "--out", str(out), "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["convex"] and result["watertight"] and result["triangles"] <= 5000
    assert result["volume"] > 0 and "filters" in result["stages"] and out.stat().st_size > 0
    # the same cloud in the camera frame with its pose
    cam = tmp_path / "cam.npy"
    np.save(cam, cloud.points_camera)
    from scipy.spatial.transform import Rotation

    pose = list(T[:3, 3]) + list(Rotation.from_matrix(T[:3, :3]).as_quat())
    # without the range-dependent rim margin the camera position does not matter
    params = tmp_path / "mesher.yaml"
    params.write_text("mesher:\n  rim_margin_px: 0.0\n")
    volumes = []
    for cloud_file, extra in ((path, []), (cam, ["--camera-pose"] + [str(v) for v in pose])):
        assert cli_main(["mesh", str(cloud_file), "--params", str(params), "--json"]
                        + extra) == 0
        volumes.append(json.loads(capsys.readouterr().out)["volume"])
    assert volumes[0] == pytest.approx(volumes[1], rel=1e-6)


def test_mesh_command_bad_input(tmp_path, capsys):
    assert cli_main(["mesh", str(tmp_path / "missing.npy"), "--json"]) == 2
    assert "no such file" in capsys.readouterr().err
    nan = tmp_path / "nan.npy"
    np.save(nan, np.full((50, 3), np.nan))
    assert cli_main(["mesh", str(nan), "--json"]) == 2
    assert "NaN" in capsys.readouterr().err
    txt = tmp_path / "cloud.txt"
    txt.write_text("1 2 3\n")
    assert cli_main(["mesh", str(txt), "--json"]) == 2


def test_bench_mesh_small(capsys):
    assert cli_main(["bench", "mesh", "--sizes", "3000", "--repeats", "2", "--paper-repeats",
                     "1", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    row = result["sizes"]["3000"]
    assert row["fast"]["containment"] >= 0.99 and row["fast"]["count"] == 2
    assert row["paper"]["count"] == 1 and row["speedup_p50"] > 1.0
    # the CPU time of each stage comes with the wall figure (the fast and complete paths)
    assert set(row["fast"]["cpu_stages_ms"]) == set(row["fast"]["stages_ms"])


@pytest.mark.parametrize("pipeline", ["fast", "complete"])
def test_stage_cpu_times_cover_the_pipeline(pipeline):
    from safe_teleop.meshing import mesh_object

    cloud = synthetic.render("sphere", n_points=20000, seed=2)
    res = mesh_object(cloud.points_camera, cloud.T_world_camera, pipeline=pipeline)
    wall, cpu = res.stats["stages"], res.stats["stages_cpu"]
    expected = {"to_world", "filters", "hull_candidates"} | (
        {"hull"} if pipeline == "fast" else {"visible_hull", "back_points", "completed_hull"})
    assert set(wall) == set(cpu) == expected
    assert all(v >= 0.0 for v in list(wall.values()) + list(cpu.values()))
    # the stages are disjoint parts of the call: together no more than its CPU time
    assert sum(cpu.values()) <= res.stats["cpu_seconds"] + 1e-6
    assert sum(cpu.values()) > 0.5 * res.stats["cpu_seconds"]
