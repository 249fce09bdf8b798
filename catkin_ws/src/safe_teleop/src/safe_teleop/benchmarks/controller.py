"""``safe-teleop bench controller``: step time of the C++ whole-body controller.

Both hands trace 5 cm circles (0.5 Hz) around the nominal posture with all self-collision pairs,
K convex obstacles (random 20-point hulls, 8-16 cm, placed 5-25 cm from the hands) and kinematic
integration at dt = 2 ms. Figures are the controller's own timings (C++, per step: kinematics,
distances, level-1 and level-2 QPs, total wall clock, and the thread's CPU time, which leaves out
preemption on a loaded machine), p50/p99 in microseconds. The same two-arm
task (two frame tasks + posture, no collision) is timed with pink (pin-pink, Python, QP by osqp
through qpsolvers, and by a dense solver, daqp or quadprog, side by side in the same run) on the
torso+arms model for comparison, when pink is installed. pink with its collision barrier
(``pink.barriers.SelfCollisionBarrier``, pinocchio + coal distances) runs the same task per K
over the bridge's capsules, the same self pairs and the same K obstacles (each a fixed convex
geometry paired with every capsule), keeping the max_pairs closest pairs as rows with
d_min = d_safety_m and gain = epsilon / command_horizon_s; unlike the bridge it evaluates every
pair exactly each step and has no hierarchy (posture is a weighted task, as in the rows above).
"""

import argparse
import time
import warnings
from typing import Any, Dict, List, Optional

import numpy as np

from safe_teleop import controller as C
from safe_teleop import robot_model
from safe_teleop.benchmarks.stats import percentiles

NAME = "controller"
HELP = "p50/p99 step time of the whole-body QP controller for K obstacles (and pink for scale)"
DT = 0.002  # s
EE = ("hand_left_grasping_frame", "hand_right_grasping_frame")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--obstacles", type=int, nargs="+", default=[0, 5, 20], metavar="K",
                        help="obstacle counts to time (default 0 5 20)")
    parser.add_argument("--steps", type=int, default=2000,
                        help="control steps per K (default 2000)")
    parser.add_argument("--no-pink", action="store_true", help="skip the pink comparison")
    parser.add_argument("--pink-steps", type=int, default=300,
                        help="pink IK steps timed (default 300)")
    parser.add_argument("--no-pink-barriers", action="store_true",
                        help="skip pink with its SelfCollisionBarrier (one row per K)")
    parser.add_argument("--baseline", nargs=2, metavar=("CAPSULES", "PAIRS"), default=None,
                        help="also time the bridge with these capsules.yaml and "
                        "collision_pairs.yaml, side by side in the same run ('bridge_baseline')")


def _references(T0, t: float, sign: float):
    """Circle of radius 5 cm in the y-z plane at 0.5 Hz around T0: pose and feedforward twist."""
    w, r = 2 * np.pi * 0.5, 0.05
    T = T0.copy()
    T[:3, 3] = T0[:3, 3] + r * np.array([0.0, sign * (np.cos(w * t) - 1.0), np.sin(w * t)])
    twist = np.zeros(6)
    twist[:3] = r * w * np.array([0.0, -sign * np.sin(w * t), np.cos(w * t)])
    return T, twist


def _add_obstacles(ctl, q, k: int, rng, meshes: Optional[List[Any]] = None) -> int:
    """Place k random convex obstacles near the hands (world frame, m); each placed one's
    (vertices, triangles) is appended to ``meshes`` when given."""
    from scipy.spatial import ConvexHull

    hands = [ctl.link_pose(q, link)[:3, 3] for link in EE]
    added, tries = 0, 0
    while added < k and tries < 1000:
        tries += 1
        direction = rng.normal(size=3)
        direction /= np.linalg.norm(direction)
        centre = hands[added % 2] + direction * rng.uniform(0.18, 0.35)
        points = centre + rng.normal(size=(20, 3)) * rng.uniform(0.04, 0.08)
        hull = ConvexHull(points)
        used = np.unique(hull.simplices)
        remap = {old: new for new, old in enumerate(used)}
        triangles = np.array([[remap[i] for i in tri] for tri in hull.simplices])
        name = "ob%d" % added
        ctl.set_obstacle(name, points[used], triangles)
        r = ctl.step(q, DT)
        if r.min_obstacle_distance_m < 0.05:  # too close to start from: try another place
            ctl.remove_obstacle(name)
            continue
        added += 1
        if meshes is not None:
            meshes.append((points[used], triangles))
    return added


