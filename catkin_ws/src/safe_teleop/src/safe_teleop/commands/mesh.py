"""``safe-teleop mesh CLOUD.{ply,pcd,npy}``: one object's cloud -> a conservative convex mesh.

Prints vertices, triangles (counts), volume (m^3), convex, watertight, seconds, stages
(seconds per stage), plus fallback and counts; ``--out`` writes the mesh (.stl/.ply/.obj).
"""

import argparse
import math
from typing import Any, Dict

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.rotations import pose_matrix

NAME = "mesh"
HELP = "mesh one object's point cloud into a conservative convex obstacle (docs/meshing.md)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("cloud", help="the object's points: .npy (N x 3), .ply or .pcd, metres")
    parser.add_argument("--pipeline", choices=("fast", "paper", "complete"), default="fast",
                        help="fast (default): filters + exact hull; paper: Poisson pipeline; "
                             "complete: the whole object (the occluded space behind the "
                             "visible surface), needs --camera-pose")
    parser.add_argument("--out", help="write the mesh here (.stl, .ply or .obj; world frame)")
    parser.add_argument("--camera-pose", nargs=7, type=float, metavar=("X", "Y", "Z", "QX", "QY",
                                                                      "QZ", "QW"),
                        help="T_world_camera of the cloud (m, quaternion x y z w); default: "
                             "the cloud is already in the world frame (z up)")
    parser.add_argument("--params", help="YAML of mesher parameters (config/mesher.yaml)")
    parser.add_argument("--also", nargs=8, action="append", default=[],
                        metavar=("CLOUD", "X", "Y", "Z", "QX", "QY", "QZ", "QW"),
                        help="another view of the same, unmoved object: its cloud (camera "
                             "frame) and camera pose; the views are fused (pipeline complete "
                             "for every view); repeatable; needs --camera-pose")


def pose_to_matrix(pose) -> np.ndarray:
    """[x, y, z, qx, qy, qz, qw] -> (4, 4); BadInput for a non-finite pose or zero quaternion."""
    values = [float(v) for v in pose]
    if len(values) != 7 or not all(math.isfinite(v) for v in values):
        raise BadInput("camera pose must be 7 finite numbers (x y z qx qy qz qw), got %r" % pose)
    return pose_matrix(values[:3], values[3:])


def run(args: argparse.Namespace) -> Dict[str, Any]:
    import trimesh

    from safe_teleop.meshing import MesherParams, mesh_object
    from safe_teleop.meshing.cloud_io import read_cloud
    from safe_teleop.meshing.params import load_yaml

    params = load_yaml(args.params) if args.params else MesherParams()
    if (args.pipeline == "complete" or args.also) and not args.camera_pose:
        raise BadInput("the whole-object completion follows the camera rays: give the "
                       "cloud's camera pose with --camera-pose X Y Z QX QY QZ QW")
    points = read_cloud(args.cloud)
    T = pose_to_matrix(args.camera_pose) if args.camera_pose else np.eye(4)
    if args.also:
        from safe_teleop.meshing import mesh_views

        views = [(points, T)]
        for item in args.also:
            try:
                pose = [float(v) for v in item[1:]]
            except ValueError:
                raise BadInput("--also %s: the pose must be 7 numbers" % item[0]) from None
            views.append((read_cloud(item[0]), pose_to_matrix(pose)))
        result = mesh_views(views, params)
        args.pipeline = "fused"
        result.stats.setdefault("stages", {})
        result.stats.setdefault("counts", {"views": len(views)})
    else:
        result = mesh_object(points, T, params, pipeline=args.pipeline)
    mesh = trimesh.Trimesh(result.vertices_world, result.triangles, process=False)
    if args.out:
        try:
            mesh.export(args.out)
        except (ValueError, OSError) as exc:
            raise BadInput("cannot write %s: %s" % (args.out, exc)) from None
    stats = result.stats
    return {
        "vertices": int(len(result.vertices_world)),
        "triangles": int(len(result.triangles)),
        "volume": float(result.volume_m3),
        "convex": bool(mesh.is_convex),
        "watertight": bool(mesh.is_watertight),
        "seconds": float(stats["seconds"]),
        "stages": {k: float(v) for k, v in stats["stages"].items()},
        "pipeline": args.pipeline,
        "fallback": bool(stats["fallback"]),
        "fallback_reason": stats["fallback_reason"],
        "counts": stats["counts"],
        "bounds_world": [result.vertices_world.min(axis=0).tolist(),
                         result.vertices_world.max(axis=0).tolist()],
        "out": args.out,
    }
