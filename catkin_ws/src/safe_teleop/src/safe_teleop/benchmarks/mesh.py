"""``safe-teleop bench mesh``: per-object time, containment and volume of the mesher.

``--set sizes`` (default): the size sweep below. ``--set eval|dev`` (single views) and
``--set mv|mvdev`` (several views of one object): the whole-object evaluation set of
``safe_teleop_eval.meshing.evalset``; for every case and pipeline, side by side in one run:
containment of the true visible surface AND of the object's whole true surface, hull volume /
true convex hull volume, wall and CPU time (p50). Single views: ``fast``, ``paper`` and
``complete`` (occlusion-aware completion). Several views: ``fused`` (``mesh_views``) against
the fast path on the merged world-frame points of all views (``fast_merged``) and the largest
single-view fast hull (``fast_best_view``, the obstacle a single-view mesher would hold);
``fused_points_only`` measures the carving alone (the views' kept points instead of their
fast hulls: it may be smaller than a view's fast hull, so it is not what the node holds).
``--set occluded|occdev``: single views of an object partly hidden behind an occluder
(``safe_teleop_eval.meshing.occludedset``), the same figures and goals as ``--set eval``.

Clouds come from the virtual depth camera (``safe_teleop_eval.meshing.synthetic``): one object on
a table, single view, with sensor noise, flying pixels and a leaked band of table, at
20k / 100k / 300k object points. For each size and pipeline (fast, complete, paper): p50/p90
time (ms), containment (fraction of the true visible surface points inside the hull),
whole_containment (of the object's whole true surface), volume ratio (hull volume /
true object's convex hull volume) and the process CPU time (cpu_p50_ms: on a shared machine
the wall time includes waiting for a core; machine.loadavg_1min says how busy it was). The
goal of issue 4: fast p50 <= 30 ms at 100k points,
>= 20x faster than the paper pipeline, with equal containment.
"""

import argparse
import os
import time
from typing import Any, Dict, List

from safe_teleop.benchmarks.stats import percentiles
from safe_teleop.errors import BadInput

NAME = "mesh"
HELP = "p50 per-object time, containment and volume of the paper and fast meshing pipelines"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--sizes", default="20000,100000,300000",
                        help="comma-separated object point counts (default 20000,100000,300000)")
    parser.add_argument("--shape", default="box",
                        help="object shape of the virtual camera (box, cylinder, sphere, ...)")
    parser.add_argument("--repeats", type=int, default=15, help="runs of the fast path per size")
    parser.add_argument("--paper-repeats", type=int, default=3,
                        help="runs of the paper pipeline per size (it takes seconds)")
    parser.add_argument("--noise-m", type=float, default=0.003, help="depth noise sigma (m)")
    parser.add_argument("--set", dest="case_set", default="sizes",
                        choices=("sizes", "eval", "dev", "dev2", "mv", "mvdev", "occluded",
                                 "occdev"),
                        help="sizes: the size sweep of --shape; eval/dev/dev2: single-view "
                             "whole-object cases; mv/mvdev: multi-view cases; occluded/occdev: "
                             "single views with an occluder (meshing.occludedset)")
    parser.add_argument("--points", type=int, default=100000,
                        help="object points per view for --set eval/dev/mv/mvdev (default 100000)")
    parser.add_argument("--pipelines", default="",
                        help="comma-separated pipelines to run for the case sets (default: all)")
    parser.add_argument("--scene", action="store_true",
                        help="--set eval/dev/dev2: render each view's whole window too (the same "
                             "clouds) and hand it to the pipeline complete (occluder-aware "
                             "completion; --set occluded/occdev always do)")
    parser.add_argument("--cases", default="",
                        help="only cases whose name contains this text (e.g. sphere/side)")


def _measure(cloud, pipeline: str, repeats: int) -> Dict[str, Any]:
    from safe_teleop.meshing import hull, mesh_object

    times_ms: List[float] = []
    cpu_ms: List[float] = []
    result = None
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = mesh_object(cloud.points_camera, cloud.T_world_camera, pipeline=pipeline)
        times_ms.append((time.perf_counter() - t0) * 1e3)
        cpu_ms.append(result.stats["cpu_seconds"] * 1e3)
    assert result is not None
    out = percentiles(times_ms, "ms")
    out["cpu_p50_ms"] = percentiles(cpu_ms, "ms")["p50_ms"]
    out["containment"] = float(hull.contains(result.vertices_world,
                                             cloud.true_points_world).mean())
    out["whole_containment"] = float(hull.contains(result.vertices_world,
                                                   cloud.whole_surface_world()).mean())
    out["volume_ratio"] = float(result.volume_m3 / cloud.true_hull_volume_m3)
    out["triangles"] = int(len(result.triangles))
    out["fallback"] = bool(result.fallback)
    out["stages_ms"] = {k: round(v * 1e3, 2) for k, v in result.stats["stages"].items()}
    out["cpu_stages_ms"] = _cpu_stages_ms(result)
    return out


