"""``safe-teleop bench pilot``: the pilot-study replay on every committed scene, both ways.

For each scene in ``catkin_ws/src/safe_teleop/scenes`` (or ``--scenes``): replay with avoidance
(the C++ controller + speech -> parser -> oracle grounding -> mesher) and without (the same
controller with avoidance off; the pinocchio DLS baseline when the C++ module is not built,
in which case the avoidance column is null). Prints per scene: collided with/without, min
clearance (m) and tracking RMSE (m) of each run, and the summary against the goals: no collision
with avoidance, >= 80% of scenes colliding without, tracking error away from obstacles within 10%
of the run without avoidance. "Away from obstacles": the instants at which the run without
avoidance keeps every named obstacle >= 0.10 m from the robot; both runs' tracking errors are
compared at those same instants.
"""

import argparse
from pathlib import Path
from typing import Any, Dict, List, Optional

from safe_teleop.errors import BadInput

NAME = "pilot"
HELP = "replay every repo scene with and without avoidance; collisions, clearance, tracking"
SCENES_DIR = Path(__file__).resolve().parents[3] / "scenes"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--scenes", type=Path, default=SCENES_DIR,
                        help="folder of scene YAML files (default: the repo's scenes)")
    parser.add_argument("--pilot-limit", type=int, default=0,
                        help="only the first N scenes (0: all)")
    parser.add_argument("--pilot-controller", choices=("auto", "core", "ik_baseline"),
                        default="auto", help="controller of the runs (default: core when built)")


def _ratio(a: Optional[float], b: Optional[float]) -> Optional[float]:
    if a is None or b is None or b <= 0:
        return None
    return round(a / b, 3)


def run(args: argparse.Namespace) -> Dict[str, Any]:
    from safe_teleop.replay import ReplayParams, core_available, run_replay
    from safe_teleop.sim.metrics import paired_free_tracking
    from safe_teleop.sim.scene import load_scene

    folder = Path(args.scenes)
    files = sorted(folder.glob("*.yaml")) if folder.is_dir() else []
    if not files:
        raise BadInput("no scene files (*.yaml) in %s" % folder)
    if args.pilot_limit and args.pilot_limit > 0:
        files = files[:args.pilot_limit]
    controller = args.pilot_controller
    if controller == "auto":
        controller = "core" if core_available() else "ik_baseline"
    params = ReplayParams(controller=controller)
    rows: List[Dict[str, Any]] = []
    for path in files:
        scene = load_scene(path)
        without, without_metrics, _ = run_replay(scene, avoidance=False, params=params)
        row: Dict[str, Any] = {"name": scene.name, "collided_without_avoidance":
                               without["collided"],
                               "min_clearance_without_m": without["min_clearance_m"],
                               "tracking_rmse_without_m": without["tracking_rmse_m"],
                               "place_error_without_m": without["place_error_m"],
                               "tracking_rmse_free_without_m": without["tracking_rmse_free_m"]}
        if controller == "core":
            row["tracking_rmse_free_without_m"] = None
        if controller == "core":
            with_av, with_metrics, _ = run_replay(scene, avoidance=True, params=params)
            paired = paired_free_tracking(without_metrics, with_metrics)
            row["tracking_rmse_free_without_m"] = paired["without_m"]
            row.update({"collided_with_avoidance": with_av["collided"],
                        "min_clearance_m": with_av["min_clearance_m"],
                        "tracking_rmse_m": with_av["tracking_rmse_m"],
                        "tracking_rmse_free_m": paired["with_m"],
                        "tracking_free_samples": paired["samples"],
                        "obstacles": [m["object"] for u in with_av.get("pipeline", [])
                                      for m in u.get("meshes", [])],
                        "not_found": [p for u in with_av.get("pipeline", [])
                                      for p in u.get("not_found", [])],
                        "place_error_m": with_av["place_error_m"],
                        "payload_collided_with_avoidance": with_av["payload_collided"],
                        "solve_us_p50": with_av["solve_us_p50"],
                        "solve_us_p99": with_av["solve_us_p99"]})
        else:
            row.update({"collided_with_avoidance": None,
                        "min_clearance_m": without["min_clearance_m"],
                        "tracking_rmse_m": without["tracking_rmse_m"]})
        rows.append(row)
    n = len(rows)
    collided_without = sum(1 for r in rows if r["collided_without_avoidance"])
    summary: Dict[str, Any] = {"scenes": n, "controller": controller,
                               "collided_without_avoidance": collided_without,
                               "collided_without_fraction": round(collided_without / n, 3)}
    if controller == "core":
        collided_with = sum(1 for r in rows if r["collided_with_avoidance"])
        ratios = [_ratio(r.get("tracking_rmse_free_m"), r.get("tracking_rmse_free_without_m"))
                  for r in rows]
        ratios = [x for x in ratios if x is not None]
        diffs = [r["tracking_rmse_free_m"] - r["tracking_rmse_free_without_m"] for r in rows
                 if r.get("tracking_rmse_free_m") is not None
                 and r.get("tracking_rmse_free_without_m") is not None]
        summary.update({
            "collided_with_avoidance": collided_with,
            "tracking_free_ratio_max": max(ratios) if ratios else None,
            "tracking_free_diff_max_m": round(max(diffs), 5) if diffs else None,
            "goal_no_collision_with_avoidance": collided_with == 0,
            "goal_80pct_collide_without": collided_without >= 0.8 * n,
            "goal_tracking_free_within_10pct": bool(ratios) and max(ratios) <= 1.10,
        })
    else:
        summary["note"] = ("safe_teleop_core is not built: only the no-avoidance pinocchio DLS "
                           "baseline ran; collided_with_avoidance is null")
    return {"summary": summary, "scenes": rows}
