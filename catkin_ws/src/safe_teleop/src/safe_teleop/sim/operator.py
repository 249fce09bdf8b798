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

import math
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.sim import generator
from safe_teleop.sim.ik_baseline import PinocchioKinematics, base_matrix, solve_ik
from safe_teleop.sim.scene import OperatorSpec, Reference, Scene, SpeechEntry, Waypoint, copy_scene
from safe_teleop.sim.transforms import matrix_to_quat, quat_to_matrix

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


def _keyframes(scene: Scene, prm: OperatorParams, rng: np.random.Generator,
               home: np.ndarray) -> Tuple[List[np.ndarray], List[str], bool]:
    """Grasp-frame keyframe positions, the gripper state after each, and carelessness."""
    task = scene.task
    if task.pick is None or task.place is None:
        raise BadInput("scene %s: the task needs pick and place to synthesize an operator"
                       % scene.name)
    pick = scene.object(task.pick)
    top = _top_z(scene)
    z_grasp = max(pick.pose[2], top + prm.hand_below_grasp_m)
    grasp = np.array([pick.pose[0], pick.pose[1], z_grasp])
    place_z = task.place[2] + (z_grasp - pick.pose[2])
    place = np.array([task.place[0], task.place[1], place_z])
    careless = bool(rng.uniform() < prm.careless_probability)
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
    active = scene.task.arm
    frames, grippers, careless = _keyframes(scene, prm, rng, homes[active])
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
    idle_side = "left" if active == "right" else "right"
    quat_home = tuple(float(v) for v in matrix_to_quat(HAND_ORIENTATION[idle_side]))
    idle = [Waypoint(t=0.0, pose=tuple(float(v) for v in homes[idle_side]) + quat_home),
            Waypoint(t=round(float(t[-1]), 3),
                     pose=tuple(float(v) for v in homes[idle_side]) + quat_home)]
    out.operator = OperatorSpec(rate_hz=50.0, frames=dict(GRASP_FRAMES),
                                left=track if active == "left" else idle,
                                right=track if active == "right" else idle)
    out.name = scene.name
    _ = careless  # recorded by callers through operator_style()
    return out


def _rotvec_matrix(v: Sequence[float]) -> np.ndarray:
    angle = float(np.linalg.norm(v))
    if angle < 1e-12:
        return np.eye(3)
    k = np.asarray(v) / angle
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


def operator_style(scene: Scene, seed: int, params: Optional[OperatorParams] = None) -> str:
    """"careless" (cuts through the blockers) or "careful" for this scene and seed."""
    prm = params or OperatorParams()
    rng = np.random.default_rng(seed + 7919)
    return "careless" if rng.uniform() < prm.careless_probability else "careful"


def name_obstacles_on_path(scene: Scene, first_t: float = 0.5,
                           spacing_s: float = 0.4) -> Scene:
    """Add speech naming every object the operator's path would hit.

    The path is replayed with the NO-AVOIDANCE BASELINE (pinocchio DLS tracking); every object
    it touches except the one being picked gets an "avoid the ..." utterance (its description,
    or its name), as an operator would name what is in the way. Returns a copy.
    """
    from safe_teleop.replay import ReplayParams, replay_scene

    out = copy_scene(scene)
    result = replay_scene(out, avoidance=False, params=ReplayParams(controller="ik_baseline"))
    named = generator.blockers(out)
    hit = []
    for event in result["contact_events"]:
        if event["object"] not in named and event["object"] not in hit:
            hit.append(str(event["object"]))
    t = max([s.t for s in out.speech] + [first_t - spacing_s]) + spacing_s
    for k, name in enumerate(hit):
        obj = out.object(name)
        phrase = obj.description if (obj.description and k % 2 == 0) else name
        out.speech.append(SpeechEntry(t=round(t + k * spacing_s, 2), text="avoid the " + phrase))
    return out


def generate_with_operator(seed: int, name_hits: bool = True) -> Scene:
    """Generator + synthetic operator for ``seed`` (the ``generate-scene`` command).

    With ``name_hits`` the speech also names whatever else the careless path would hit.
    """
    scene = synthesize_operator(generator.generate_scene(seed), seed=seed)
    return name_obstacles_on_path(scene) if name_hits else scene


__all__ = ["OperatorParams", "synthesize_operator", "generate_with_operator", "minimum_jerk",
           "quat_to_matrix"]
