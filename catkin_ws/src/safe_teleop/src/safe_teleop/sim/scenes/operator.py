"""A synthetic operator: grasp-and-place references with human-like motion and noise.

The active arm's grasp frame (``hand_<side>_grasping_frame``) goes home -> pre-grasp -> grasp
(close) -> lift -> transfer -> place (open) -> retreat -> home. Each segment follows a
minimum-jerk profile (s = 10 tau^3 - 15 tau^4 + 6 tau^5) with a duration drawn per segment, and the
sampled poses carry a slow drift (smoothed random walk, ~5 mm) and a physiological tremor
(8-12 Hz, ~1 mm). A "careless" operator lifts the object only a few centimetres and carries it
straight across, through whatever stands between the pick and the place (the objects the
scene's speech names); a careful one lifts over them. The idle arm holds its home pose.

All poses are world-frame poses of the grasp frame, written in the scene's operator block
(``frame: {left: hand_left_grasping_frame, right: hand_right_grasping_frame}``). The start
posture (``robot.joints``) is solved with pinocchio so that the first reference is where the
hands already are.
"""

import copy
import math
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.rotations import from_matrix as matrix_to_quat
from safe_teleop.rotations import to_matrix as quat_to_matrix
from safe_teleop.sim.scenes import generator
from safe_teleop.sim.scenes.scene import (
    OperatorSpec,
    Reference,
    Scene,
    TaskSpec,
    Waypoint,
    copy_scene,
)
from safe_teleop.sim.twin.ik_baseline import PinocchioKinematics, base_matrix, solve_ik

GRASP_FRAMES = {"left": "hand_left_grasping_frame", "right": "hand_right_grasping_frame"}
# a posture the arm starts its IK from (elbow out and down): arm joints 1..7, rad
IK_SEED = [0.2, -0.3, -0.2, 1.6, 0.0, 0.0, 0.0]
# grasp-frame orientation in the world: fingers forward, palm vertical, thumb up (the hands are
# mirror images, so the left hand is the right one turned 180 degrees about its finger axis)
HAND_ORIENTATION = {"right": np.eye(3), "left": np.diag([1.0, -1.0, -1.0])}


@dataclass
class OperatorParams:
    """The synthetic operator's habits (metres, seconds, Hz)."""

    sample_hz: float = 25.0  # waypoints per second written to the scene
    careless_probability: float = 0.85  # chance that the transfer cuts through the blockers
    careless_lift_m: Tuple[float, float] = (0.02, 0.05)  # lift of a careless operator, m
    careful_margin_m: float = 0.12  # a careful operator clears the blockers by this, m
    hand_below_grasp_m: float = 0.11  # how far the hand reaches below its grasp frame, m
    approach_m: float = 0.12  # pre-grasp / retreat distance, m
    drift_m: float = 0.005  # RMS slow drift, m
    tremor_m: float = 0.001  # tremor amplitude, m
    tremor_hz: Tuple[float, float] = (8.0, 12.0)
    speed_m_s: Tuple[float, float] = (0.10, 0.16)  # mean speed of a reaching segment, m/s


def minimum_jerk(tau: np.ndarray) -> np.ndarray:
    """Minimum-jerk position fraction for normalized time ``tau`` in [0, 1]."""
    tau = np.clip(tau, 0.0, 1.0)
    return tau ** 3 * (10 - 15 * tau + 6 * tau ** 2)


def home_positions(scene: Scene) -> Dict[str, np.ndarray]:
    """Home grasp-frame positions (world, m) of both hands above the front of the table."""
    top = _top_z(scene)
    x, y, yaw = scene.robot.base
    out = {}
    for side, sign in (("left", 1.0), ("right", -1.0)):
        local = np.array([0.50, sign * 0.30, top + 0.26])
        c, s = math.cos(yaw), math.sin(yaw)
        out[side] = np.array([x + c * local[0] - s * local[1], y + s * local[0] + c * local[1],
                              local[2]])
    return out


def _top_z(scene: Scene) -> float:
    for obj in scene.objects:
        if obj.name in ("table", "shelf"):
            return obj.pose[2] + obj.size[2] / 2
    raise BadInput("scene %s has no table or shelf to work on" % scene.name)