def _time_bridge(k: int, steps: int, capsules_path: Any = None,
                 pairs_path: Any = None) -> Dict[str, Any]:
    ctl = C.make_controller(capsules_path=capsules_path or C.CAPSULES_YAML,
                            pairs_path=pairs_path or C.PAIRS_YAML)
    q = C.nominal_q(ctl)
    rng = np.random.default_rng(k)
    placed = _add_obstacles(ctl, q, k, rng)
    T0 = [ctl.link_pose(q, link) for link in EE]
    keys = ("step_time_us", "step_cpu_us", "kinematics_us", "distances_us", "qp1_us", "qp2_us",
            "certify_us")
    samples: Dict[str, List[float]] = {key: [] for key in keys}
    rows: List[int] = []
    queries: List[int] = []
    statuses: Dict[str, int] = {}
    scaled = 0  # steps whose qdot the exact check of q + qdot * H scaled down
    min_obstacle = np.inf
    for i in range(steps + 50):
        t = i * DT
        for arm, T, sign in (("left", T0[0], 1.0), ("right", T0[1], -1.0)):
            pose, twist = _references(T, t, sign)
            ctl.set_reference(arm, pose, twist, True)
        r = ctl.step(q, DT)
        q = q + r.qdot * DT
        if i < 50:  # warm-up
            continue
        for key in keys:
            samples[key].append(getattr(r, key))
        rows.append(r.constraint_rows)
        scaled += r.command_scale < 1.0
        queries.append(r.distance_queries)
        statuses[r.status] = statuses.get(r.status, 0) + 1
        min_obstacle = min(min_obstacle, r.min_obstacle_distance_m)
    after_set = _steps_after_set_obstacle(ctl, q, T0, steps + 50, rng)
    out = {"obstacles": placed, "self_pairs": len(ctl.self_pairs()), "steps": steps,
           "after_set_obstacle": after_set,
           "statuses": statuses, "constraint_rows_mean": float(np.mean(rows)),
           "constraint_rows_max": int(np.max(rows)),
           "obstacle_distance_queries_mean": float(np.mean(queries)),
           "min_obstacle_distance_m": float(min_obstacle) if np.isfinite(min_obstacle) else None,
           "command_scaled_steps": int(scaled)}
    for key in keys:
        stats = percentiles(samples[key], "us")
        name = key[:-3]
        out["%s_p50_us" % name] = stats["p50_us"]
        out["%s_p99_us" % name] = stats["p99_us"]
    return out


