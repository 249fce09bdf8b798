"""Deterministic controller sequences for the refactor check (issue 12, item 6).

This is NOT an oracle: it records what ``safe_teleop_core.Controller`` outputs (qdot, status,
q_command and a few counters) on fixed sequences, so that a restructured controller can be
checked to reproduce them to 1e-9 (tests/core/test_controller_refactor.py). The intent-based
oracle tests (pinocchio, coal, osqp, safety) stay the judges of correctness.

The configuration the record was made with (the ``controller:`` section of bridge.yaml, the
capsules and the expanded self-collision pair list) is stored in the record itself, so a later
change of config/*.yaml does not change what is compared; the URDF is compared by its SHA-256.

Sequences (500 Hz, kinematic integration q <- q + qdot dt, as the bridge's open-loop model):
  replay_000, replay_003: the first 3 s of the scenes' operator tracks, scene objects as boxes
  (and replay_003 with max_pairs = 2: dropped pairs);
  through_box: the left reference driven through a box at 0.5 m/s (damping, certification);
  crossing: the hands' references crossed (self-collision rows);
  held: one arm engaged, the other released, identity poses with engaged=false, hold();
  limits: references out of reach (position, velocity, acceleration limits), base and head on;
  deep: an obstacle placed around the hand (relaxation, deep penetration), then removed;
  bad: NaN q, wrong size, bad dt, idle (nothing engaged).

Write the record (only before a refactor, on the code being refactored):
  python tests/core/controller_golden.py --write tests/core/data/controller_golden.npz
"""

import argparse
import hashlib
import json
from pathlib import Path
from typing import Any, Callable, Dict, List

import numpy as np
import yaml

from safe_teleop import controller as C
from safe_teleop import robot_model
from safe_teleop.rotations import to_matrix as quat_to_matrix
from safe_teleop.sim.scenes.scene import load_scene, reference_at

DT = 0.002  # s: 500 Hz
ROOT = Path(__file__).resolve().parents[2]
SCENES = ROOT / "catkin_ws/src/safe_teleop/scenes"
RECORD = Path(__file__).resolve().parent / "data" / "controller_golden.npz"


def urdf_sha() -> str:
    """SHA-256 of the URDF text the controller is built from."""
    return hashlib.sha256(robot_model.urdf_text(uri_style="package").encode()).hexdigest()


def current_config() -> Dict[str, Any]:
    """The configuration of today's files: controller params, capsules, expanded pairs."""
    import safe_teleop_core as core

    section = dict((yaml.safe_load(C.BRIDGE_YAML.read_text()) or {}).get("controller") or {})
    caps = C.load_capsules()
    patterns, exclude = C.load_pair_patterns()
    pairs = core.expand_pair_patterns(caps, patterns, exclude)
    return {"params": section,
            "capsules": [{"name": c.name, "link": c.link, "p0": list(map(float, c.p0)),
                          "p1": list(map(float, c.p1)), "radius": float(c.radius)} for c in caps],
            "pairs": [list(p) for p in pairs]}


def build(config: Dict[str, Any], **overrides: Any):
    """A Controller from a stored configuration (params overridden by ``overrides``)."""
    import safe_teleop_core as core

    params = core.ControllerParams()
    section = dict(config["params"])
    section.update(overrides)
    for key, value in section.items():
        setattr(params, key, value)
    params.validate()
    caps = [core.Capsule(c["name"], c["link"], np.array(c["p0"]), np.array(c["p1"]), c["radius"])
            for c in config["capsules"]]
    pairs = [tuple(p) for p in config["pairs"]]
    return core.Controller(robot_model.urdf_text(uri_style="package"), params, caps, pairs)


class Recorder:
    """Collects the outputs of every step of a sequence."""

    def __init__(self) -> None:
        self.qdot: List[np.ndarray] = []
        self.q_command: List[np.ndarray] = []
        self.status: List[str] = []
        self.ints: List[List[float]] = []

    def step(self, ctl: Any, q: np.ndarray, dt: float = DT) -> Any:
        r = ctl.step(q, dt)
        self.qdot.append(np.array(r.qdot, float))
        self.q_command.append(np.array(r.q_command, float))
        self.status.append(str(r.status))
        self.ints.append([r.constraint_rows, r.relaxed_rows, r.dropped_pairs, r.command_scale])
        return r

    def arrays(self, name: str) -> Dict[str, np.ndarray]:
        return {name + "/qdot": np.array(self.qdot), name + "/q_command": np.array(self.q_command),
                name + "/status": np.array(self.status), name + "/counters": np.array(self.ints)}