def _height(obj) -> float:
    return {"box": lambda: obj.size[2], "cylinder": lambda: obj.size[1],
            "sphere": lambda: 2 * obj.size[0]}.get(obj.shape, lambda: 0.1)()


def start_posture(scene: Scene, kin: PinocchioKinematics,
                  homes: Dict[str, np.ndarray]) -> Dict[str, float]:
    """Joint positions (rad, m) with both grasp frames at ``homes`` (pinocchio DLS IK)."""
    q = dict(scene.robot.joints)
    for side in ("left", "right"):
        for i, v in enumerate(IK_SEED):
            q["arm_%s_%d_joint" % (side, i + 1)] = v
    targets = {side: Reference(homes[side], matrix_to_quat(HAND_ORIENTATION[side]), True, "open",
                               np.zeros(3)) for side in homes}
    kin.set_positions(q)
    q = solve_ik(kin, q, targets, GRASP_FRAMES, scene.robot.base, iterations=400)
    kin.set_positions(q)
    T_wb = base_matrix(scene.robot.base)
    for side in homes:
        err = np.linalg.norm(kin.frame_pose(GRASP_FRAMES[side], T_wb)[:3, 3] - homes[side])
        if err > 0.01:
            raise BadInput("scene %s: the %s hand cannot reach its home pose (%.3f m off)"
                           % (scene.name, side, err))
    return {k: round(float(v), 5) for k, v in q.items()}


def task_style(scene: Scene, rng: np.random.Generator, prm: OperatorParams) -> bool:
    """True for a careless operator: the generator's ``meta.style`` when it says, else drawn."""
    style = scene.meta.get("style")
    if style in ("careless", "careful"):
        return style == "careless"
    return bool(rng.uniform() < prm.careless_probability)


def _keyframes(scene: Scene, prm: OperatorParams, rng: np.random.Generator,
               home: np.ndarray, task: Optional[TaskSpec] = None,
               careless: Optional[bool] = None) -> Tuple[List[np.ndarray], List[str], bool]:
    """Grasp-frame keyframe positions, the gripper state after each, and carelessness."""
    task = task or scene.task
    if task.pick is None or task.place is None:
        raise BadInput("scene %s: the task needs pick and place to synthesize an operator"
                       % scene.name)
    pick = scene.object(task.pick)
    top = _top_z(scene)
    z_grasp = max(pick.pose[2], top + prm.hand_below_grasp_m)
    grasp = np.array([pick.pose[0], pick.pose[1], z_grasp])
    place_z = task.place[2] + (z_grasp - pick.pose[2])
    place = np.array([task.place[0], task.place[1], place_z])
    if careless is None:
        careless = task_style(scene, rng, prm)
    names = generator.blockers(scene)
    tallest = max([top + _height(scene.object(n)) for n in names] or [top])
    if careless:
        lift = float(rng.uniform(*prm.careless_lift_m))
    else:
        lift = max(0.05, tallest + prm.careful_margin_m - z_grasp)
    back = np.array([prm.approach_m, 0.0, 0.0])
    up = np.array([0.0, 0.0, lift])
    frames = [home, grasp - back, grasp, grasp, grasp + up, place + up, place, place,
              place - back + np.array([0, 0, 0.04]), home]
    grippers = ["open", "open", "open", "closed", "closed", "closed", "closed", "open", "open",
                "open"]
    return frames, grippers, careless


def _smooth_noise(rng: np.random.Generator, n: int, dt: float, rms: float,
                  cutoff_hz: float = 0.5) -> np.ndarray:
    """n x 3 low-pass filtered noise with RMS ``rms`` (m), starting near zero."""
    alpha = 1.0 - math.exp(-2 * math.pi * cutoff_hz * dt)
    out = np.zeros((n, 3))
    state = np.zeros(3)
    for i in range(n):
        state = state + alpha * (rng.normal(size=3) - state)
        out[i] = state
    out -= out[0]
    std = out.std()
    return out * (rms / std) if std > 0 else out