def _cpu_stages_ms(result) -> Dict[str, float]:
    """The last run's CPU milliseconds per stage (``stats["stages_cpu"]``; {} when the
    pipeline does not record them)."""
    return {k: round(v * 1e3, 2) for k, v in result.stats.get("stages_cpu", {}).items()}


def run(args: argparse.Namespace) -> Dict[str, Any]:
    from safe_teleop_eval.meshing import synthetic

    if args.case_set != "sizes":
        return run_cases(args)

    try:
        sizes = [int(s) for s in args.sizes.split(",") if s.strip()]
    except ValueError:
        raise BadInput("--sizes must be comma-separated integers, got %r" % args.sizes) from None
    if not sizes or min(sizes) < 100:
        raise BadInput("--sizes: at least one size, each >= 100 points")
    if args.shape not in synthetic.shapes():
        raise BadInput("--shape must be one of %s" % ", ".join(synthetic.shapes()))
    if args.repeats < 1 or args.paper_repeats < 0:
        raise BadInput("--repeats must be >= 1 and --paper-repeats >= 0")
    rows = {}
    for n in sizes:
        cloud = synthetic.render(args.shape, n_points=n, noise_m=args.noise_m, seed=n)
        # warm-up (imports, allocator)
        _measure(cloud, "fast", 1)
        row: Dict[str, Any] = {"points": int(len(cloud.points_camera)),
                               "leaked_points": cloud.n_leak, "flying_points": cloud.n_flying,
                               "fast": _measure(cloud, "fast", args.repeats),
                               "complete": _measure(cloud, "complete", args.repeats)}
        if args.paper_repeats:
            row["paper"] = _measure(cloud, "paper", args.paper_repeats)
            row["speedup_p50"] = row["paper"]["p50_ms"] / row["fast"]["p50_ms"]
        rows[str(n)] = row
    goal: Dict[str, Any] = {}
    if "100000" in rows:
        r = rows["100000"]
        goal["fast_p50_ms_at_100k"] = r["fast"]["p50_ms"]
        goal["fast_p50_le_30ms"] = r["fast"]["p50_ms"] <= 30.0
        goal["complete_p50_ms_at_100k"] = r["complete"]["p50_ms"]
        goal["complete_cpu_p50_ms_at_100k"] = r["complete"]["cpu_p50_ms"]
        goal["complete_p50_le_40ms"] = r["complete"]["p50_ms"] <= 40.0
        if "paper" in r:
            goal["speedup_ge_20x"] = r["speedup_p50"] >= 20.0
            goal["containment_fast_ge_paper"] = (r["fast"]["containment"]
                                                 >= r["paper"]["containment"])
    return {"shape": args.shape, "noise_m": args.noise_m, "sizes": rows, "goal": goal,
            "machine": {"cpus": os.cpu_count(), "loadavg_1min": os.getloadavg()[0]}}


# --- the whole-object evaluation set (issue 16) ------------------------------------------

SINGLE_PIPELINES = ("fast", "paper", "complete")
MULTI_PIPELINES = ("fast_merged", "fast_best_view", "fused")


def _timed(fn, repeats: int):
    times_ms: List[float] = []
    cpu_ms: List[float] = []
    result = None
    for _ in range(max(1, repeats)):
        t0 = time.perf_counter()
        c0 = time.process_time()
        result = fn()
        times_ms.append((time.perf_counter() - t0) * 1e3)
        cpu_ms.append((time.process_time() - c0) * 1e3)
    return result, times_ms, cpu_ms


def _score(result, visible, whole, true_volume: float, times_ms, cpu_ms) -> Dict[str, Any]:
    from safe_teleop.meshing import hull

    return {"visible_containment": round(float(hull.contains(result.vertices_world,
                                                             visible).mean()), 5),
            "whole_containment": round(float(hull.contains(result.vertices_world,
                                                           whole).mean()), 5),
            "volume_ratio": round(float(result.volume_m3 / true_volume), 3),
            "p50_ms": round(float(percentiles(times_ms)["p50_ms"]), 2),
            "p99_ms": round(float(percentiles(times_ms)["p99_ms"]), 2),
            "cpu_p50_ms": round(float(percentiles(cpu_ms)["p50_ms"]), 2),
            "cpu_p99_ms": round(float(percentiles(cpu_ms)["p99_ms"]), 2),
            "fallback": bool(result.fallback), "triangles": int(len(result.triangles)),
            "cpu_stages_ms": _cpu_stages_ms(result)}


