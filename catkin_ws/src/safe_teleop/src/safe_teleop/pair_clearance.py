"""Whether two robot links can ever touch, from their real collision meshes (for generate-pairs).

A pair of links with exactly two moving joints between them (say arm_left_2_link and the
torso's shoulder housing: arm_left_1_joint and arm_left_2_joint) has a relative pose that
depends on those two joints only. ``two_joint_clearance`` evaluates the distance between the
URDF collision elements (coal) on a grid over both joint ranges (``geometry="mesh"``: the
meshes' own triangles, the robot's collision geometry, what the twin confirms contacts on;
``"hull"``: their convex hulls, what pybullet collides, which contain the meshes) and bounds what
lies between grid points: moving joint j by at most h_j / 2 moves a point of the distal mesh by
at most L_j h_j / 2 (L_j: the largest distance of a distal vertex from joint j's axis origin
over the grid, 1 for a prismatic joint, in m per m). So if the grid minimum exceeds
sum_j L_j h_j / 2, the meshes cannot touch anywhere in the joint ranges: a certificate, not a
sample. Units: m, rad.
"""

import math
import xml.etree.ElementTree as ET
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from safe_teleop.errors import BadInput


def joint_tree(urdf_xml: str) -> Dict[str, Tuple[str, str, str]]:
    """child link -> (parent link, joint name, joint type) of a URDF."""
    out = {}
    for joint in ET.fromstring(urdf_xml).iter("joint"):
        parent, child = joint.find("parent"), joint.find("child")
        if parent is None or child is None:
            continue
        out[child.get("link")] = (parent.get("link"), joint.get("name"), joint.get("type"))
    return out


def moving_path(tree: Dict[str, Tuple[str, str, str]], a: str,
                b: str) -> List[Tuple[str, str, str, str]]:
    """The moving joints on the kinematic path between links a and b, as (joint name, type,
    the side it moves: 'a' or 'b', its child link)."""
    def chain(link):
        out = [link]
        while link in tree:
            link = tree[link][0]
            out.append(link)
        return out

    ca, cb = chain(a), chain(b)
    common = next((link for link in ca if link in cb), None)
    if common is None:
        raise BadInput("links %s and %s are not in one tree" % (a, b))
    joints = []
    for side, path in (("a", ca), ("b", cb)):
        for link in path[:path.index(common)]:
            _, name, kind = tree[link]
            if kind != "fixed":
                joints.append((name, kind, side, link))
    return joints


def _hull(vertices: np.ndarray):
    """coal convex hull of an element's vertices (link frame): what the twin (pybullet)
    collides, and it contains the mesh, so a clearance of the hulls holds for the meshes."""
    from scipy.spatial import ConvexHull

    hull = ConvexHull(np.asarray(vertices, float))
    # only the hull's own vertices: coal's support search walks the vertex graph, a vertex on
    # no triangle would be a dead end (measured: 0.103 m for a pair 0.029 m apart)
    keep = np.asarray(hull.vertices)
    index = np.full(len(vertices), -1)
    index[keep] = np.arange(len(keep))
    model = mesh_bvh(np.asarray(vertices, float)[keep], index[np.asarray(hull.simplices, int)])
    model.buildConvexRepresentation(False)
    return model.convex


def mesh_bvh(vertices: np.ndarray, triangles: np.ndarray):
    """coal BVH of an element's own triangles (link frame): the collision mesh itself."""
    import coal

    model = coal.BVHModelOBBRSS()
    model.beginModel(len(triangles), len(vertices))
    model.addVertices(np.asarray(vertices, float))
    model.addTriangles(np.asarray(triangles, int))
    model.endModel()
    return model


def coal_transform(T: np.ndarray):
    import coal

    tf = coal.Transform3s()
    tf.setRotation(np.asarray(T[:3, :3], float))
    tf.setTranslation(np.asarray(T[:3, 3], float))
    return tf


def two_joint_clearance(controller: Any, urdf_xml: str, link_a: str,
                        meshes_a: Sequence[Tuple[np.ndarray, np.ndarray]], link_b: str,
                        meshes_b: Sequence[Tuple[np.ndarray, np.ndarray]],
                        step_rad: float = math.radians(2.0),
                        step_m: float = 0.005,
                        geometry: str = "mesh") -> Optional[Dict[str, float]]:
    """Grid minimum (m) of the mesh distance between link_a and link_b over the two moving
    joints between them, and the bound on what the grid can miss; None when the path does not
    have exactly two moving joints that are controller dofs with finite limits.

    ``meshes_*``: the links' collision elements (vertices N x 3 m in the link frame,
    triangles M x 3). Returns {"grid_min_m", "bound_m", "certified_min_m" = grid_min - bound,
    "evaluations"}; touching geometry counts as distance 0. ``geometry``: "mesh" (the
    triangles) or "hull" (their convex hulls; never farther apart than the meshes).
    """
    import coal

    if geometry not in ("mesh", "hull"):
        raise BadInput("geometry must be 'mesh' or 'hull', not %r" % (geometry,))

    tree = joint_tree(urdf_xml)
    path = moving_path(tree, link_a, link_b)
    names = list(controller.joint_names())
    if len(path) != 2 or any(j not in names for j, _, _, _ in path):
        return None
    lo, hi = np.asarray(controller.lower_limits()), np.asarray(controller.upper_limits())
    idx = [names.index(j) for j, _, _, _ in path]
    if not all(np.isfinite(lo[i]) and np.isfinite(hi[i]) for i in idx):
        return None
    steps = [step_m if kind == "prismatic" else step_rad for _, kind, _, _ in path]
    grids = [np.linspace(lo[i], hi[i], max(2, int(math.ceil((hi[i] - lo[i]) / h)) + 1))
             for i, h in zip(idx, steps)]
    steps = [float(g[1] - g[0]) for g in grids]
    make = mesh_bvh if geometry == "mesh" else (lambda V, F: _hull(V))
    bvh_a = [make(V, F) for V, F in meshes_a]
    bvh_b = [make(V, F) for V, F in meshes_b]
    verts = {"a": np.vstack([V for V, _ in meshes_a]), "b": np.vstack([V for V, _ in meshes_b])}
    q = np.asarray(controller.nominal_posture(), float).copy()
    best = math.inf
    lever = [0.0, 0.0]
    count = 0
    request = coal.DistanceRequest()
    for v0 in grids[0]:
        for v1 in grids[1]:
            q[idx[0]], q[idx[1]] = v0, v1
            Ta = np.asarray(controller.link_pose(q, link_a))
            Tb = np.asarray(controller.link_pose(q, link_b))
            ta, tb = coal_transform(Ta), coal_transform(Tb)
            for ma in bvh_a:
                for mb in bvh_b:
                    result = coal.DistanceResult()
                    best = min(best, max(0.0, coal.distance(ma, ta, mb, tb, request, result)))
            count += 1
            for k, (_, kind, side, child) in enumerate(path):
                if kind == "prismatic":
                    lever[k] = 1.0
                    continue
                T = Ta if side == "a" else Tb
                world = verts[side] @ T[:3, :3].T + T[:3, 3]
                origin = np.asarray(controller.link_pose(q, child))[:3, 3]
                lever[k] = max(lever[k], float(np.max(np.linalg.norm(world - origin, axis=1))))
    bound = sum(L * h / 2.0 for L, h in zip(lever, steps))
    return {"geometry": geometry, "grid_min_m": float(best), "bound_m": float(bound),
            "certified_min_m": float(best - bound), "evaluations": count}