def synthesize_operator(scene: Scene, seed: int = 0,
                        params: Optional[OperatorParams] = None) -> Scene:
    """A copy of ``scene`` with its operator block and start posture filled in."""
    prm = params or OperatorParams()
    rng = np.random.default_rng(seed + 7919)
    out = copy_scene(scene)
    kin = PinocchioKinematics(scene.robot.model)
    homes = home_positions(scene)
    out.robot.joints = start_posture(scene, kin, homes)
    careless = task_style(scene, rng, prm)
    tracks: Dict[str, List[Waypoint]] = {}
    for task in scene.task.all():
        tracks[task.arm] = _scripted_track(scene, prm, rng, homes[task.arm], task, careless)
    end = max(w[-1].t for w in tracks.values())
    for side in ("left", "right"):
        if side in tracks:
            last = tracks[side][-1]
            if last.t < end:  # hold the last pose until the other arm is done
                tracks[side].append(Waypoint(t=round(end, 3), pose=last.pose, engaged=True,
                                             gripper=last.gripper))
            continue
        quat_home = tuple(float(v) for v in matrix_to_quat(HAND_ORIENTATION[side]))
        pose = tuple(float(v) for v in homes[side]) + quat_home
        tracks[side] = [Waypoint(t=0.0, pose=pose), Waypoint(t=round(end, 3), pose=pose)]
        if scene.meta.get("crossing_point") is not None:
            tracks[side] = _crossing_track(homes[side], np.array(scene.meta["crossing_point"]),
                                           quat_home, tracks, end, prm)
    out.operator = OperatorSpec(rate_hz=50.0, frames=dict(GRASP_FRAMES), left=tracks["left"],
                                right=tracks["right"])
    out.scripted_operator = copy.deepcopy(out.operator)
    out.name = scene.name
    return out


def release_time(track: List[Waypoint]) -> Optional[float]:
    """When a track's gripper opens after having closed (s), or None."""
    closed = False
    for w in track:
        if w.gripper == "closed":
            closed = True
        elif closed:
            return w.t
    return None


def _crossing_track(home: np.ndarray, point: np.ndarray, quat: Tuple[float, ...],
                    tracks: Dict[str, List[Waypoint]], end: float,
                    prm: OperatorParams) -> List[Waypoint]:
    """The idle hand of a crossing scene: home -> over the carry line (from 1 s, 2.5 s long),
    held there until the working hand has released its object, then home (2.5 s)."""
    release = min([r for r in (release_time(t) for t in tracks.values()) if r is not None]
                  or [end - 3.0])
    dt = 1.0 / prm.sample_hz
    t = np.arange(0.0, max(end, release + 3.6) + 1e-9, dt)
    go = minimum_jerk((t - 1.0) / 2.5)[:, None]
    back = minimum_jerk((t - release - 0.2) / 2.5)[:, None]
    pos = home + go * (point - home) + back * (home - point)
    return [Waypoint(t=round(float(ti), 3), pose=tuple(float(v) for v in pos[i]) + tuple(quat))
            for i, ti in enumerate(t)]


def _scripted_track(scene: Scene, prm: OperatorParams, rng: np.random.Generator,
                    home: np.ndarray, task: TaskSpec, careless: bool) -> List[Waypoint]:
    """One arm's scripted pick-and-place: minimum-jerk segments with drift and tremor."""
    active = task.arm
    frames, grippers, _ = _keyframes(scene, prm, rng, home, task, careless)
    # segment durations: distance / speed, with pauses where the gripper acts
    times = [0.0]
    for a, b in zip(frames[:-1], frames[1:]):
        dist = float(np.linalg.norm(b - a))
        duration = 0.4 if dist < 1e-6 else max(0.6, dist / float(rng.uniform(*prm.speed_m_s)))
        times.append(times[-1] + duration)
    dt = 1.0 / prm.sample_hz
    t = np.arange(0.0, times[-1] + 1e-9, dt)
    pos = np.zeros((t.size, 3))
    for k in range(len(frames) - 1):
        sel = (t >= times[k]) & (t <= times[k + 1])
        s = minimum_jerk((t[sel] - times[k]) / (times[k + 1] - times[k]))
        pos[sel] = frames[k] + s[:, None] * (frames[k + 1] - frames[k])
    envelope = np.minimum(1.0, np.minimum(t, t[-1] - t) / 0.5)[:, None]  # no noise at the ends
    drift = _smooth_noise(rng, t.size, dt, prm.drift_m)
    f = rng.uniform(*prm.tremor_hz, size=3)
    phase = rng.uniform(0, 2 * math.pi, size=3)
    tremor = prm.tremor_m * np.sin(2 * math.pi * f[None, :] * t[:, None] + phase[None, :])
    pos = pos + envelope * (drift + tremor)
    rot_noise = _smooth_noise(rng, t.size, dt, math.radians(1.5))
    track: List[Waypoint] = []
    for i, ti in enumerate(t):
        k = int(np.searchsorted(times, ti, side="right")) - 1
        gripper = grippers[min(k, len(grippers) - 1)]
        R = _rotvec_matrix(envelope[i, 0] * rot_noise[i]) @ HAND_ORIENTATION[active]
        track.append(Waypoint(t=round(float(ti), 3),
                              pose=tuple(float(v) for v in pos[i]) + tuple(matrix_to_quat(R)),
                              engaged=True, gripper=gripper))
    return track