def _steps_after_set_obstacle(ctl, q, T0, i0: int, rng, rounds: int = 10) -> Dict[str, Any]:
    """CPU time (us) of the first step after an obstacle arrives, beside the next step's.

    After the timed steps: ``rounds`` times, a new obstacle (a random 20-point hull, then a
    2000-point sphere-like hull, 12 cm, 15-25 cm from a hand) is set, the controller steps
    twice and the obstacle is removed again. Not part of the p50/p99 above."""
    from scipy.spatial import ConvexHull

    hands = [ctl.link_pose(q, link)[:3, 3] for link in EE]
    rows: Dict[str, Any] = {}
    for kind, n_points in (("hull20", 20), ("hull2000", 2000)):
        first: List[float] = []
        second: List[float] = []
        for j in range(rounds):
            direction = rng.normal(size=3)
            direction /= np.linalg.norm(direction)
            centre = hands[j % 2] + direction * rng.uniform(0.15, 0.25)
            points = rng.normal(size=(n_points, 3))
            points = centre + 0.06 * points / np.linalg.norm(points, axis=1)[:, None]
            hull = ConvexHull(points)
            used = np.unique(hull.simplices)
            remap = {old: new for new, old in enumerate(used)}
            triangles = np.array([[remap[i] for i in tri] for tri in hull.simplices])
            ctl.set_obstacle("late", points[used], triangles)
            for sample in (first, second):
                t = (i0 + j * 2 + len(sample)) * DT
                for arm, T, sign in (("left", T0[0], 1.0), ("right", T0[1], -1.0)):
                    pose, twist = _references(T, t, sign)
                    ctl.set_reference(arm, pose, twist, True)
                r = ctl.step(q, DT)
                sample.append(r.step_cpu_us)
            ctl.remove_obstacle("late")
        rows[kind] = {"first_step_cpu_median_us": float(np.median(first)),
                      "first_step_cpu_max_us": float(np.max(first)),
                      "next_step_cpu_median_us": float(np.median(second))}
    return rows


def _pink_model(ctl):
    """The torso+arms pinocchio model (the bridge's QP variables with base and head off, the
    other joints locked at the nominal posture) and its q at the nominal posture."""
    import pinocchio as pin

    full = pin.buildModelFromXML(robot_model.urdf_text(uri_style="package"))
    names = ctl.joint_names()
    keep = set(names[3:18])  # torso + both arms: the bridge's QP variables with base and head off
    lock = [jid for jid in range(1, full.njoints) if full.names[jid] not in keep]
    q_full = pin.neutral(full)
    q_nom = C.nominal_q(ctl)
    for i, name in enumerate(names[3:], start=3):
        jid = full.getJointId(name)
        q_full[full.joints[jid].idx_q] = q_nom[i]
    model = pin.buildReducedModel(full, lock, q_full)
    q = pin.neutral(model)
    for i, name in enumerate(names[3:18], start=3):
        q[model.joints[model.getJointId(name)].idx_q] = q_nom[i]
    return model, q


def _pink_collision_model(model, capsules, self_pairs, meshes):
    """pinocchio GeometryModel (coal) of the bridge's capsules on the reduced model, its self
    pairs, and the obstacles as fixed convex geometries paired with every capsule.

    Returns (geometry model, number of self pairs, number of obstacle pairs)."""
    import coal
    import pinocchio as pin

    from safe_teleop.pair_clearance import mesh_bvh

    geom = pin.GeometryModel()
    index = {}
    for cap in capsules:
        frame = model.frames[model.getFrameId(cap.link)]
        p0, p1 = np.asarray(cap.p0, float), np.asarray(cap.p1, float)
        axis = p1 - p0
        length = float(np.linalg.norm(axis))
        z = axis / length if length > 1e-12 else np.array([0.0, 0.0, 1.0])
        rot = pin.Quaternion.FromTwoVectors(np.array([0.0, 0.0, 1.0]), z).matrix()
        local = pin.SE3(rot, 0.5 * (p0 + p1))  # capsule frame in the link frame (z = axis)
        obj = pin.GeometryObject(cap.name, frame.parentJoint, frame.placement * local,
                                 coal.Capsule(float(cap.radius), length))
        index[cap.name] = geom.addGeometryObject(obj)
    for a, b in self_pairs:
        geom.addCollisionPair(pin.CollisionPair(index[a], index[b]))
    n_self = len(geom.collisionPairs)
    for k, (vertices, triangles) in enumerate(meshes):
        bvh = mesh_bvh(vertices, triangles)
        bvh.buildConvexRepresentation(False)
        ob = geom.addGeometryObject(pin.GeometryObject("obstacle_%d" % k, 0, pin.SE3.Identity(),
                                                       bvh.convex))
        for cap in capsules:
            geom.addCollisionPair(pin.CollisionPair(index[cap.name], ob))
    return geom, n_self, len(geom.collisionPairs) - n_self


