"""Lockstep replay of a scene: operator references -> controller -> twin, measured.

``replay_scene(scene, avoidance=...)`` builds the twin, feeds the operator's references to a
controller step by step at the bridge's rate (``ReplayParams.rate_hz``, 500 Hz; the operator's
waypoints, recorded at ``operator.rate_hz``, are interpolated), applies the commanded joint
positions to the twin and records clearance, contacts, self-contacts, the controller status,
the task's outcome and tracking error (sim/evaluation/metrics.py) every ``record_every``
steps. Everything runs in one process, in lockstep, so a replay is deterministic.

The references come from a *source*: ``TrackSource`` (a scene's recorded or scripted operator
block, open loop) or the reactive operator (``sim/scenes/reactive.py``, closed loop on the twin).

Controllers:

* ``core``: the project's whole-body QP (C++, ``safe_teleop_core.Controller``) with the
  obstacles from the real pipeline (``sim/evaluation/pipeline.py``: speech text (or wav -> ASR) ->
  parser -> oracle grounding on the twin's camera -> mesher -> ``Controller.set_obstacle``),
  or none with ``avoidance=False`` (the controller's avoidance switched off);
* ``ik_baseline``: NO-AVOIDANCE BASELINE, straight pinocchio DLS tracking (sim/twin/ik_baseline.py);
  used when the C++ module is not built, and by the tests.
"""

import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.sim.evaluation.metrics import RunMetrics, note_constraints
from safe_teleop.sim.scenes.scene import OperatorSpec, Reference, Scene, reference_at
from safe_teleop.sim.twin.ik_baseline import DLSBaseline, PinocchioKinematics
from safe_teleop.sim.twin.robot import Twin, TwinParams

CONTROLLERS = ("auto", "core", "ik_baseline")
SIDES = ("left", "right")
TASK_SUCCESS_M = 0.03  # a picked object this close to its place (and released) is placed, m


@dataclass
class ReplayParams:
    """Replay settings (config/sim.yaml, section replay)."""

    settle_s: float = 0.5  # extra time after the operator's last waypoint, s
    controller: str = "auto"  # auto | core | ik_baseline
    record_every: int = 5  # measure every n-th control step (5 at 500 Hz: 100 Hz)
    rate_hz: float = 500.0  # control rate: the controller steps at the bridge's rate, Hz
    # with avoidance: the support plane from the head cloud becomes the obstacle
    # "support_surface" (meshing/support_surface.py); "you may touch the table" removes it
    support_surface: bool = True
    # ... and a shelf's board and back panel over and behind it ("support_board",
    # "support_back"), support-like, switched with it
    furniture: bool = True
    # with avoidance: the bystander layer (docs/sim.md "The bystander layer"): every object the
    # grounding backend segments at the start, named or not, is an obstacle "bystander_<k>"
    # with its own small safety distance (m), for every capsule but bystander_exclude (fnmatch
    # on capsule names; default none); the one a hand's reference reaches for is released for
    # that hand's capsule, the one it closes on is dropped, a named one when its hull arrives
    bystanders: bool = True
    bystander_d_safety_m: float = 0.01
    bystander_exclude: List[str] = field(default_factory=list)
    # "away from obstacles" (bench pilot): time after the last tight velocity-damping
    # constraint before an instant counts, s
    away_settle_s: float = 1.0

    def validate(self) -> "ReplayParams":
        if self.controller not in CONTROLLERS:
            raise BadInput("replay controller must be one of %s, got %r"
                           % (", ".join(CONTROLLERS), self.controller))
        if not self.settle_s >= 0:
            raise BadInput("replay settle_s must be >= 0, got %r" % self.settle_s)
        if not (isinstance(self.away_settle_s, (int, float)) and self.away_settle_s >= 0):
            raise BadInput("replay away_settle_s must be >= 0, got %r" % (self.away_settle_s,))
        if not (isinstance(self.bystander_d_safety_m, (int, float))
                and math.isfinite(self.bystander_d_safety_m) and self.bystander_d_safety_m >= 0):
            raise BadInput("replay bystander_d_safety_m must be a number >= 0, got %r"
                           % (self.bystander_d_safety_m,))
        if not (isinstance(self.bystander_exclude, list)
                and all(isinstance(x, str) and x for x in self.bystander_exclude)):
            raise BadInput("replay bystander_exclude must be a list of capsule name patterns, "
                           "got %r" % (self.bystander_exclude,))
        for key in ("support_surface", "furniture", "bystanders"):
            if not isinstance(getattr(self, key), bool):
                raise BadInput("replay %s must be true or false, got %r"
                               % (key, getattr(self, key)))
        if int(self.record_every) < 1:
            raise BadInput("replay record_every must be >= 1, got %r" % self.record_every)
        if not (isinstance(self.rate_hz, (int, float)) and math.isfinite(self.rate_hz)
                and self.rate_hz > 0):
            raise BadInput("replay rate_hz must be a positive number, got %r" % (self.rate_hz,))
        return self


