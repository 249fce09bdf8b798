"""The paper's pipeline (Open3D): voxel, DBSCAN, voxel, normals, Poisson, prune, decimate, hull.

Steps and defaults (MesherParams.paper_*): voxel downsample 0.02 m; DBSCAN eps 0.10 m,
minPts 50, keep the largest cluster; the original points of the cluster's voxels downsampled
at 0.01 m; normals by KD-tree hybrid search, radius 0.10 m for dense clouds (N > 1.1e5) and
0.20 m for sparse ones, oriented towards the camera; screened Poisson reconstruction (depth 12
dense / 9 sparse), vertices below the 10 % (dense) / 85 % (sparse) density quantile pruned;
quadric decimation to at most 5000 triangles; vertex normals; convex hull, scale 1.05 about
the centroid; camera -> world. The leakage filters of ``filters`` run first, as for the fast
path, so that both are compared on the same points.

The final hull is the shared one (``obstacle.conservative_hull``: extension down to the
support plane the filters removed, scale, ``margin_m``) without the fast path's rim margin.
With ``paper_hull_with_points`` (not the paper) the hull also takes the cluster's points, so
the obstacle contains them whatever Poisson and the density pruning did.

Interpretation: the paper lists the normals before DBSCAN and the 0.01 m downsample after it;
normals are estimated here on the 0.01 m cloud, which is the one Poisson consumes.
"""

import time
from typing import Any, Dict

import numpy as np

from safe_teleop.meshing.filters import filter_leakage, require_object
from safe_teleop.meshing.obstacle import box_fallback, conservative_hull, median_range
from safe_teleop.meshing.params import MesherParams
from safe_teleop.meshing.result import MeshResult
from safe_teleop.meshing.voxels import VoxelGrid


def run(points_camera: np.ndarray, points_world: np.ndarray, T_world_camera: np.ndarray,
        params: MesherParams, stats: Dict[str, Any]) -> MeshResult:
    """Mesh finite (N, 3) points given in both frames; ``stats`` gets stages and counts."""
    import open3d as o3d

    stages = stats.setdefault("stages", {})
    counts = stats.setdefault("counts", {})
    n_input = len(points_camera)
    dense = n_input > params.paper_dense_points
    t = time.perf_counter()

    def lap(name: str) -> None:
        nonlocal t
        now = time.perf_counter()
        stages[name] = now - t
        t = now

    filt = filter_leakage(points_world, params, T_world_camera[:3, 3])
    counts.update(filt.counts)
    require_object(filt, params)
    P_cam = points_camera[filt.keep]
    P_world = points_world[filt.keep]
    lap("filters")

    grid1 = VoxelGrid(P_cam, params.paper_voxel1_m)
    counts["voxel1"] = len(grid1)
    lap("voxel1")
    pcd1 = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(grid1.centroids))
    labels = np.asarray(pcd1.cluster_dbscan(eps=params.paper_dbscan_eps_m,
                                            min_points=params.paper_dbscan_min_points))
    lap("dbscan")
    if labels.size == 0 or labels.max() < 0:
        # the paper would lose the object here (small objects: few 2 cm voxels < minPts);
        # keep it as the hull of the filtered points instead
        stats["fallback"] = True
        stats["fallback_reason"] = ("DBSCAN found no cluster (%d voxels of %.3f m, minPts=%d): "
                                    "hull of the filtered points"
                                    % (len(grid1), params.paper_voxel1_m,
                                       params.paper_dbscan_min_points))
        V, T = conservative_hull(P_world, params, filt.support, stats,
                                 range_m=median_range(P_world, T_world_camera[:3, 3]))
        lap("hull")
        return MeshResult(vertices_world=V, triangles=T, stats=stats)
    largest = int(np.argmax(np.bincount(labels[labels >= 0])))
    in_cluster = (labels == largest)[grid1.inverse]
    counts["cluster_points"] = int(in_cluster.sum())

    pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(P_cam[in_cluster]))
    pcd2 = pcd.voxel_down_sample(params.paper_voxel2_m)
    counts["voxel2"] = len(pcd2.points)
    lap("voxel2")
    radius = params.paper_normal_radius_dense_m if dense else params.paper_normal_radius_sparse_m
    pcd2.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(
        radius=radius, max_nn=params.paper_normal_max_nn))
    pcd2.orient_normals_towards_camera_location(np.zeros(3))
    lap("normals")
    depth = params.paper_poisson_depth_dense if dense else params.paper_poisson_depth_sparse
    with o3d.utility.VerbosityContextManager(o3d.utility.VerbosityLevel.Error):
        mesh, densities = o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(
            pcd2, depth=depth)
    densities = np.asarray(densities)
    counts["poisson_triangles"] = len(mesh.triangles)
    lap("poisson")
    if len(densities):
        q = params.paper_prune_quantile_dense if dense else params.paper_prune_quantile_sparse
        mesh.remove_vertices_by_mask(densities < np.quantile(densities, q))
    counts["pruned_triangles"] = len(mesh.triangles)
    lap("prune")
    if len(mesh.triangles) > params.paper_max_triangles:
        mesh = mesh.simplify_quadric_decimation(
            target_number_of_triangles=params.paper_max_triangles)
    mesh.compute_vertex_normals()
    counts["decimated_triangles"] = len(mesh.triangles)
    lap("decimate")
    V_cam = np.asarray(mesh.vertices)
    V_cam = V_cam[np.isfinite(V_cam).all(axis=1)]
    if params.paper_hull_with_points:
        V_cam = np.vstack([V_cam, P_cam[in_cluster]])
    V_world = V_cam @ T_world_camera[:3, :3].T + T_world_camera[:3, 3]
    if len(V_world) < 4:
        V, T = box_fallback(P_world[in_cluster], params,
                            "Poisson left %d vertices" % len(V_world), stats)
    else:
        # the paper's own hull: scale 1.05 (and margin_m), no rim margin
        V, T = conservative_hull(V_world, params, filt.support, stats,
                                 fallback_points=P_world[in_cluster])
    lap("hull")
    return MeshResult(vertices_world=V, triangles=T, stats=stats)
