"""``safe-teleop bench pilot``: the pilot study on every seed of the declared range, the paper's
protocol.

For each scene of the declared evaluation set (``--pilot-set``: ``v1`` = ``SEED_RANGE`` 0-31,
the committed ``scenes/pick_place_<seed>.yaml``, frozen; ``v2`` = seeds 32-63 of generator
version 2, ``scenes/v2/`` (a development set since session 5: traced); ``v3`` = seeds 64-95
of generator version 2, ``scenes/v3/``, the evaluation set of session 5; a missing file or
one the generator marked ``failed`` counts as a failed scene on every goal):

1. **reactive, with avoidance**: the reactive operator (sim/scenes/reactive.py) drives the twin in
   closed loop with the C++ controller at 500 Hz, the speech through the real pipeline and the
   support surface as an obstacle; its commands are recorded;
2. **reactive recording, without avoidance**: those commands replayed open loop, the
   controller's avoidance off (the paper's replay);
3. **careless (scripted) path with / without avoidance**: the generator's fixed path replayed
   both ways (second table).

Per scene: collisions (robot vs every object but the picked ones, the table included) and
self-contacts (non-adjacent links, pybullet), min clearance, task success (every picked object
within 3 cm of its place), time halted or infeasible (controller status), time to finish vs the
careless path without avoidance, and THE tracking metric (sim/evaluation/metrics.py
``away_tracking``):
per arm RMSE over the instants where no obstacle is within d_i of that arm's reference
position, with avoidance / without. Summary: the declared goals (``GOALS``), met or not.
"""

import argparse
import time
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple

from safe_teleop import resources
from safe_teleop.errors import BadInput

NAME = "pilot"
HELP = ("the pilot study: reactive operator with avoidance, its commands replayed without, the "
        "careless path both ways, on every seed of the declared range")
SCENES_DIR = resources.scenes_dir()  # source tree or install space

# The evaluation set and goals, declared before the code that measures them (docs/sim.md, "The
# pilot study's evaluation set and goals"): every seed of this range, none dropped; a seed the
# generator cannot synthesize counts as a failed scene on every goal.
SEED_RANGE = range(0, 32)  # set "v1": the FROZEN set of sessions 1-3 (generator version 1)
# The evaluation sets: name -> (seeds, folder of the committed scenes, generator version).
# "v1" (the default, frozen: never edited, its figures stay reported) and "v2" (generator
# version 2, declared and committed in session 4 before any pilot run on it).
EVALUATION_SETS = {
    "v1": (SEED_RANGE, SCENES_DIR, 1),
    "v2": (range(32, 64), SCENES_DIR / "v2", 2),
    # "v3": generator version 2 again, declared and committed in session 5 before any code
    # change of that session: v2 was traced in session 4 (059, its one collision, studied), so
    # from session 5 on v2 is a development set (its re-score reported apart) and v3 measures.
    "v3": (range(64, 96), SCENES_DIR / "v3", 2),
}
# version 2's development seeds (tuning the checks): NOT an evaluation set, reported apart
DEVELOPMENT_SEEDS_V2 = range(100, 132)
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
    parser.add_argument("--pilot-set", choices=sorted(EVALUATION_SETS), default="v1",
                        help="the declared evaluation set: v1 = seeds 0-31 (generator v1, "
                        "frozen; default), v2 = seeds 32-63 (generator v2, scenes/v2; "
                        "development since session 5), v3 = seeds 64-95 (generator v2, "
                        "scenes/v3; the evaluation set of session 5)")
    parser.add_argument("--scenes", type=Path, default=None,
                        help="folder of the scene files pick_place_<seed>.yaml (default: the "
                        "repo's folder of the set)")
    parser.add_argument("--pilot-seeds", default=None,
                        help="comma-separated seeds or a range A-B (default: the set's "
                        "declared range, v1 %d-%d, v2 %d-%d, v3 %d-%d)" % (
                            SEED_RANGE[0], SEED_RANGE[-1], EVALUATION_SETS["v2"][0][0],
                            EVALUATION_SETS["v2"][0][-1], EVALUATION_SETS["v3"][0][0],
                            EVALUATION_SETS["v3"][0][-1]))
    parser.add_argument("--pilot-limit", type=int, default=0,
                        help="only the first N seeds (0: all; a smoke test, not the study)")
    parser.add_argument("--pilot-controller", choices=("auto", "core"), default="auto",
                        help="controller of the runs (the C++ core; auto: core when built)")
    parser.add_argument("--pilot-jobs", type=int, default=1,
                        help="scenes run in this many processes at once")
    parser.add_argument("--pilot-rows", type=Path, default=None,
                        help="append each scene's row to this JSON-lines file as it finishes")
    parser.add_argument("--pilot-from-rows", type=Path, default=None,
                        help="no runs: the summary of the rows in this JSON-lines file; a seed "
                        "of the range without a row counts as failed ('not run')")
    parser.add_argument("--pilot-record-every", type=int, default=None,
                        help="measure every n-th 500 Hz step (default: sim.yaml "
                        "replay.record_every)")
    parser.add_argument("--pilot-write-scenes", type=Path, default=None,
                        help="also write each scene with the reactive operator's recorded "
                        "commands as its operator block into this folder")