class TrackSource:
    """An operator block replayed open loop: both arms' waypoints, interpolated (linear
    position, slerped orientation, finite-difference feedforward)."""

    name = "recorded"

    def __init__(self, operator: OperatorSpec, settle_s: float = 0.0) -> None:
        self.operator = operator
        self.frames = dict(operator.frames)
        self.times = {side: np.array([w.t for w in operator.track(side)]) for side in SIDES}
        self.end_s = operator.duration() + settle_s

    def observe(self, t: float, twin: Twin, adapter: Any) -> None:
        """An open-loop source does not look."""

    def references(self, t: float) -> Dict[str, Optional[Reference]]:
        return {side: reference_at(self.operator.track(side), t, self.times[side])
                for side in SIDES}

    def finished(self, t: float) -> bool:
        return t >= self.end_s - 1e-9


def core_available() -> bool:
    """True when the C++ controller's pybind module can be imported."""
    try:
        import safe_teleop_core  # noqa: F401
    except ImportError:
        return False
    return hasattr(safe_teleop_core, "Controller")


class BaselineAdapter:
    """NO-AVOIDANCE BASELINE (pinocchio DLS) behind the replay's controller interface."""

    name = "ik_baseline"

    def __init__(self, scene: Scene, twin: Twin) -> None:
        limits = {n: (j.lower, j.upper, j.velocity) for n, j in twin.joints.items()}
        self.ik = DLSBaseline(PinocchioKinematics(scene.robot.model), scene.robot.base,
                              scene.operator.frames, limits)
        self.twin = twin

    def set_obstacles(self, obstacles: Dict[str, Any]) -> None:
        """The baseline ignores obstacles (that is the point of it)."""

    def step(self, references: Dict[str, Optional[Reference]], dt: float) -> Dict[str, float]:
        return self.ik.step(dict(self.twin.positions), references, dt)

    def solve_us(self) -> Optional[float]:
        return None


def make_adapter(name: str, scene: Scene, twin: Twin, avoidance: bool) -> Any:
    """The controller adapter ``name`` (auto: core when built, else the baseline)."""
    if name == "auto":
        name = "core" if core_available() else "ik_baseline"
    if name == "ik_baseline":
        if avoidance:
            raise BadInput("the ik_baseline controller has no avoidance: use --no-avoidance, or "
                           "build the C++ core (scripts/setup.sh) for the avoiding controller")
        return BaselineAdapter(scene, twin)
    if not core_available():
        raise BadInput("safe_teleop_core (the C++ controller) is not built: run scripts/setup.sh")
    from safe_teleop.sim.evaluation.core_adapter import CoreAdapter

    return CoreAdapter(scene, twin, avoidance)


def references_at(scene: Scene, t: float) -> Dict[str, Optional[Reference]]:
    """Both arms' operator references at time ``t`` (s)."""
    return {side: reference_at(scene.operator.track(side), t) for side in SIDES}


def obstacle_names(scene: Scene) -> List[str]:
    """The objects a collision is counted against: all but the ones the task picks."""
    picked = scene.picked()
    return [o.name for o in scene.objects if o.name not in picked]


