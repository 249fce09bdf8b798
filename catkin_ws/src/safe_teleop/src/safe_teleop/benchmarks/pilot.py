"""``safe-teleop bench pilot``: the pilot-study replay on every committed scene, both ways.

For each scene in ``catkin_ws/src/safe_teleop/scenes`` (or ``--scenes``): replay with avoidance
(the C++ controller + speech -> parser -> oracle grounding -> mesher) and without (the same
controller with avoidance off; the pinocchio DLS baseline when the C++ module is not built,
in which case the avoidance column is null). Prints per scene: collided with/without, min
clearance (m) and tracking RMSE (m) of each run, and the summary against the goals: no collision
with avoidance, >= 80% of scenes colliding without, tracking error away from obstacles within 10%
of the run without avoidance.

"Away from obstacles", two definitions side by side (docs/sim.md):

* ``tracking_away_*`` (the goal's meaning, ``sim.metrics.away_mask``): the instants at which the
  run WITH avoidance is itself away: its links and the reference pose (the run without
  avoidance) are >= d_i (the controller's influence distance) from every named obstacle, no
  obstacle pair is in the controller's QP, and no velocity-damping constraint (self or obstacle)
  has been tight for ``away_settle_s`` (sim.yaml); also swept over ``AWAY_SETTLE_SWEEP_S``.
* ``tracking_rmse_free_*`` (older, kept for comparison): the instants at which the run without
  avoidance keeps every named obstacle >= 0.10 m away, whatever the run with avoidance does
  there (its hand may still be held behind a blocker).

Both runs' tracking errors are compared at the same instants.
"""

import argparse
import math
from pathlib import Path
from typing import Any, Dict, List, Optional

from safe_teleop.errors import BadInput

NAME = "pilot"
HELP = "replay every repo scene with and without avoidance; collisions, clearance, tracking"
SCENES_DIR = Path(__file__).resolve().parents[3] / "scenes"
AWAY_SETTLE_SWEEP_S = (0.0, 0.5, 1.0, 2.0)  # settling windows reported besides the configured one

# The evaluation set and goals, declared before the code that measures them (docs/sim.md, "The
# pilot study's evaluation set and goals"): every seed of this range, none dropped; a seed the
# generator cannot synthesize counts as a failed scene on every goal.
SEED_RANGE = range(0, 32)
CONTROL_RATE_HZ = 500.0  # the bridge's rate: every replay and reactive run steps at this
GOALS = {
    "no_collision_with_avoidance": "0 collisions with avoidance (self-contacts and the table "
                                   "included) on every scene, reactive runs and careless "
                                   "replays alike",
    "reactive_replayed_without_collide_80pct": "the reactive operator's recorded commands "
                                               "replayed without avoidance collide in >= 80% "
                                               "of the scenes",
    "task_success_90pct": "task success (every picked object within 3 cm of its place) of the "
                          "reactive runs with avoidance in >= 90% of the scenes",
    "tracking_ratio_reported": "per arm tracking RMSE over the instants where no obstacle is "
                               "within d_i of that arm's reference position, with / without "
                               "avoidance, reported per scene",
}
TASK_SUCCESS_M = 0.03  # a picked object within this of its place (m)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--scenes", type=Path, default=SCENES_DIR,
                        help="folder of scene YAML files (default: the repo's scenes)")
    parser.add_argument("--pilot-limit", type=int, default=0,
                        help="only the first N scenes (0: all)")
    parser.add_argument("--pilot-settle-s", type=float, default=None,
                        help="away-from-obstacles settling window after the last tight "
                        "constraint, s (default: sim.yaml replay.away_settle_s)")
    parser.add_argument("--pilot-controller", choices=("auto", "core", "ik_baseline"),
                        default="auto", help="controller of the runs (default: core when built)")


def _ratio(a: Optional[float], b: Optional[float]) -> Optional[float]:
    if a is None or b is None or b <= 0:
        return None
    return round(a / b, 3)