def parse_seeds(text: Optional[str], declared: Optional[range] = None) -> List[int]:
    """"3", "0,4,7" or "0-31" -> seeds (BadInput for anything else); None: ``declared``
    (default the v1 set's range)."""
    if text is None:
        return list(SEED_RANGE if declared is None else declared)
    seeds: List[int] = []
    try:
        for part in text.split(","):
            if "-" in part.strip()[1:]:
                a, b = part.split("-", 1)
                seeds += list(range(int(a), int(b) + 1))
            else:
                seeds.append(int(part))
    except ValueError as exc:
        raise BadInput("--pilot-seeds: expected seeds like 0,4,7 or 0-31, got %r" % text) \
            from exc
    if not seeds or min(seeds) < 0:
        raise BadInput("--pilot-seeds: expected non-negative seeds, got %r" % text)
    return seeds


def _collided(result: Dict[str, Any]) -> bool:
    """A collision as the goals count it: an object (the table included) or a self-contact."""
    return bool(result["collided"] or result["self_collided"])


def _bystanders(result: Dict[str, Any]) -> Optional[Dict[str, Any]]:
    """The bystander layer of a run with avoidance, short: backend, ids, events."""
    b = result.get("bystanders")
    if not b:
        return None
    return {"grounding": b.get("grounding"), "ids": b.get("ids"), "d_safety_m": b.get("d_safety_m"),
            "excluded_capsules": b.get("excluded_capsules"), "events": b.get("events"),
            "mesh_errors": b.get("mesh_errors")}


def _run_keys(result: Dict[str, Any], prefix: str) -> Dict[str, Any]:
    keys = ("collided", "objects_hit", "self_collided", "self_contacts", "self_collided_hull",
            "self_contacts_hull_only",
            "self_contact_depth_max_m", "min_clearance_m", "min_clearance_object",
            "tracking_rmse_m", "task_success", "place_error_m", "time_to_finish_s",
            "duration_s", "time_not_ok_s", "controller_status", "payload_collided", "wall_s")
    return {prefix + k: result.get(k) for k in keys}