def _rotvec_matrix(v: Sequence[float]) -> np.ndarray:
    angle = float(np.linalg.norm(v))
    if angle < 1e-12:
        return np.eye(3)
    k = np.asarray(v) / angle
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


def operator_style(scene: Scene, seed: int, params: Optional[OperatorParams] = None) -> str:
    """"careless" (cuts through the named objects) or "careful" for this scene and seed."""
    prm = params or OperatorParams()
    rng = np.random.default_rng(seed + 7919)
    return "careless" if task_style(scene, rng, prm) else "careful"


def failed_scene(seed: int, reason: str, version: int = 1) -> Scene:
    """A stub scene that records why ``seed`` could not be synthesized (counted as failed)."""
    from safe_teleop.sim.scenes.scene import ObjectSpec, RobotSpec

    return Scene(robot=RobotSpec(), objects=[ObjectSpec("table", "box",
                                                        (0.65, 0.0, 0.36, 0, 0, 0, 1),
                                                        (0.5, 1.0, 0.72))],
                 name="pick_place_%03d" % seed, failed=reason,
                 meta=dict({"seed": seed, "kind": generator.scene_kind(seed),
                            "language": generator.scene_language(seed)},
                           **({"generator_version": version} if version != 1 else {})))


V2_ATTEMPTS = 48  # version 2: layouts drawn per seed before the seed counts as failed


def generate_v2(seed: int, attempts: int = V2_ATTEMPTS, checks: Optional[Any] = None) -> Scene:
    """Generator version 2 + scripted operator for ``seed``: layouts ``attempt`` = 0, 1, ...
    are drawn until one passes every check (the generator's passages (c) and hull growth (d),
    then sim/scenes/layout.py's start posture (a) and careless sweep (b)). The scene records the
    attempt taken and why each earlier one was rejected (``meta.rejected``).

    Raises SynthesisError with every attempt's reason when none passes."""
    from safe_teleop.sim.scenes import layout

    rejected: List[str] = []
    for attempt in range(attempts):
        try:
            scene = synthesize_operator(generator.generate_scene(seed, version=2,
                                                                 attempt=attempt), seed=seed)
        except BadInput as exc:  # no room, no passage, a home pose out of reach
            rejected.append("attempt %d: %s" % (attempt, exc))
            continue
        found = layout.violations(scene, checks)
        if found:
            rejected.append("attempt %d: %s" % (attempt, "; ".join(found)))
            continue
        scene.meta["rejected"] = rejected
        return scene
    raise generator.SynthesisError("seed %d: no version-2 layout passes in %d attempts: %s"
                                   % (seed, attempts, " | ".join(rejected)))


def generate_with_operator(seed: int, reactive: bool = False, version: int = 1) -> Scene:
    """Generator + scripted operator for ``seed`` (the ``generate-scene`` command); with
    ``reactive`` the reactive operator's recorded commands become the operator block.
    ``version`` 1: the frozen evaluation set's generator (seeds 0-31); 2: ``generate_v2``.

    A seed that cannot be synthesized gives a stub scene with ``failed`` set (the reason)."""
    generator.check_version(version)
    try:
        if version == 2:
            scene = generate_v2(seed)
        else:
            scene = synthesize_operator(generator.generate_scene(seed), seed=seed)
        if reactive:
            from safe_teleop.sim.scenes.reactive import record_reactive

            scene = record_reactive(scene, seed=seed)
    except BadInput as exc:
        return failed_scene(seed, str(exc), version)
    return scene


__all__ = ["OperatorParams", "synthesize_operator", "generate_with_operator", "minimum_jerk",
           "quat_to_matrix"]