def _time_pink(steps: int, solver: str = "osqp", barrier_obstacles: Optional[int] = None
               ) -> Dict[str, Any]:
    """pink on the same two-arm task; with barrier_obstacles = K, also its SelfCollisionBarrier
    over the bridge's capsules, self pairs and the same K obstacles (bench scene, seed K)."""
    try:
        import pink
        import pinocchio as pin
        from pink.tasks import FrameTask, PostureTask
    except ImportError as exc:
        return {"skipped": "pink not installed (%s)" % exc}
    ctl = C.make_controller()
    model, q = _pink_model(ctl)
    data = model.createData()
    extra: Dict[str, Any] = {"collision": False}
    barriers: List[Any] = []
    collision: Dict[str, Any] = {}
    if barrier_obstacles is not None:
        try:
            from pink.barriers import SelfCollisionBarrier
        except ImportError as exc:
            return {"skipped": "pink has no SelfCollisionBarrier (%s)" % exc}
        meshes: List[Any] = []
        placed = _add_obstacles(ctl, C.nominal_q(ctl), barrier_obstacles,
                                np.random.default_rng(barrier_obstacles), meshes)
        params = ctl.params
        geom, n_self, n_obstacle = _pink_collision_model(model, C.load_capsules(),
                                                         ctl.self_pairs(), meshes)
        collision = {"collision_model": geom, "collision_data": pin.GeometryData(geom)}
        d_s = float(params.d_safety_m)
        gain = float(params.epsilon) / float(params.command_horizon_s)
        n_rows = min(int(params.max_pairs), n_self + n_obstacle)
        barriers.append(SelfCollisionBarrier(n_collision_pairs=n_rows, gain=gain,
                                             safe_displacement_gain=0.0, d_min=d_s))
        extra = {"collision": True, "obstacles": placed, "self_pairs": n_self,
                 "obstacle_pairs": n_obstacle, "barrier_rows": n_rows, "barrier_gain": gain,
                 "d_min_m": d_s, "min_distance_m": None}
    configuration = pink.Configuration(model, data, q, **collision)
    tasks = [FrameTask(link, position_cost=1.0, orientation_cost=0.5) for link in EE]
    posture = PostureTask(cost=1e-2)
    posture.set_target(q.copy())
    T0 = [configuration.get_transform_frame_to_world(link).homogeneous for link in EE]
    times: List[float] = []
    with_update: List[float] = []
    cpu: List[float] = []  # solve_ik + update, thread CPU time
    for i in range(steps + 20):
        t = i * DT
        for task, T, sign in zip(tasks, T0, (1.0, -1.0)):
            pose, _ = _references(T, t, sign)
            task.set_target(pin.SE3(pose[:3, :3], pose[:3, 3]))
        start = time.perf_counter()
        cpu_start = time.thread_time()
        with warnings.catch_warnings():  # qpsolvers warns about dense -> sparse each call
            warnings.simplefilter("ignore")
            velocity = pink.solve_ik(configuration, tasks + [posture], DT, solver=solver,
                                     damping=1e-3, barriers=barriers or None)
        solved = time.perf_counter()
        configuration.integrate_inplace(velocity, DT)  # FK, Jacobians (and pair distances)
        if i >= 20:
            times.append((solved - start) * 1e6)
            with_update.append((time.perf_counter() - start) * 1e6)
            cpu.append((time.thread_time() - cpu_start) * 1e6)
        if barriers and i >= 20:
            d = min(r.min_distance for r in configuration.collision_data.distanceResults)
            extra["min_distance_m"] = d if extra["min_distance_m"] is None else min(
                extra["min_distance_m"], d)
    stats = percentiles(times, "us")
    full = percentiles(with_update, "us")
    cpu_stats = percentiles(cpu, "us")
    # step_*: solve_ik alone (the figure reported so far); step_with_update_*: solve_ik plus
    # the configuration update it needs (FK, Jacobians and, with barriers, every pair's
    # distance), which the bridge's step time includes.
    out = {"dofs": model.nv, "steps": steps, "solver": solver,
           "step_p50_us": stats["p50_us"], "step_p99_us": stats["p99_us"],
           "step_with_update_p50_us": full["p50_us"], "step_with_update_p99_us": full["p99_us"],
           "step_with_update_cpu_p50_us": cpu_stats["p50_us"],
           "step_with_update_cpu_p99_us": cpu_stats["p99_us"]}
    out.update(extra)
    return out