def _single_runners(cloud) -> Dict[str, Any]:
    from safe_teleop.meshing import mesh_object

    return {"fast": lambda: mesh_object(cloud.points_camera, cloud.T_world_camera,
                                        pipeline="fast"),
            "paper": lambda: mesh_object(cloud.points_camera, cloud.T_world_camera,
                                         pipeline="paper"),
            "complete": lambda: mesh_object(cloud.points_camera, cloud.T_world_camera,
                                            pipeline="complete",
                                            scene_camera=cloud.scene_camera)}


def _multi_runners(clouds) -> Dict[str, Any]:
    import numpy as np

    from safe_teleop.meshing import mesh_object

    def merged():
        pts = np.vstack([c.points_camera @ c.T_world_camera[:3, :3].T + c.T_world_camera[:3, 3]
                         for c in clouds])
        return mesh_object(pts, np.eye(4), pipeline="fast")

    def best_view():
        results = [mesh_object(c.points_camera, c.T_world_camera, pipeline="fast")
                   for c in clouds]
        return max(results, key=lambda r: r.volume_m3)

    def fused():
        from safe_teleop.meshing import mesh_views

        return mesh_views([(c.points_camera, c.T_world_camera) for c in clouds])

    def fused_points_only():  # a measurement: the carving without each view's fast hull
        from safe_teleop.meshing.fusion import fuse

        views = [mesh_object(c.points_camera, c.T_world_camera, pipeline="complete").view
                 for c in clouds]
        return fuse([v for v in views if v is not None], keep_fast_hulls=False)

    return {"fast_merged": merged, "fast_best_view": best_view, "fused": fused,
            "fused_points_only": fused_points_only}


def _contains_fast(result, fast) -> bool:
    """Does the obstacle contain the fast path's hull of the same cloud (within 1 um)?"""
    from safe_teleop.meshing import hull

    return bool(hull.contains(result.vertices_world, fast.vertices_world, tol_m=1e-6).all())


def run_cases(args: argparse.Namespace) -> Dict[str, Any]:
    """Every case of the chosen set, every pipeline side by side; summaries per shape and
    angle; the goals of issue 16 checked on the pipelines that claim them."""
    import numpy as np

    from safe_teleop_eval.meshing import devcases, evalset, occludedset

    lists = {"eval": evalset.eval_cases, "dev": evalset.dev_cases, "dev2": devcases.dev2_cases,
             "mv": evalset.multiview_cases, "mvdev": evalset.dev_multiview_cases,
             "occluded": occludedset.occluded_cases, "occdev": occludedset.dev_occluded_cases}
    cases = [c for c in lists[args.case_set]() if args.cases in c.name]
    if not cases:
        raise BadInput("no case of --set %s matches --cases %r" % (args.case_set, args.cases))
    if args.points < 100 or args.repeats < 1:
        raise BadInput("--points must be >= 100 and --repeats >= 1")
    multi = args.case_set in ("mv", "mvdev")
    rows: Dict[str, Any] = {}
    for case in cases:
        if isinstance(case, occludedset.OccludedCase):
            rc = occludedset.render_occluded(case, n_points=args.points)
        else:
            rc = evalset.render_case(case, n_points=args.points,
                                     **({"scene": True} if getattr(args, "scene", False) else {}))
        runners = _multi_runners(rc.clouds) if multi else _single_runners(rc.clouds[0])
        wanted = [p for p in args.pipelines.split(",") if p] or list(runners)
        unknown = [p for p in wanted if p not in runners]
        if unknown:
            raise BadInput("unknown pipeline(s) %s; have %s" % (", ".join(unknown),
                                                                ", ".join(runners)))
        visible = np.vstack([c.true_points_world for c in rc.clouds])
        row: Dict[str, Any] = {"shape": case.shape, "angle": case.angle,
                               "views": len(rc.clouds),
                               "points": [int(len(c.points_camera)) for c in rc.clouds]}
        if isinstance(case, occludedset.OccludedCase):
            # a string, not a dict: the rows' dicts are the pipelines' results
            row["occluder"] = "%s frac %.2f side %+d" % (case.occluder, case.frac, case.side)
        for name in wanted:
            reps = args.paper_repeats if name == "paper" else args.repeats
            if reps < 1:
                continue
            try:
                result, t_ms, c_ms = _timed(runners[name], reps)
                row[name] = _score(result, visible, rc.whole_surface_world,
                                   rc.true_hull_volume_m3, t_ms, c_ms)
                if "visible_union_volume_m3" in result.stats:  # fused: the fast hulls' floor
                    row[name]["fast_hulls_union_volume_ratio"] = round(
                        result.stats["visible_union_volume_m3"] / rc.true_hull_volume_m3, 3)
                if name == "complete" and "completion" in result.stats:
                    row[name]["contains_fast_hull"] = _contains_fast(result, runners["fast"]())
                    if "occlusion_points" in result.stats["counts"]:  # a scene was given
                        row[name]["occlusion_points"] = result.stats["counts"]["occlusion_points"]
                        row[name]["occlusion_seed_cells"] = result.stats["completion"].get(
                            "occlusion_seed_cells", 0)
            except BadInput as exc:  # a case that cannot run counts as failed
                row[name] = {"error": str(exc), "visible_containment": 0.0,
                             "whole_containment": 0.0, "volume_ratio": float("inf")}
        rows[case.name] = row
    return {"set": args.case_set, "points_per_view": args.points, "cases": rows,
            "scene": bool(getattr(args, "scene", False)) or args.case_set in ("occluded", "occdev"),
            "summary": summarize(rows), "goal": goals(rows, multi),
            "machine": {"cpus": os.cpu_count(), "loadavg_1min": os.getloadavg()[0]}}