def _box(center: Any, size: Any):
    return C.box_mesh(np.asarray(center, float), np.asarray(size, float))


def _integrate(q: np.ndarray, r: Any) -> np.ndarray:
    return q + np.asarray(r.qdot) * DT if r.status in ("ok", "idle") else q


def seq_replay(config: Dict[str, Any], rec: Recorder, scene_name: str, **overrides: Any) -> None:
    scene = load_scene(SCENES / (scene_name + ".yaml"))
    ctl = build(config, **overrides)
    names = list(ctl.joint_names())
    q = C.nominal_q(ctl)
    for i, n in enumerate(names):
        if n in scene.robot.joints:
            q[i] = scene.robot.joints[n]
    for obj in scene.objects:
        size = list(obj.size)
        dims = ([2 * size[0]] * 3 if obj.shape == "sphere" else
                [2 * size[0], 2 * size[0], size[1]] if obj.shape == "cylinder" else size[:3])
        V, F = _box(obj.pose[:3], dims)
        ctl.set_obstacle(obj.name, V, F, 0.01 if obj.name == "table" else None)
    tracks = {"left": scene.operator.left, "right": scene.operator.right}
    ee = {"left": ctl.params.left_ee_link, "right": ctl.params.right_ee_link}
    for k in range(int(3.0 / DT)):
        t = k * DT
        for side, track in tracks.items():
            if scene.operator.frames.get(side, ee[side]) != ee[side]:
                continue
            ref = reference_at(track, t)
            if ref is None:
                continue
            T = np.eye(4)
            T[:3, :3] = quat_to_matrix(ref.quaternion)
            T[:3, 3] = ref.position
            ctl.set_reference(side, T, np.concatenate([ref.linear_velocity, np.zeros(3)]),
                              bool(ref.engaged))
        q = _integrate(q, rec.step(ctl, q))


def seq_through_box(config: Dict[str, Any], rec: Recorder) -> None:
    ctl = build(config)
    q = C.nominal_q(ctl)
    TL = ctl.link_pose(q, "hand_left_grasping_frame")
    TR = ctl.link_pose(q, "hand_right_grasping_frame")
    V, F = _box(TL[:3, 3] + [0.30, 0.0, 0.0], [0.15, 0.15, 0.15])
    ctl.set_obstacle("box", V, F)
    V2, F2 = _box(TR[:3, 3] + [0.0, 0.0, -0.12], [0.3, 0.3, 0.02])
    ctl.set_obstacle("shelf", V2, F2, 0.01)
    ctl.set_reference("right", TR, np.zeros(6), True)
    speed = 0.5
    for k in range(int(1.6 / DT)):
        s = min(speed * k * DT, 0.6)
        ref = TL.copy()
        ref[:3, 3] += [s, 0.0, 0.0]
        ctl.set_reference("left", ref, np.array([speed if s < 0.6 else 0.0, 0, 0, 0, 0, 0]), True)
        TRr = TR.copy()
        TRr[2, 3] -= min(0.2 * k * DT, 0.2)
        ctl.set_reference("right", TRr, np.zeros(6), True)
        q = _integrate(q, rec.step(ctl, q))


def seq_crossing(config: Dict[str, Any], rec: Recorder) -> None:
    ctl = build(config)
    q = C.nominal_q(ctl)
    TL = ctl.link_pose(q, "hand_left_grasping_frame")
    TR = ctl.link_pose(q, "hand_right_grasping_frame")
    for k in range(int(1.5 / DT)):
        s = min(k * DT / 1.0, 1.0)
        a, b = TL.copy(), TR.copy()
        a[:3, 3] = (1 - s) * TL[:3, 3] + s * TR[:3, 3]
        b[:3, 3] = (1 - s) * TR[:3, 3] + s * TL[:3, 3]
        ctl.set_reference("left", a, np.zeros(6), True)
        ctl.set_reference("right", b, np.zeros(6), True)
        q = _integrate(q, rec.step(ctl, q))


def seq_held(config: Dict[str, Any], rec: Recorder) -> None:
    ctl = build(config)
    q = C.nominal_q(ctl)
    TL = ctl.link_pose(q, "hand_left_grasping_frame")
    TR = ctl.link_pose(q, "hand_right_grasping_frame")
    for k in range(int(2.0 / DT)):
        t = k * DT
        ref = TL.copy()
        ref[:3, 3] += [0.15 * np.sin(2 * t), 0.1 * t, 0.05 * np.cos(3 * t) - 0.05]
        ctl.set_reference("left", ref, np.zeros(6), t < 1.2)
        if t < 0.5:
            ctl.set_reference("right", TR, np.zeros(6), True)
        elif t < 1.0:
            ctl.set_reference("right", np.eye(4), np.zeros(6), False)
        elif k % 50 == 0:
            ctl.hold("right")
        if abs(t - 1.5) < 1e-9:
            ctl.set_reference("right", TR, np.zeros(6), True)
        q = _integrate(q, rec.step(ctl, q))