def run_scene(path: Path, seed: int, controller: str,
              write_dir: Optional[Path] = None,
              record_every: Optional[int] = None,
              version: Optional[int] = None) -> Dict[str, Any]:
    """The four runs of one scene and its row (a failed row when the scene cannot run, or
    when ``version`` is given and the scene is not of that generator version)."""
    from safe_teleop import controller as ctl
    from safe_teleop.sim.config import load_sim_config
    from safe_teleop.sim.evaluation.metrics import away_tracking
    from safe_teleop.sim.evaluation.replay import run_replay
    from safe_teleop.sim.scenes.reactive import ReactiveOperator
    from safe_teleop.sim.scenes.scene import load_scene, save_scene

    name = "pick_place_%03d" % seed
    row: Dict[str, Any] = {"name": name, "seed": seed, "failed": None}
    try:
        scene = load_scene(path)
        row.update({"kind": scene.meta.get("kind"), "language": scene.meta.get("language"),
                    "named": scene.meta.get("named")})
        row["generator_version"] = int(scene.meta.get("generator_version", 1))
        if scene.failed:
            raise BadInput("the generator could not synthesize it: %s" % scene.failed)
        if version is not None and row["generator_version"] != version:
            raise BadInput("a generator version %d scene in a version %d set"
                           % (row["generator_version"], version))
        params = load_sim_config().replay
        params.controller = controller
        params.rate_hz = CONTROL_RATE_HZ
        if record_every:
            params.record_every = int(record_every)
        source = ReactiveOperator(scene, seed=seed)
        reactive, m_reactive, _ = run_replay(scene, avoidance=True, params=params,
                                             source=source)
        recording = source.recorded()
        replayed, m_replayed, _ = run_replay(scene, avoidance=False, params=params,
                                             operator=recording)
        scripted = scene.scripted_operator or scene.operator
        careless, m_careless, _ = run_replay(scene, avoidance=True, params=params,
                                             operator=scripted)
        careless_wo, m_careless_wo, _ = run_replay(scene, avoidance=False, params=params,
                                                   operator=scripted)
    except BadInput as exc:
        row["failed"] = str(exc)
        return row
    d_i = float(ctl.load_params().d_influence_m)
    track = away_tracking(m_reactive, m_replayed, d_i)
    track_careless = away_tracking(m_careless, m_careless_wo, d_i)
    t_ref = careless_wo.get("time_to_finish_s")
    t_done = reactive.get("time_to_finish_s")
    row.update({
        "rate_hz": reactive["rate_hz"],
        # the goals' columns (names kept): the reactive run and its recording replayed
        "collided_with_avoidance": _collided(reactive),
        "collided_without_avoidance": _collided(replayed),
        "min_clearance_m": reactive["min_clearance_m"],
        "tracking_rmse_m": reactive["tracking_rmse_m"],
        "task_success": bool(reactive["task_success"]),
        "time_not_ok_s": reactive["time_not_ok_s"],
        "time_to_finish_s": t_done,
        "time_to_finish_careless_without_s": t_ref,
        "finish_time_ratio": (round(t_done / t_ref, 3) if t_done is not None and t_ref
                              else None),
        "tracking_ratio": track["ratio"],
        "tracking_away": {k: v for k, v in track.items()},
        "operator": reactive.get("operator"),
        "obstacles": [m["object"] for u in reactive.get("pipeline", [])
                      for m in u.get("meshes", [])],
        "not_found": [x for u in reactive.get("pipeline", []) for x in u.get("not_found", [])],
        "support_surface": reactive.get("support_surface"),
        # the bystander layer of the reactive run (ids, backend, what was dropped / released)
        "bystanders": _bystanders(reactive), "careless_bystanders": _bystanders(careless),
        "solve_us_p50": reactive["solve_us_p50"], "solve_us_p99": reactive["solve_us_p99"],
        # the careless (scripted) path, both ways: the second table
        "careless_collided_with_avoidance": _collided(careless),
        "careless_collided_without_avoidance": _collided(careless_wo),
        "careless_task_success_with_avoidance": bool(careless["task_success"]),
        "careless_tracking_ratio": track_careless["ratio"],
        "careless_tracking_away": track_careless,
    })
    row.update(_run_keys(reactive, "reactive_"))
    row.update(_run_keys(replayed, "reactive_replayed_without_"))
    row.update(_run_keys(careless, "careless_with_"))
    row.update(_run_keys(careless_wo, "careless_without_"))
    committed = scene.operator
    diffs = []
    for side in ("left", "right"):
        a, b = recording.track(side), committed.track(side)
        if len(a) == len(b):
            diffs += [max(abs(x - y) for x, y in zip(wa.pose[:3], wb.pose[:3]))
                      for wa, wb in zip(a, b)]
        else:
            diffs.append(float("inf"))
    row["recording_vs_committed_max_m"] = (round(max(diffs), 5) if diffs and
                                           max(diffs) < float("inf") else None)
    if write_dir is not None:
        scene.operator = recording
        scene.meta["reactive"] = {k: v for k, v in (reactive.get("operator") or {}).items()
                                  if k != "reactions"}
        save_scene(scene, Path(write_dir) / path.name)
    return row


def _scene_job(job: Tuple[str, int, str, Optional[str], Optional[int], Optional[int]]
               ) -> Dict[str, Any]:
    path, seed, controller, write_dir, record_every, version = job
    started = time.perf_counter()
    try:
        row = run_scene(Path(path), seed, controller, Path(write_dir) if write_dir else None,
                        record_every, version)
    except Exception as exc:  # a crash of one scene is that scene's failure, not the bench's
        row = {"name": "pick_place_%03d" % seed, "seed": seed,
               "failed": "crashed: %s: %s" % (type(exc).__name__, exc)}
    row["scene_wall_s"] = round(time.perf_counter() - started, 1)
    return row