def add_support_surface(adapter: Any, twin: Twin, furniture: bool = True) -> Dict[str, Any]:
    """Detect the support plane in the twin's head cloud and give it to the controller as the
    obstacle ``support_surface``, and (``furniture``) a shelf's board and back panel over and
    behind it as ``support_board`` / ``support_back`` (meshing/support_surface.py), each with
    its own safety distance; returns a report (height, inliers, the furniture, or why not)."""
    from safe_teleop.meshing.support_surface import (
        SUPPORT_ID,
        detect_furniture,
        detect_support,
        support_mesh,
    )
    from safe_teleop.sim.twin.camera import Camera

    controller = getattr(adapter, "controller", None)
    if controller is None:
        return {"skipped": "controller has no obstacles"}
    frame = Camera(twin).render()
    cloud = frame.cloud.reshape(-1, 3).astype(float)
    cloud = cloud[np.all(np.isfinite(cloud), axis=1)]
    world = cloud @ frame.T_world_camera[:3, :3].T + frame.T_world_camera[:3, 3]
    surface = detect_support(world, base_xy_yaw=twin.base)
    if surface is None:
        return {"skipped": "no support plane in the head cloud"}
    vertices, triangles = support_mesh(surface)
    # its own, smaller safety distance (bridge.yaml node.obstacle_d_safety_m, as the bridge)
    own = getattr(adapter, "obstacle_d_safety", {})
    d_safety = own.get(SUPPORT_ID)
    controller.set_obstacle(SUPPORT_ID, vertices, triangles, d_safety)
    report: Dict[str, Any] = {"id": SUPPORT_ID, "height_m": round(surface.height_m, 4),
                              "inliers": surface.inliers, "vertices": int(len(vertices)),
                              "d_safety_m": d_safety}
    if furniture:
        parts = detect_furniture(world, surface, base_xy_yaw=twin.base)
        report["furniture"] = {}
        for part, (V, F) in parts.items():
            controller.set_obstacle(part, V, F, own.get(part, d_safety))
            report["furniture"][part] = {
                "min": [round(float(v), 3) for v in V.min(axis=0)],
                "max": [round(float(v), 3) for v in V.max(axis=0)],
                "d_safety_m": own.get(part, d_safety)}
    return report


def support_command(report: Dict[str, Any]) -> Optional[bool]:
    """What an utterance's parse says about the support surface: False ("you may touch the
    table": a table/shelf name disabled), True (enabled), None (not mentioned)."""
    from safe_teleop.meshing.support_surface import SUPPORT_NAMES

    if any(n in SUPPORT_NAMES for n in report.get("disable", [])):
        return False
    if any(n in SUPPORT_NAMES for n in report.get("enable", [])):
        return True
    return None


def task_outcome(scene: Scene, twin: Twin) -> Dict[str, Any]:
    """Where each picked object is vs its place (m), and whether a hand still holds it."""
    held = {name for name, _ in twin.held.values()}
    out = {}
    for task in scene.task.all():
        if task.pick is None or task.place is None:
            continue
        final, _ = twin.object_pose(task.pick)
        out[task.pick] = {"error_m": float(np.linalg.norm(final - np.array(task.place))),
                          "held": task.pick in held}
    return out