def run(args: argparse.Namespace) -> Dict[str, Any]:
    if any(k < 0 for k in args.obstacles) or args.steps < 1:
        from safe_teleop.errors import BadInput

        raise BadInput("--obstacles must be >= 0 and --steps >= 1")
    results = []
    baseline = []
    for k in args.obstacles:  # interleaved, so that both see the same machine load
        results.append(_time_bridge(k, args.steps))
        if args.baseline:
            baseline.append(_time_bridge(k, args.steps, *args.baseline))
    out = {"dt_s": DT, "solver": "eiquadprog (Goldfarb-Idnani, dense)", "bridge": results}
    if args.baseline:
        out["bridge_baseline"] = baseline
        out["baseline"] = {"capsules": str(args.baseline[0]), "pairs": str(args.baseline[1])}
    if not args.no_pink:
        pink_result = _time_pink(args.pink_steps)
        out["pink"] = pink_result
        zero = [r for r in results if r["obstacles"] == 0]
        if "step_p50_us" in pink_result and zero:
            out["pink_over_bridge_p50_at_k0"] = (pink_result["step_p50_us"]
                                                   / zero[0]["step_time_p50_us"])
        # the same task with a dense solver (no per-call sparse setup), side by side
        try:
            import qpsolvers

            dense = "daqp" if "daqp" in qpsolvers.available_solvers else (
                "quadprog" if "quadprog" in qpsolvers.available_solvers else None)
        except ImportError:
            dense = None
        if dense is None:
            out["pink_dense"] = {"skipped": "neither daqp nor quadprog is installed"}
        else:
            dense_result = _time_pink(args.pink_steps, dense)
            out["pink_dense"] = dense_result
            if "step_p50_us" in dense_result and zero:
                out["pink_dense_over_bridge_p50_at_k0"] = (dense_result["step_p50_us"]
                                                           / zero[0]["step_time_p50_us"])
                out["pink_dense_over_bridge_p99_at_k0"] = (dense_result["step_p99_us"]
                                                           / zero[0]["step_time_p99_us"])
        if not args.no_pink_barriers:
            out["pink_barriers"] = _pink_barrier_rows(args, results, dense or "osqp")
    return out


def _pink_barrier_rows(args: argparse.Namespace, results: List[Dict[str, Any]],
                       solver: str) -> List[Dict[str, Any]]:
    """pink with its SelfCollisionBarrier at each K, beside the bridge row of the same K.

    Ratios use pink's step with its configuration update (which computes the distances the
    barrier needs) over the bridge's step, wall clock and thread CPU time, p50 and p99."""
    rows = []
    for k, bridge in zip(args.obstacles, results):
        row = _time_pink(args.pink_steps, solver, barrier_obstacles=k)
        if "step_with_update_p50_us" in row:
            row["over_bridge_p50"] = row["step_with_update_p50_us"] / bridge["step_time_p50_us"]
            row["over_bridge_p99"] = row["step_with_update_p99_us"] / bridge["step_time_p99_us"]
            row["cpu_over_bridge_cpu_p50"] = (row["step_with_update_cpu_p50_us"]
                                              / bridge["step_cpu_p50_us"])
            row["cpu_over_bridge_cpu_p99"] = (row["step_with_update_cpu_p99_us"]
                                              / bridge["step_cpu_p99_us"])
        rows.append(row)
    return rows