def _frac(n: int, d: int) -> Optional[float]:
    return round(n / d, 3) if d else None


def by_kind(rows: List[Dict[str, Any]]) -> Dict[str, Dict[str, Any]]:
    """The goals' counts per scene kind (the kind of a row without one: the generator's
    ``KIND_CYCLE[seed % 8]``); a failed or not-run scene counts in ``scenes`` and ``failed``
    and fails every goal."""
    from safe_teleop.sim.scenes.generator import KIND_CYCLE

    out: Dict[str, Dict[str, Any]] = {}
    for r in rows:
        kind = r.get("kind") or KIND_CYCLE[r["seed"] % len(KIND_CYCLE)]
        k = out.setdefault(kind, {"scenes": 0, "failed": 0, "collided_with_avoidance": 0,
                                  "reactive_collided_with_avoidance": 0,
                                  "careless_collided_with_avoidance": 0,
                                  "self_collided_with_avoidance": 0,
                                  "furniture_hit_with_avoidance": 0,
                                  "reactive_replayed_without_collided": 0,
                                  "task_success": 0, "timed_out": 0})
        k["scenes"] += 1
        if r.get("failed"):
            k["failed"] += 1
            continue
        k["collided_with_avoidance"] += int(bool(r["collided_with_avoidance"]
                                                 or r["careless_collided_with_avoidance"]))
        k["reactive_collided_with_avoidance"] += int(bool(r["collided_with_avoidance"]))
        k["careless_collided_with_avoidance"] += int(bool(
            r["careless_collided_with_avoidance"]))
        k["self_collided_with_avoidance"] += int(bool(r.get("reactive_self_collided")
                                                      or r.get("careless_with_self_collided")))
        k["furniture_hit_with_avoidance"] += int(any(
            o in ("table", "shelf", "shelf_top", "shelf_back")
            for o in (r.get("reactive_objects_hit") or [])
            + (r.get("careless_with_objects_hit") or [])))
        k["reactive_replayed_without_collided"] += int(bool(r["collided_without_avoidance"]))
        k["task_success"] += int(bool(r["task_success"]))
        k["timed_out"] += int(bool((r.get("operator") or {}).get("timed_out")))
    return out