def seq_limits(config: Dict[str, Any], rec: Recorder) -> None:
    for overrides in ({}, {"use_head": True, "use_base": True},
                      {"max_joint_acceleration": 0.0, "velocity_scale": 0.5}):
        ctl = build(config, **overrides)
        q = C.nominal_q(ctl)
        TL = ctl.link_pose(q, "hand_left_grasping_frame")
        TR = ctl.link_pose(q, "hand_right_grasping_frame")
        far_l, far_r = TL.copy(), TR.copy()
        far_l[:3, 3] += [0.9, 0.6, 0.5]
        far_r[:3, 3] += [-0.2, -0.8, -0.6]
        ctl.set_reference("left", far_l, np.array([0.3, 0, 0, 0, 0, 2.0]), True)
        ctl.set_reference("right", far_r, np.zeros(6), True)
        for _k in range(int(1.2 / DT)):
            q = _integrate(q, rec.step(ctl, q))
        ctl.reset_motion()


def seq_deep(config: Dict[str, Any], rec: Recorder) -> None:
    ctl = build(config)
    q = C.nominal_q(ctl)
    TL = ctl.link_pose(q, "hand_left_grasping_frame")
    TR = ctl.link_pose(q, "hand_right_grasping_frame")
    ctl.set_reference("left", TL, np.zeros(6), True)
    ctl.set_reference("right", TR, np.zeros(6), True)
    for k in range(300):
        if k == 20:  # a thin plate 15 mm into the hand: relaxed rows
            V, F = _box(TL[:3, 3] + [0.0, 0.0, -0.05], [0.3, 0.3, 0.02])
            ctl.set_obstacle("plate", V, F)
        if k == 120:  # a box around the hand: deeper than max_recovery_depth_m
            V, F = _box(TL[:3, 3], [0.4, 0.4, 0.4])
            ctl.set_obstacle("plate", V, F)
        if k == 200:
            ctl.remove_obstacle("plate")
        q = _integrate(q, rec.step(ctl, q))


def seq_bad(config: Dict[str, Any], rec: Recorder) -> None:
    ctl = build(config)
    q = C.nominal_q(ctl)
    rec.step(ctl, q)  # idle: nothing engaged
    bad = q.copy()
    bad[5] = np.nan
    rec.step(ctl, bad)
    rec.step(ctl, q, 0.0)
    rec.step(ctl, q, 2.0)
    ctl.set_reference("left", ctl.link_pose(q, "hand_left_grasping_frame"), np.zeros(6), True)
    for _k in range(20):
        q = _integrate(q, rec.step(ctl, q))
    short = np.concatenate([q[:-1], [np.nan]])[:-1]
    rec.step(ctl, short)


SEQUENCES: Dict[str, Callable[[Dict[str, Any], Recorder], None]] = {
    "replay_000": lambda c, r: seq_replay(c, r, "pick_place_000"),
    "replay_003": lambda c, r: seq_replay(c, r, "pick_place_003"),
    "replay_003_max_pairs_2": lambda c, r: seq_replay(c, r, "pick_place_003", max_pairs=2),
    "through_box": seq_through_box,
    "crossing": seq_crossing,
    "held": seq_held,
    "limits": seq_limits,
    "deep": seq_deep,
    "bad": seq_bad,
}


def run(config: Dict[str, Any]) -> Dict[str, np.ndarray]:
    """Every sequence's outputs, keyed '<sequence>/<field>'."""
    out: Dict[str, np.ndarray] = {}
    for name, fn in SEQUENCES.items():
        rec = Recorder()
        fn(config, rec)
        out.update(rec.arrays(name))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--write", type=Path, required=True)
    args = parser.parse_args()
    config = current_config()
    data = run(config)
    data["config"] = np.array(json.dumps(config))
    data["urdf_sha256"] = np.array(urdf_sha())
    args.write.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(args.write, **data)
    statuses: Dict[str, int] = {}
    for key, value in data.items():
        if key.endswith("/status"):
            for s in value:
                statuses[str(s)] = statuses.get(str(s), 0) + 1
    print("wrote %s: %d steps, statuses %s" % (args.write, sum(
        len(v) for k, v in data.items() if k.endswith("/status")), statuses))


if __name__ == "__main__":
    main()