def summarize(rows: Dict[str, Any]) -> Dict[str, Any]:
    """Per pipeline and shape (and shape/angle): min visible and whole containment, max
    volume ratio, max p50 time."""
    out: Dict[str, Any] = {}
    for row in rows.values():
        for name, res in row.items():
            if not isinstance(res, dict):
                continue
            for key in (row["shape"], "%s/%s" % (row["shape"], row["angle"]), "all"):
                s = out.setdefault(name, {}).setdefault(key, {
                    "cases": 0, "min_visible_containment": 1.0, "min_whole_containment": 1.0,
                    "max_volume_ratio": 0.0, "max_p50_ms": 0.0})
                s["cases"] += 1
                s["min_visible_containment"] = min(s["min_visible_containment"],
                                                   res["visible_containment"])
                s["min_whole_containment"] = min(s["min_whole_containment"],
                                                 res["whole_containment"])
                s["max_volume_ratio"] = max(s["max_volume_ratio"], res["volume_ratio"])
                s["max_p50_ms"] = max(s["max_p50_ms"], res.get("p50_ms", float("inf")))
    return out


def goals(rows: Dict[str, Any], multi: bool) -> Dict[str, Any]:
    """Issue 16's goals, per pipeline: single view: whole containment >= 0.95 at volume
    ratio <= 3 for every case, p50 <= 40 ms per 100k-point object (the time goal is read on
    the cases' own point counts; ``time_met_40ms_per_100k`` on the wall p50,
    ``time_met_40ms_per_100k_cpu`` on the CPU p50); several views: >= 0.99 at <= 2."""
    need_c, need_v = (0.99, 2.0) if multi else (0.95, 3.0)
    out: Dict[str, Any] = {"whole_containment_min": need_c, "volume_ratio_max": need_v}
    names = sorted({n for r in rows.values() for n, v in r.items() if isinstance(v, dict)})
    for name in names:
        res = [r[name] for r in rows.values() if name in r]
        fails = [case for case, r in rows.items() if name in r and not (
            r[name]["whole_containment"] >= need_c and r[name]["volume_ratio"] <= need_v)]
        g = {"cases": len(res), "cases_met": len(res) - len(fails),
             "all_met": not fails, "failed_cases": fails}
        # time: p50 <= 40 ms for an object of up to 100k points (scaled up for larger ones)
        slow = [c for c, rr in rows.items() if name in rr and "p50_ms" in rr[name]
                and rr[name]["p50_ms"] > 40.0 * max(1.0, sum(rr["points"]) / 100000.0)]
        g["max_p50_ms"] = max((rr[name].get("p50_ms", float("inf")) for rr in rows.values()
                               if name in rr), default=None)
        g["time_met_40ms_per_100k"] = not slow
        g["slow_cases"] = slow
        # the same check on the process CPU time (beside the wall reading above, which on
        # a shared, loaded machine counts the other processes' turns too)
        slow_cpu = [c for c, rr in rows.items() if name in rr and "cpu_p50_ms" in rr[name]
                    and rr[name]["cpu_p50_ms"] > 40.0 * max(1.0, sum(rr["points"]) / 100000.0)]
        g["max_cpu_p50_ms"] = max((rr[name].get("cpu_p50_ms", float("inf"))
                                   for rr in rows.values() if name in rr), default=None)
        g["time_met_40ms_per_100k_cpu"] = not slow_cpu
        g["slow_cases_cpu"] = slow_cpu
        out[name] = g
    return out
