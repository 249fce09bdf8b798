"""Generator version 2: the checks of a layout that need the robot (docs/sim.md, "Generator
version 2").

* (a) start posture: in ``robot.joints`` (the twin's collision meshes) every robot link keeps
  at least ``start_clearance_m`` from every object but the furniture (nothing is named before
  the first utterance, so nothing may touch the robot then);
* (b) along the scripted careless path, tracked kinematically by the NO-AVOIDANCE BASELINE
  (pinocchio DLS, the replay's ``ik_baseline``), no robot link comes within
  ``distractor_clearance_m`` of an object nobody names (a distractor), nor of a named object
  before its utterance (the controller does not know it yet). A geometric check of the
  layout, the arm links included (v1 kept distractors off the HAND's path only); the named set
  stays the generator's, never read from this sweep;
* (e) the same sweep reaches each grasp: when the scripted gripper closes, the kinematically
  tracked grasp frame is within ``grasp_reach_m`` of its reference (v2 draws the picks further
  out than v1: a pick out of the arm's reach is rejected, not left to fail the task).

Checks (c) and (d), pure geometry, are the generator's (``generator.carry_passages``,
``GeneratorParams.hull_growth``). World frame, metres, seconds.
"""

from dataclasses import dataclass
from typing import Dict, List, Optional, Tuple

import numpy as np

from safe_teleop.sim.scenes.scene import Scene
from safe_teleop.sim.twin.robot import Twin, TwinParams

FURNITURE = ("table", "shelf", "shelf_top", "shelf_back")


@dataclass
class LayoutChecks:
    """The stated clearances of version 2 (m) and the sweep's rate (Hz)."""

    start_clearance_m: float = 0.05  # (a): every robot link vs every object at t = 0, m
    distractor_clearance_m: float = 0.05  # (b): every robot link vs every distractor, m
    sweep_rate_hz: float = 50.0  # (b): the kinematic tracking's step rate (= check rate), Hz
    grasp_reach_m: float = 0.01  # (e): tracked grasp frame vs its reference at each close, m


def distractors(scene: Scene) -> List[str]:
    """The objects nobody names: every non-furniture object but the named and the picked."""
    named = set(scene.meta.get("named") or [])
    picks = {t.pick for t in scene.task.all()}
    return [o.name for o in scene.objects
            if o.name not in FURNITURE and o.name not in named and o.name not in picks]


def named_times(scene: Scene) -> Dict[str, float]:
    """When each named object is first named (s): its utterance's time (generator order)."""
    named = list(scene.meta.get("named") or [])
    return {n: float(e.t) for n, e in zip(named, scene.speech)}


def sweep(scene: Scene, checks: Optional[LayoutChecks] = None,
          query_m: float = 0.30) -> Dict[str, Dict[str, Tuple[float, str, float]]]:
    """(a) and (b) on one twin: ``start`` (every non-furniture object: distance from the start
    posture (m, capped at ``query_m``), link, 0.0) and, when (a) passes, ``path``: per
    distractor and per named object (the latter until its utterance), the smallest robot
    distance (m), the link and the time (s) along the scripted careless path tracked by the
    kinematic NO-AVOIDANCE BASELINE, and ``grasps``: per close of a gripper ("side@t"), the
    tracked grasp frame's distance to its reference (m), the side, the time (s)."""
    from safe_teleop.sim.evaluation.replay import SIDES, BaselineAdapter, TrackSource

    prm = checks or LayoutChecks()
    op = scene.scripted_operator or scene.operator
    things = [o.name for o in scene.objects if o.name not in FURNITURE]
    until = {n: float("inf") for n in distractors(scene)}
    until.update(named_times(scene))
    out: Dict[str, Dict[str, Tuple[float, str, float]]] = {"start": {}, "path": {},
                                                            "grasps": {}}
    with Twin(scene, TwinParams(rate_hz=prm.sweep_rate_hz, clearance_query_m=query_m)) as twin:
        out["start"] = {n: (d, link, 0.0) for n, (d, link) in
                        twin.closest(things, query_m=query_m).items()}
        if min(d for d, _, _ in out["start"].values()) < prm.start_clearance_m:
            return out
        best = {n: (query_m, "", 0.0) for n in until}
        adapter = BaselineAdapter(scene, twin)
        source = TrackSource(op)
        dt = 1.0 / prm.sweep_rate_hz
        grip: Dict[str, Optional[str]] = {side: None for side in SIDES}
        k = 0
        while True:
            t = k * dt
            refs = source.references(t)
            for side, ref in refs.items():
                if ref is not None and ref.gripper != grip[side]:
                    if ref.gripper == "closed" and grip[side] is not None:
                        pos, _ = twin.link_pose(op.frames[side])
                        out["grasps"]["%s@%.2f" % (side, t)] = (
                            float(np.linalg.norm(pos - np.asarray(ref.position))), side, t)
                    twin.set_gripper(side, 1.0 if ref.gripper == "closed" else 0.0)
                    grip[side] = ref.gripper
            names = [n for n, t_end in until.items() if t <= t_end]
            for name, (dist, link) in twin.closest(names, query_m=query_m).items():
                if dist < best[name][0]:
                    best[name] = (dist, link, round(t, 3))
            if source.finished(t):
                break
            twin.command_joints(adapter.step(refs, dt))
            twin.step(dt)
            k += 1
        out["path"] = best
    return out


def violations(scene: Scene, checks: Optional[LayoutChecks] = None) -> List[str]:
    """Checks (a) and (b) of a scene with its start posture and scripted operator: one line
    per violation (empty: the layout passes)."""
    prm = checks or LayoutChecks()
    found = sweep(scene, prm)
    out = []
    for name, (dist, link, _t) in sorted(found["start"].items()):
        if dist < prm.start_clearance_m:
            out.append("start posture: %s %.3f m from the %s (< %.3f)"
                       % (link, dist, name, prm.start_clearance_m))
    for _key, (err, side, t) in sorted(found["grasps"].items()):
        if err > prm.grasp_reach_m:
            out.append("careless path: the %s hand %.3f m off its grasp at t = %.2f s (> %.3f)"
                       % (side, err, t, prm.grasp_reach_m))
    named = named_times(scene)
    for name, (dist, link, t) in sorted(found["path"].items()):
        if dist < prm.distractor_clearance_m:
            what = ("the %s before it is named (%.1f s)" % (name, named[name]) if name in named
                    else "the unnamed %s" % name)
            out.append("careless path: %s %.3f m from %s at t = %.2f s (< %.3f)"
                       % (link, dist, what, t, prm.distractor_clearance_m))
    return out