def run_replay(scene: Scene, avoidance: bool = True, params: Optional[ReplayParams] = None,
               twin_params: Optional[TwinParams] = None,
               capture_images: bool = False, source: Optional[Any] = None,
               operator: Optional[OperatorSpec] = None) -> Tuple[Dict[str, Any], RunMetrics,
                                                                Dict[str, np.ndarray]]:
    """One lockstep run: (result JSON, the per-step metrics, start images if asked).

    The references come from ``source`` (e.g. a reactive operator), else from ``operator`` (an
    operator block, default the scene's) replayed open loop."""
    prm = (params or ReplayParams()).validate()
    if scene.failed:
        raise BadInput("scene %s could not be synthesized: %s" % (scene.name, scene.failed))
    if source is None:
        op = operator if operator is not None else scene.operator
        if not (op.left or op.right):
            raise BadInput("scene %s has no operator block to replay" % scene.name)
        source = TrackSource(op, prm.settle_s)
    tw_params = twin_params or TwinParams(rate_hz=prm.rate_hz)
    started = time.perf_counter()
    images: Dict[str, np.ndarray] = {}
    from safe_teleop.sim.evaluation.report import overview_image

    with Twin(scene, tw_params) as twin:
        adapter = make_adapter(prm.controller, scene, twin, avoidance)
        if capture_images:
            from safe_teleop.sim.twin.camera import Camera

            images["scene"] = overview_image(twin)
            images["head_camera"] = Camera(twin).render().rgb
        pipeline_info: List[Dict[str, Any]] = []
        speech = list(scene.speech)
        from safe_teleop.sim.scenes.generator import blockers

        support: Optional[Dict[str, Any]] = None
        if avoidance and prm.support_surface and hasattr(adapter, "controller"):
            support = add_support_surface(adapter, twin, prm.furniture)
        bystanders: Optional[Dict[str, Any]] = None
        if avoidance and prm.bystanders and hasattr(adapter, "add_bystanders"):
            from safe_teleop.sim.scenes.layout import FURNITURE

            bystanders = adapter.add_bystanders(prm.bystander_d_safety_m,
                                                prm.bystander_exclude, FURNITURE)

        d_i = adapter.d_influence_m() if hasattr(adapter, "d_influence_m") else None
        metrics = RunMetrics(obstacles=obstacle_names(scene), named=blockers(scene),
                             reference_query_m=d_i if d_i else 0.15)
        dt = 1.0 / tw_params.rate_hz
        max_duration = getattr(source, "max_duration_s", None) or source.end_s
        max_steps = int(round(max_duration * tw_params.rate_hz)) + 1
        gripper_state: Dict[str, Optional[str]] = {side: None for side in SIDES}
        closest_state: Tuple[float, Optional[Dict[str, float]]] = (float("inf"), None)
        done_t: Optional[float] = None
        k = 0
        for k in range(max_steps + 1):
            t = k * dt
            while avoidance and speech and speech[0].t <= t + 1e-9:
                entry = speech.pop(0)
                if hasattr(adapter, "hear"):
                    report = adapter.hear(entry, twin)
                    wanted = support_command(report)
                    if wanted is not None and prm.support_surface:
                        from safe_teleop.meshing.support_surface import SUPPORT_IDS, SUPPORT_NAMES

                        for name in SUPPORT_NAMES:  # the table is the support surface, not a hull
                            if name in adapter.controller.obstacle_ids():
                                adapter.controller.remove_obstacle(name)
                        for name in SUPPORT_IDS:  # the surface and the shelf parts go together
                            if name in adapter.controller.obstacle_ids():
                                adapter.controller.remove_obstacle(name)
                        if wanted:
                            support = add_support_surface(adapter, twin, prm.furniture)
                        else:
                            support = {"removed_at_s": round(t, 3)}
                        report["support_surface"] = support
                    pipeline_info.append(report)
            source.observe(t, twin, adapter)
            refs = source.references(t)
            for side, ref in refs.items():
                if ref is not None and ref.gripper != gripper_state[side]:
                    twin.set_gripper(side, 1.0 if ref.gripper == "closed" else 0.0)
                    gripper_state[side] = ref.gripper
                    if ref.gripper == "closed" and getattr(adapter, "bystanders", None):
                        adapter.grasp(side, twin.link_pose("hand_%s_grasping_frame" % side)[0],
                                      t)
                if (ref is not None and ref.engaged and ref.gripper != "closed"
                        and getattr(adapter, "bystanders", None)):
                    adapter.reach(side, ref, t)
            last = source.finished(t) or k == max_steps
            if k % prm.record_every == 0 or last:
                sample = metrics.record(twin, t, source.frames,
                                        {s: (r.position if r is not None and r.engaged else None)
                                         for s, r in refs.items()})
                if capture_images and sample.clearance_m < closest_state[0]:
                    closest_state = (sample.clearance_m, dict(twin.positions))
                outcome = task_outcome(scene, twin)
                if done_t is None and outcome and all(
                        o["error_m"] <= TASK_SUCCESS_M and not o["held"]
                        for o in outcome.values()):
                    done_t = t
            if last:
                break
            command = adapter.step(refs, dt)
            solve = adapter.solve_us()
            if solve is not None:
                metrics.solve_us.append(solve)
            if hasattr(adapter, "constraints") and (k % prm.record_every == 0):
                note_constraints(metrics, adapter.constraints())
            last_result = getattr(adapter, "last_result", None)
            if last_result is not None and metrics.samples and k % prm.record_every == 0:
                metrics.samples[-1].status = str(last_result.status)  # for the report's plot
            twin.command_joints(command)
            twin.step(dt)
        outcome = task_outcome(scene, twin)
        if capture_images and closest_state[1] is not None:
            # the robot at its closest approach to an obstacle (a collision when < 0)
            twin.set_joint_positions(closest_state[1])
            images["closest_approach"] = overview_image(twin)
        excluded = list(twin.self_contact_excluded)
    result: Dict[str, Any] = {"scene": scene.name, "avoidance": bool(avoidance),
                              "controller": adapter.name, "source": source.name,
                              "rate_hz": tw_params.rate_hz,
                              "record_hz": round(tw_params.rate_hz / prm.record_every, 3)}
    result.update(metrics.summary())
    result["self_contact_excluded"] = [list(p) for p in excluded]
    if metrics.solve_us:
        result["solve_us_p50"] = round(float(np.percentile(metrics.solve_us, 50)), 1)
        result["solve_us_p99"] = round(float(np.percentile(metrics.solve_us, 99)), 1)
    else:
        result["solve_us_p50"] = None
        result["solve_us_p99"] = None
    # task outcome: where the picked objects ended (kinematic grasp, twin.attach_grasped)
    errors = [o["error_m"] for o in outcome.values()]
    result["place_error_m"] = round(max(errors), 4) if errors else None
    result["place_errors_m"] = {n: round(o["error_m"], 4) for n, o in outcome.items()}
    result["task_success"] = bool(outcome) and all(
        o["error_m"] <= TASK_SUCCESS_M and not o["held"] for o in outcome.values())
    result["time_to_finish_s"] = round(done_t, 3) if done_t is not None else None
    result["duration_s"] = round(k * dt, 3)
    if hasattr(adapter, "status_counts"):
        counts = adapter.status_counts()
        result["controller_status"] = counts
        result["time_not_ok_s"] = round(sum(v for s_, v in counts.items()
                                            if s_ not in ("ok", "idle")) * dt, 3)
    else:
        result["controller_status"] = None
        result["time_not_ok_s"] = None
    if hasattr(source, "report"):
        result["operator"] = source.report()
    if avoidance:
        result["pipeline"] = pipeline_info
        result["support_surface"] = support
        if bystanders is not None:
            bystanders["events"] = list(getattr(adapter, "bystander_events", []))
        result["bystanders"] = bystanders
    result["wall_s"] = round(time.perf_counter() - started, 2)
    return result, metrics, images