def run(args: argparse.Namespace) -> Dict[str, Any]:
    from safe_teleop.replay import ReplayParams, core_available, run_replay
    from safe_teleop.sim.config import load_sim_config
    from safe_teleop.sim.metrics import (
        paired_away_tracking,
        paired_away_tracking_per_arm,
        paired_free_tracking,
    )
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
    params = load_sim_config().replay
    params.controller = controller
    if args.pilot_settle_s is not None:
        params.away_settle_s = float(args.pilot_settle_s)
    params = ReplayParams(**vars(params)).validate()
    settle = params.away_settle_s
    sweep = sorted(set(AWAY_SETTLE_SWEEP_S) | {settle})
    pooled: Dict[float, Dict[str, List[float]]] = {s: {"with": [], "without": []} for s in sweep}
    pooled_arm: Dict[str, Dict[str, List[float]]] = {
        v: {"with": [], "without": []} for v in ("arm", "arm_local")}
    d_i: Optional[float] = None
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
            if d_i is None:
                from safe_teleop import controller as ctl

                d_i = float(ctl.load_params().d_influence_m)
            away = {}
            for s in sweep:
                away[s] = paired_away_tracking(without_metrics, with_metrics, d_i, s)
                pooled[s]["with"].extend(away[s]["errors_with"])
                pooled[s]["without"].extend(away[s]["errors_without"])
            main = away[settle]
            for variant in ("arm", "arm_local"):
                arm = paired_away_tracking_per_arm(without_metrics, with_metrics, d_i, settle,
                                                   local=variant == "arm_local")
                pooled_arm[variant]["with"].extend(arm["errors_with"])
                pooled_arm[variant]["without"].extend(arm["errors_without"])
                row.update({"tracking_away_%s_rmse_m" % variant: arm["with_m"],
                            "tracking_away_%s_rmse_without_m" % variant: arm["without_m"],
                            "tracking_away_%s_ratio" % variant: arm["ratio"],
                            "tracking_away_%s_samples" % variant: arm["samples"]})
            row.update({"tracking_away_rmse_m": main["with_m"],
                        "tracking_away_rmse_without_m": main["without_m"],
                        "tracking_away_ratio": main["ratio"],
                        "tracking_away_diff_m": main["diff_m"],
                        "tracking_away_max_m": main["with_max_m"],
                        "tracking_away_instants": main["instants"],
                        "tracking_away_fraction": round(main["instants"]
                                                        / max(1, main["instants_total"]), 3),
                        "tracking_away_ratio_by_settle_s": {
                            "%.1f" % s: away[s]["ratio"] for s in sweep},
                        "tracking_away_instants_by_settle_s": {
                            "%.1f" % s: away[s]["instants"] for s in sweep}})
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
        away_ratios = [r["tracking_away_ratio"] for r in rows
                       if r.get("tracking_away_ratio") is not None]
        by_settle = {}
        for s in sweep:
            ratios_s = [r["tracking_away_ratio_by_settle_s"]["%.1f" % s] for r in rows]
            ratios_s = [x for x in ratios_s if x is not None]
            w, wo = _rms_list(pooled[s]["with"]), _rms_list(pooled[s]["without"])
            by_settle["%.1f" % s] = {
                "ratio_max": max(ratios_s) if ratios_s else None,
                "scenes_within_10pct": sum(1 for x in ratios_s if x <= 1.10),
                "scenes_with_instants": len(ratios_s),
                "pooled_rmse_m": w, "pooled_rmse_without_m": wo,
                "pooled_ratio": round(w / wo, 3) if w is not None and wo else None}
        for variant in ("arm", "arm_local"):
            key = "tracking_away_%s_ratio" % variant
            arm_ratios = [r[key] for r in rows if r.get(key) is not None]
            w = _rms_list(pooled_arm[variant]["with"])
            wo = _rms_list(pooled_arm[variant]["without"])
            summary.update({
                "tracking_away_%s_ratio_max" % variant: max(arm_ratios) if arm_ratios else None,
                "tracking_away_%s_scenes_within_10pct" % variant:
                    sum(1 for x in arm_ratios if x <= 1.10),
                "tracking_away_%s_scenes_with_samples" % variant: len(arm_ratios),
                "tracking_away_%s_pooled_ratio" % variant:
                    round(w / wo, 3) if w is not None and wo else None,
                "goal_tracking_away_%s_within_10pct" % variant:
                    bool(arm_ratios) and max(arm_ratios) <= 1.10,
            })
        summary.update({
            "definitions": {
                "tracking_away": "instants where the run WITH avoidance and the reference pose "
                                 "(run without) keep every link >= d_i = %.3f m from every "
                                 "named obstacle, no obstacle pair in the QP, and no velocity-"
                                 "damping constraint tight for the last %.2f s" % (d_i or 0.0,
                                                                                   settle),
                "tracking_away_arm": "per arm: that arm's error at the instants where its own "
                                     "links (both runs) are >= d_i from every named obstacle, "
                                     "no obstacle pair of its or the body's capsules is in the "
                                     "QP and no velocity-damping pair anywhere was tight for "
                                     "the last %.2f s (the other arm may be near an obstacle, "
                                     "its constraints not binding)" % settle,
                "tracking_away_arm_local": "as tracking_away_arm, but only pairs touching that "
                                           "arm's or the body's capsules count as tight (the "
                                           "other arm may be held by a tight constraint: "
                                           "shows the coupling through the torso)",
                "tracking_free (old)": "instants where the run WITHOUT avoidance keeps every "
                                       "named obstacle >= 0.10 m from the robot"},
            "away_settle_s": settle,
            "tracking_away_ratio_max": max(away_ratios) if away_ratios else None,
            "tracking_away_scenes_within_10pct": sum(1 for x in away_ratios if x <= 1.10),
            "tracking_away_scenes_with_instants": len(away_ratios),
            "tracking_away_pooled_ratio": by_settle["%.1f" % settle]["pooled_ratio"],
            "tracking_away_by_settle_s": by_settle,
            "goal_tracking_away_within_10pct": bool(away_ratios) and max(away_ratios) <= 1.10,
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


def _rms_list(values: List[float]) -> Optional[float]:
    if not values:
        return None
    return round(math.sqrt(sum(v * v for v in values) / len(values)), 6)
