"""``safe-teleop bench capsule-gap``: how conservative the capsules are near one link.

For random torso/arm/head configurations (uniform within the joint limits, seeded), every
moving link of ``--links`` closer than ``--within`` to the collision mesh of ``--mesh-link``
(element ``--element``) is measured twice: the distance between the two links' collision
meshes (coal, their triangles: the real geometry) and the distance between their capsules (the
bridge's capsule distance). The gap = mesh distance - capsule distance (m, >= 0 when the
capsules contain the meshes). Reported side by side for the committed capsules
(config/capsules.yaml) and for the target element fitted as one capsule (``fit_capsule``, what
fit-capsules made before DEFAULT_SPLIT): mean / p90 gap, "false tight" cases (capsules closer
than d_s while the meshes are more than d_s + 10 mm apart) and violations (a capsule distance
above the mesh distance: must be 0). Also the capsule and mesh distances at the nominal and the
scenes' start posture (scenes/pick_place_000.yaml).
"""

import argparse
from typing import Any, Dict, List

import numpy as np
import yaml

from safe_teleop import capsules as K
from safe_teleop import controller as C
from safe_teleop import pair_clearance as PC
from safe_teleop import resources, robot_model

NAME = "capsule-gap"
HELP = "capsule-minus-mesh distance near a link (torso core), committed vs single capsule"
DEFAULT_LINKS = ["arm_%s_%d_link" % (s, k) for s in ("left", "right") for k in (2, 3, 4, 5, 6)] + [
    "hand_left_safety_box", "hand_right_safety_box"]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--samples", type=int, default=300, help="configurations (300)")
    parser.add_argument("--seed", type=int, default=1, help="random seed (1)")
    parser.add_argument("--mesh-link", default="torso_lift_link", help="link (torso_lift_link)")
    parser.add_argument("--element", type=int, default=0, help="its collision element (0)")
    parser.add_argument("--links", nargs="+", default=DEFAULT_LINKS,
                        help="links measured against it (arm links 2-6, hands)")
    parser.add_argument("--within", type=float, default=0.15,
                        help="only cases whose meshes are closer than this (m, 0.15)")


def run(args: argparse.Namespace) -> Dict[str, Any]:
    import coal

    from safe_teleop.errors import BadInput

    if args.samples < 1 or args.within <= 0:
        raise BadInput("--samples must be >= 1 and --within > 0")
    core = C._core()
    text = robot_model.urdf_text(uri_style="path")
    meshes = K.collision_meshes(text)
    if args.mesh_link not in meshes or not 0 <= args.element < len(meshes[args.mesh_link]):
        raise BadInput("no collision element %d on link %s" % (args.element, args.mesh_link))
    unknown = [link for link in args.links if link not in meshes]
    if unknown:
        raise BadInput("links without collision geometry: %s" % ", ".join(unknown))
    ctl = C.make_controller(C.load_params(use_head=True))
    d_s = float(ctl.params.d_safety_m)
    committed = [c for c in ctl.capsules() if c.link == args.mesh_link
                 and K.element_of(c.name, c.link)[0] == args.element]
    V, F = meshes[args.mesh_link][args.element]
    variants = {
        "committed": [(np.asarray(c.p0), np.asarray(c.p1), float(c.radius)) for c in committed],
        "single_capsule": [K.fit_capsule(V)],
    }
    target_mesh = PC.mesh_bvh(V, F)
    link_meshes = {link: [PC.mesh_bvh(v, f) for v, f in meshes[link]] for link in args.links}
    link_caps = {link: [c.name for c in ctl.capsules() if c.link == link] for link in args.links}

    def measure(q: np.ndarray) -> List[Dict[str, Any]]:
        T = np.asarray(ctl.link_pose(q, args.mesh_link))
        world = {c["name"]: c for c in ctl.capsules_at(q)}
        rows = []
        for link in args.links:
            tl = PC.coal_transform(np.asarray(ctl.link_pose(q, link)))
            tt = PC.coal_transform(T)
            mesh = min(coal.distance(target_mesh, tt, m, tl, coal.DistanceRequest(),
                                     coal.DistanceResult()) for m in link_meshes[link])
            row = {"link": link, "mesh_m": float(mesh)}
            for name, fits in variants.items():
                row[name + "_m"] = float(min(
                    core.capsule_capsule_distance(T[:3, :3] @ p0 + T[:3, 3],
                                                  T[:3, :3] @ p1 + T[:3, 3], r,
                                                  world[c]["a"], world[c]["b"],
                                                  world[c]["radius"])["distance"]
                    for p0, p1, r in fits for c in link_caps[link]))
            rows.append(row)
        return rows

    rng = np.random.default_rng(args.seed)
    lo, hi = np.asarray(ctl.lower_limits()), np.asarray(ctl.upper_limits())
    finite = np.isfinite(lo) & np.isfinite(hi)
    finite[:3] = False  # the base does not change self distances
    cases = []
    for _ in range(args.samples):
        q = C.nominal_q(ctl).copy()
        q[finite] = rng.uniform(lo[finite], hi[finite])
        cases += [r for r in measure(q) if r["mesh_m"] < args.within]
    out = {"target": "%s element %d" % (args.mesh_link, args.element), "samples": args.samples,
           "seed": args.seed, "cases": len(cases), "d_s_m": d_s,
           "capsules": {name: len(fits) for name, fits in variants.items()}}
    for name in variants:
        gap = np.array([r["mesh_m"] - r[name + "_m"] for r in cases])
        out[name] = {
            "gap_mean_m": round(float(gap.mean()), 4) if len(gap) else None,
            "gap_p90_m": round(float(np.percentile(gap, 90)), 4) if len(gap) else None,
            "false_tight": int(sum(r[name + "_m"] < d_s and r["mesh_m"] > d_s + 0.01
                                   for r in cases)),
            "violations": int(np.sum(gap < -1e-6)),
        }
    scene = yaml.safe_load((resources.scenes_dir() / "pick_place_000.yaml").read_text())
    names = list(ctl.joint_names())
    start = C.nominal_q(ctl).copy()
    for name, value in scene["robot"]["joints"].items():
        if name in names:
            start[names.index(name)] = value
    for label, q in (("nominal", C.nominal_q(ctl)), ("pick_place_000_start", start)):
        out[label] = {r["link"]: {k: round(v, 4) for k, v in r.items() if k != "link"}
                      for r in measure(q) if r["mesh_m"] < args.within}
    return out
