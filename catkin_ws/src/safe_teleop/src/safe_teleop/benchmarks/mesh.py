"""``safe-teleop bench mesh``: per-object time of the paper pipeline and the fast path.

Clouds come from the virtual depth camera (``safe_teleop.meshing.synthetic``): one object on
a table, single view, with sensor noise, flying pixels and a leaked band of table, at
20k / 100k / 300k object points. For each size and pipeline: p50/p90 time (ms), containment
(fraction of the true visible surface points inside the hull), volume ratio (hull volume /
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
    out["volume_ratio"] = float(result.volume_m3 / cloud.true_hull_volume_m3)
    out["triangles"] = int(len(result.triangles))
    out["fallback"] = bool(result.fallback)
    out["stages_ms"] = {k: round(v * 1e3, 2) for k, v in result.stats["stages"].items()}
    return out


def run(args: argparse.Namespace) -> Dict[str, Any]:
    from safe_teleop.meshing import synthetic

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
                               "fast": _measure(cloud, "fast", args.repeats)}
        if args.paper_repeats:
            row["paper"] = _measure(cloud, "paper", args.paper_repeats)
            row["speedup_p50"] = row["paper"]["p50_ms"] / row["fast"]["p50_ms"]
        rows[str(n)] = row
    goal: Dict[str, Any] = {}
    if "100000" in rows:
        r = rows["100000"]
        goal["fast_p50_ms_at_100k"] = r["fast"]["p50_ms"]
        goal["fast_p50_le_30ms"] = r["fast"]["p50_ms"] <= 30.0
        if "paper" in r:
            goal["speedup_ge_20x"] = r["speedup_p50"] >= 20.0
            goal["containment_fast_ge_paper"] = (r["fast"]["containment"]
                                                 >= r["paper"]["containment"])
    return {"shape": args.shape, "noise_m": args.noise_m, "sizes": rows, "goal": goal,
            "machine": {"cpus": os.cpu_count(), "loadavg_1min": os.getloadavg()[0]}}