def replay_scene(scene: Scene, avoidance: bool = True, params: Optional[ReplayParams] = None,
                 twin_params: Optional[TwinParams] = None,
                 report_dir: Optional[Path] = None) -> Dict[str, Any]:
    """Replay ``scene`` in lockstep; the replay JSON (docs/architecture.md, plus a few diagnostics).

    With ``report_dir`` the scene is also replayed the other way (avoidance off when it was on,
    and on when it was off and the core is built) and a report comparing both is written.
    """
    result, metrics, images = run_replay(scene, avoidance, params, twin_params,
                                         capture_images=report_dir is not None)
    if report_dir is None:
        return result
    from safe_teleop.sim.evaluation.report import write_report

    label = "with avoidance" if avoidance else "without avoidance"
    runs = {label: metrics}
    results = {label: result}
    prm = params or ReplayParams()
    images = {("%s_%s" % (k, label.replace(" ", "_")) if k == "closest_approach" else k): v
              for k, v in images.items()}
    other_label = None
    if avoidance:
        other_label = "without avoidance"
    elif prm.controller != "ik_baseline" and core_available():
        other_label = "with avoidance"
    if other_label is not None:
        other, other_metrics, other_images = run_replay(scene, not avoidance, prm, twin_params,
                                                        capture_images=True)
        runs[other_label], results[other_label] = other_metrics, other
        if "closest_approach" in other_images:
            images["closest_approach_%s" % other_label.replace(" ", "_")] = \
                other_images["closest_approach"]
        order = ["with avoidance", "without avoidance"]
        runs = {k: runs[k] for k in order if k in runs}
        results = {k: results[k] for k in order if k in results}
    result["report"] = str(write_report(Path(report_dir), scene, runs, results, images))
    return result
