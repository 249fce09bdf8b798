"""Lockstep replay of a scene: operator references -> controller -> twin, measured.

``replay_scene(scene, avoidance=...)`` builds the twin, feeds the operator's references
(interpolated at ``operator.rate_hz``) to a controller step by step, applies the commanded joint
positions to the twin and records clearance, contacts and tracking error (sim/metrics.py).
Everything runs in one process, in lockstep, so a replay is deterministic.

Controllers:

* ``core``: the project's whole-body QP (C++, ``safe_teleop_core.Controller``) with the
  obstacles from the real pipeline (``sim/pipeline.py``: speech text (or wav -> ASR) ->
  parser -> oracle grounding on the twin's camera -> mesher -> ``Controller.set_obstacle``),
  or none with ``avoidance=False`` (the controller's avoidance switched off);
* ``ik_baseline``: NO-AVOIDANCE BASELINE, straight pinocchio DLS tracking (sim/ik_baseline.py);
  used when the C++ module is not built, and by the tests.
"""

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.sim.ik_baseline import DLSBaseline, PinocchioKinematics
from safe_teleop.sim.metrics import RunMetrics, note_constraints
from safe_teleop.sim.scene import Reference, Scene, reference_at
from safe_teleop.sim.twin import Twin, TwinParams

CONTROLLERS = ("auto", "core", "ik_baseline")
SIDES = ("left", "right")


@dataclass
class ReplayParams:
    """Replay settings (config/sim.yaml, section replay)."""

    settle_s: float = 0.5  # extra time after the operator's last waypoint, s
    controller: str = "auto"  # auto | core | ik_baseline
    record_every: int = 1  # measure every n-th step (1 = every step)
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
        if int(self.record_every) < 1:
            raise BadInput("replay record_every must be >= 1, got %r" % self.record_every)
        return self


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
    from safe_teleop.sim.core_adapter import CoreAdapter

    return CoreAdapter(scene, twin, avoidance)


def references_at(scene: Scene, t: float) -> Dict[str, Optional[Reference]]:
    """Both arms' operator references at time ``t`` (s)."""
    return {side: reference_at(scene.operator.track(side), t) for side in SIDES}


def obstacle_names(scene: Scene) -> List[str]:
    """The objects a collision is counted against: all but the one the task picks."""
    return [o.name for o in scene.objects if o.name != scene.task.pick]


def run_replay(scene: Scene, avoidance: bool = True, params: Optional[ReplayParams] = None,
               twin_params: Optional[TwinParams] = None,
               capture_images: bool = False) -> Tuple[Dict[str, Any], RunMetrics,
                                                       Dict[str, np.ndarray]]:
    """One lockstep replay: (result JSON, the per-step metrics, start images if asked)."""
    prm = (params or ReplayParams()).validate()
    if not (scene.operator.left or scene.operator.right):
        raise BadInput("scene %s has no operator block to replay" % scene.name)
    tw_params = twin_params or TwinParams(rate_hz=scene.operator.rate_hz)
    started = time.perf_counter()
    images: Dict[str, np.ndarray] = {}
    from safe_teleop.sim.report import overview_image

    with Twin(scene, tw_params) as twin:
        adapter = make_adapter(prm.controller, scene, twin, avoidance)
        if capture_images:
            from safe_teleop.sim.camera import Camera

            images["scene"] = overview_image(twin)
            images["head_camera"] = Camera(twin).render().rgb
        pipeline_info: List[Dict[str, Any]] = []
        speech = list(scene.speech)
        from safe_teleop.sim.generator import blockers

        metrics = RunMetrics(obstacles=obstacle_names(scene), named=blockers(scene))
        duration = scene.operator.duration() + prm.settle_s
        steps = int(round(duration * tw_params.rate_hz))
        dt = 1.0 / tw_params.rate_hz
        gripper_state: Dict[str, Optional[str]] = {side: None for side in SIDES}
        closest_state: Tuple[float, Optional[Dict[str, float]]] = (float("inf"), None)
        for k in range(steps + 1):
            t = k * dt
            while avoidance and speech and speech[0].t <= t:
                entry = speech.pop(0)
                if hasattr(adapter, "hear"):
                    pipeline_info.append(adapter.hear(entry, twin))
            refs = references_at(scene, t)
            for side, ref in refs.items():
                if ref is not None and ref.gripper != gripper_state[side]:
                    twin.set_gripper(side, 1.0 if ref.gripper == "closed" else 0.0)
                    gripper_state[side] = ref.gripper
            if k % prm.record_every == 0 or k == steps:
                sample = metrics.record(twin, t, scene.operator.frames,
                                        {s: (r.position if r is not None and r.engaged else None)
                                         for s, r in refs.items()})
                if capture_images and sample.clearance_m < closest_state[0]:
                    closest_state = (sample.clearance_m, dict(twin.positions))
            if k == steps:
                break
            command = adapter.step(refs, dt)
            solve = adapter.solve_us()
            if solve is not None:
                metrics.solve_us.append(solve)
            if hasattr(adapter, "constraints") and (k % prm.record_every == 0):
                note_constraints(metrics, adapter.constraints())
            twin.command_joints(command)
            twin.step(dt)
        place_error = None
        if scene.task.pick is not None and scene.task.place is not None:
            final, _ = twin.object_pose(scene.task.pick)
            place_error = float(np.linalg.norm(final - np.array(scene.task.place)))
        if capture_images and closest_state[1] is not None:
            # the robot at its closest approach to an obstacle (a collision when < 0)
            twin.set_joint_positions(closest_state[1])
            images["closest_approach"] = overview_image(twin)
    result: Dict[str, Any] = {"scene": scene.name, "avoidance": bool(avoidance),
                              "controller": adapter.name}
    result.update(metrics.summary())
    if metrics.solve_us:
        result["solve_us_p50"] = round(float(np.percentile(metrics.solve_us, 50)), 1)
        result["solve_us_p99"] = round(float(np.percentile(metrics.solve_us, 99)), 1)
    else:
        result["solve_us_p50"] = None
        result["solve_us_p99"] = None
    # task outcome: where the picked object ended (kinematic grasp, twin.attach_grasped)
    result["place_error_m"] = round(place_error, 4) if place_error is not None else None
    if hasattr(adapter, "status_counts"):
        result["controller_status"] = adapter.status_counts()
    if avoidance:
        result["pipeline"] = pipeline_info
    result["wall_s"] = round(time.perf_counter() - started, 2)
    return result, metrics, images


def replay_scene(scene: Scene, avoidance: bool = True, params: Optional[ReplayParams] = None,
                 twin_params: Optional[TwinParams] = None,
                 report_dir: Optional[Path] = None) -> Dict[str, Any]:
    """Replay ``scene`` in lockstep; the DESIGN.md JSON (plus a few diagnostics).

    With ``report_dir`` the scene is also replayed the other way (avoidance off when it was on,
    and on when it was off and the core is built) and a report comparing both is written.
    """
    result, metrics, images = run_replay(scene, avoidance, params, twin_params,
                                         capture_images=report_dir is not None)
    if report_dir is None:
        return result
    from safe_teleop.sim.report import write_report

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