def run(args: argparse.Namespace) -> Dict[str, Any]:
    from safe_teleop.sim.evaluation.replay import core_available

    set_name = getattr(args, "pilot_set", None) or "v1"
    if set_name not in EVALUATION_SETS:
        raise BadInput("--pilot-set must be one of %s, got %r" % (sorted(EVALUATION_SETS),
                                                                  set_name))
    declared, set_folder, version = EVALUATION_SETS[set_name]
    seeds = parse_seeds(getattr(args, "pilot_seeds", None), declared)
    if args.pilot_limit and args.pilot_limit > 0:
        seeds = seeds[:args.pilot_limit]
    controller = args.pilot_controller
    if controller == "auto":
        controller = "core" if core_available() else None
    if controller is None:
        raise BadInput("bench pilot needs the C++ controller (safe_teleop_core): run "
                       "scripts/setup.sh")
    folder = Path(args.scenes) if getattr(args, "scenes", None) is not None else set_folder
    write_dir = getattr(args, "pilot_write_scenes", None)
    record_every = getattr(args, "pilot_record_every", None)
    jobs = [(str(folder / ("pick_place_%03d.yaml" % s)), s, controller,
             str(write_dir) if write_dir else None, record_every, version) for s in seeds]
    started = time.perf_counter()
    from_rows = getattr(args, "pilot_from_rows", None)
    rows_file = getattr(args, "pilot_rows", None)
    if from_rows is not None:
        import json

        done = {}
        for line in Path(from_rows).read_text().splitlines():
            if line.strip():
                row = json.loads(line)
                done[row["seed"]] = row
        rows = [done.get(s, {"name": "pick_place_%03d" % s, "seed": s,
                             "failed": "not run (no row in %s)" % from_rows}) for s in seeds]
    else:
        rows = []
        n_jobs = max(1, int(getattr(args, "pilot_jobs", 1) or 1))

        def keep(row: Dict[str, Any]) -> None:
            rows.append(row)
            if rows_file is not None:
                import json

                with open(rows_file, "a") as out:
                    out.write(json.dumps(row) + "\n")

        if n_jobs > 1:
            import multiprocessing

            with multiprocessing.get_context("spawn").Pool(n_jobs) as pool:
                for row in pool.imap(_scene_job, jobs, chunksize=1):  # seed order
                    keep(row)
        else:
            for job in jobs:
                keep(_scene_job(job))
        rows.sort(key=lambda r: seeds.index(r["seed"]))
    extra = sorted(p.name for p in folder.glob("*.yaml")
                   if p.name not in {Path(j[0]).name for j in jobs}) if folder.is_dir() else []
    n = len(rows)
    ok = [r for r in rows if not r["failed"]]
    coll_with = sum(1 for r in ok if r["collided_with_avoidance"]
                    or r["careless_collided_with_avoidance"])
    replay_collide = sum(1 for r in ok if r["collided_without_avoidance"])
    success = sum(1 for r in ok if r["task_success"])
    summary: Dict[str, Any] = {
        "scenes": n, "seeds": [seeds[0], seeds[-1]] if seeds else None,
        "set": set_name, "generator_version": version, "scenes_folder": str(folder),
        "declared_range": [declared[0], declared[-1]],
        "full_range": seeds == list(declared),
        "failed_scenes": [{"name": r["name"], "reason": r["failed"]} for r in rows
                          if r["failed"]],
        "other_files_in_folder": extra,
        "controller": controller, "rate_hz": CONTROL_RATE_HZ,
        "rates_seen_hz": sorted({r["rate_hz"] for r in ok}),
        "record_every": record_every,
        "goals": GOALS,
        # goal 1: every scene, reactive runs and careless replays alike (a failed scene fails)
        "collided_with_avoidance_scenes": coll_with,
        "reactive_collided_with_avoidance": sum(1 for r in ok if r["collided_with_avoidance"]),
        "careless_collided_with_avoidance": sum(1 for r in ok
                                                if r["careless_collided_with_avoidance"]),
        "self_collided_with_avoidance": sum(1 for r in ok if r["reactive_self_collided"]
                                            or r["careless_with_self_collided"]),
        # the same on pybullet's convex hulls alone (the figure before the true-mesh check)
        "self_collided_hull_with_avoidance": sum(
            1 for r in ok if r.get("reactive_self_collided_hull")
            or r.get("careless_with_self_collided_hull")),
        "table_hit_with_avoidance": sum(1 for r in ok if any(
            o in ("table", "shelf", "shelf_top", "shelf_back")
            for o in (r["reactive_objects_hit"] or []) + (r["careless_with_objects_hit"] or []))),
        "goal_no_collision_with_avoidance": coll_with == 0 and len(ok) == n,
        # goal 2
        "reactive_replayed_without_collided": replay_collide,
        "reactive_replayed_without_collided_fraction": _frac(replay_collide, n),
        "goal_reactive_replayed_without_collide_80pct": replay_collide >= 0.8 * n,
        # goal 3
        "task_success": success, "task_success_fraction": _frac(success, n),
        "goal_task_success_90pct": success >= 0.9 * n,
        # goal 4 (reported, no threshold)
        "tracking_ratio_by_scene": {r["name"]: r.get("tracking_ratio") for r in rows},
        "careless_tracking_ratio_by_scene": {r["name"]: r.get("careless_tracking_ratio")
                                             for r in rows},
        # the careless table
        "careless_collided_without_avoidance": sum(1 for r in ok
                                                   if r["careless_collided_without_avoidance"]),
        "careless_task_success_with_avoidance": sum(
            1 for r in ok if r["careless_task_success_with_avoidance"]),
        "time_not_ok_s_total": round(sum(r["time_not_ok_s"] or 0.0 for r in ok), 3),
        "finish_time_ratio_by_scene": {r["name"]: r.get("finish_time_ratio") for r in rows},
        "by_kind": by_kind(rows),
        "wall_s": round(time.perf_counter() - started, 1),
    }
    if not summary["full_range"]:
        summary["note"] = ("a subset of the declared range (smoke test): the goals are those of "
                           "this subset, not the study's")
    return {"summary": summary, "scenes": rows}
