"""The C++ whole-body QP (``safe_teleop_core.Controller``) behind the replay's interface.

q = [base_x, base_y, base_yaw, controlled joints...] (the controller's ``joint_names()``), read
from the twin each step (closed loop); the commanded q + qdot * dt goes back to the twin.
With avoidance, each utterance goes through sim/evaluation/pipeline.py and its meshes become the
controller's obstacles; without, the controller's avoidance is off (self-collision too) and
the speech is not processed.
"""

from collections import Counter
from functools import lru_cache
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.rotations import to_matrix as quat_to_matrix
from safe_teleop.sim.evaluation.pipeline import ObstaclePipeline
from safe_teleop.sim.scenes.scene import Reference, Scene, SpeechEntry
from safe_teleop.sim.twin.robot import Twin

BASE_DOFS = 3


def rigid_offset(frame: str, ee: str, scene_name: str) -> np.ndarray:
    """T_frame_ee (4x4) when ``ee`` is rigidly attached to ``frame`` (BadInput otherwise)."""
    from safe_teleop.sim.twin.ik_baseline import PinocchioKinematics

    kin = PinocchioKinematics()
    offsets = []
    rng = np.random.default_rng(0)
    for _ in range(3):
        q = {name: float(rng.uniform(-1.0, 1.0)) for name in kin.model.names[1:]
             if name.startswith(("arm_", "torso"))}
        q["torso_lift_joint"] = 0.1
        kin.set_positions(q)
        offsets.append(np.linalg.inv(kin.frame_pose(frame)) @ kin.frame_pose(ee))
    if max(np.abs(o - offsets[0]).max() for o in offsets) > 1e-9:
        raise BadInput("scene %s: operator frame %s is not rigidly attached to the controller's "
                       "end effector %s" % (scene_name, frame, ee))
    return offsets[0]


@lru_cache(maxsize=None)
def capsule_group(name: str) -> str:
    """"left" / "right" for a capsule of that arm (arm links, hand), "body" otherwise."""
    for side in ("left", "right"):
        if "_%s_" % side in name or name.endswith("_" + side):
            return side
    return "body"


def constraint_counts(pairs: Any) -> Dict[str, int]:
    """Velocity-damping pairs of one controller step (``StepResult.pairs``): how many are tight
    at the solution (self / obstacle), obstacle pairs in the QP (closer than d_i), and per
    capsule group (left, right, body) ``tight_<g>`` / ``obstacle_in_qp_<g>``, and
    ``tight_cross``: tight self pairs of a left-arm capsule with a right-arm one."""
    out = {"active_self": 0, "active_obstacle": 0, "obstacle_in_qp": 0, "tight_cross": 0}
    for g in ("left", "right", "body"):
        out["tight_" + g] = 0
        out["obstacle_in_qp_" + g] = 0
    for pair in pairs:
        groups = {capsule_group(pair.a)}
        if not pair.obstacle:
            groups.add(capsule_group(pair.b))
        if pair.active:
            out["active_obstacle" if pair.obstacle else "active_self"] += 1
            if len(groups) == 2 and "body" not in groups:  # a left capsule vs a right one
                out["tight_cross"] += 1
            for g in groups:
                out["tight_" + g] += 1
        if pair.obstacle and pair.in_qp:
            out["obstacle_in_qp"] += 1
            for g in groups:
                out["obstacle_in_qp_" + g] += 1
    return out


def own_d_safety(table: Dict[str, float], key: str) -> Optional[float]:
    """The own safety distance (m) of obstacle id ``key`` in ``table`` (object id -> m, as
    bridge.yaml ``node.obstacle_d_safety_m``), None for the controller's default d_s.

    A further grounded candidate ``name#k`` (k >= 2, ``Detection.key``) is a segment grounded
    for the same name: it gets ``name``'s own d_s unless the key itself is in the table."""
    if key in table:
        return table[key]
    from safe_teleop.grounding.types import CANDIDATE_SEP

    base, sep, k = key.rpartition(CANDIDATE_SEP)
    if sep and base and k.isdigit():
        return table.get(base)
    return None


def covered_by(centre: np.ndarray, vertices: np.ndarray, margin_m: float = 0.01) -> bool:
    """Whether point ``centre`` (m, world) lies in the axis-aligned box of ``vertices`` grown by
    ``margin_m`` (a named hull covering a bystander's centre: the same object)."""
    lo = vertices.min(axis=0) - margin_m
    hi = vertices.max(axis=0) + margin_m
    return bool(np.all(centre >= lo) and np.all(centre <= hi))


class CoreAdapter:
    """Replay adapter around ``safe_teleop.controller.make_controller()``."""

    name = "core"

    def __init__(self, scene: Scene, twin: Twin, avoidance: bool) -> None:
        from safe_teleop import controller as ctl

        self.controller = ctl.make_controller(ctl.load_params(avoidance=bool(avoidance)))
        params = self.controller.params
        ee = {"left": params.left_ee_link, "right": params.right_ee_link}
        # the operator's poses may be of another frame rigidly attached to the tracked one
        # (e.g. arm_<side>_tool_link): T_world_ee = T_world_frame @ T_frame_ee
        self.T_frame_ee: Dict[str, np.ndarray] = {}
        for side, link in scene.operator.frames.items():
            if ee[side] != link:
                self.T_frame_ee[side] = rigid_offset(link, ee[side], scene.name)
        self.twin = twin
        self.names = list(self.controller.joint_names())
        self.joint_names = self.names[BASE_DOFS:]
        missing = [n for n in self.joint_names if n not in twin.joints]
        if missing:
            raise BadInput("controller joints missing in the twin: %s" % missing)
        self.pipeline = ObstaclePipeline(scene, twin) if avoidance else None
        #: own safety distances (object id -> m), as the node's ~node/obstacle_d_safety_m
        self.obstacle_d_safety: Dict[str, float] = ctl.obstacle_d_safety()
        #: the bystander layer: obstacle id -> its hull's vertices (m, world), the capsule
        #: patterns each one excludes, and what was dropped / released (events)
        self.bystanders: Dict[str, np.ndarray] = {}
        self.bystander_excluded: Dict[str, List[str]] = {}
        self.bystander_events: List[Dict[str, Any]] = []
        self.statuses: Counter = Counter()
        self.last_solve_us: Optional[float] = None
        self.min_obstacle_distance_m = float("inf")
        self.last_result: Optional[Any] = None
        self._counts_of: Optional[Any] = None  # the StepResult last_constraints was made from
        self._counts: Optional[Dict[str, int]] = None

    def q(self) -> np.ndarray:
        """The controller's q from the twin's state."""
        base = [float(v) for v in self.twin.base]
        return np.array(base + [self.twin.positions[n] for n in self.joint_names])

    def hear(self, entry: SpeechEntry, twin: Twin) -> Dict[str, Any]:
        """Run the obstacle pipeline on an utterance and update the controller's obstacles."""
        if self.pipeline is None:
            return {"t": entry.t, "skipped": "avoidance off"}
        report, add, remove = self.pipeline.hear(entry)
        for name in remove:
            self.controller.remove_obstacle(name)
        for name, (vertices, triangles) in add.items():
            self.controller.set_obstacle(name, vertices, triangles, self.d_safety_of(name))
            # a named object is no bystander: its bystander hull (centre inside) is dropped
            for key in [k for k, v in self.bystanders.items()
                        if covered_by(v.mean(axis=0), vertices)]:
                self.drop_bystander(key, "named: %s" % name, entry.t)
        report["obstacles"] = list(self.controller.obstacle_ids())
        return report

    def add_bystanders(self, d_safety_m: float, exclude: Sequence[str],
                       furniture: Tuple[str, ...] = ()) -> Dict[str, Any]:
        """The bystander layer: every object the grounding backend segments now (named or not)
        becomes an obstacle ``bystander_<k>`` with its own safety distance ``d_safety_m`` (m),
        applied to every capsule but those matching ``exclude`` (fnmatch, e.g. the hands, which
        must touch what they grasp). A report (ids, what they were meshed from, the backend)."""
        if self.pipeline is None:
            return {"skipped": "avoidance off"}
        report, meshes = self.pipeline.bystanders(furniture)
        for key, (vertices, triangles) in meshes.items():
            self.controller.set_obstacle(key, vertices, triangles, float(d_safety_m))
            self.controller.set_obstacle_excluded_capsules(key, list(exclude))
            self.bystanders[key] = vertices
            self.bystander_excluded[key] = list(exclude)
        report.update({"d_safety_m": float(d_safety_m), "excluded_capsules": list(exclude),
                       "ids": sorted(meshes)})
        return report

    def drop_bystander(self, key: str, why: str, t: float) -> None:
        """Take bystander ``key`` out of the layer (it is named, or a hand closes on it)."""
        if self.bystanders.pop(key, None) is not None:
            self.bystander_excluded.pop(key, None)
            self.controller.remove_obstacle(key)
            self.bystander_events.append({"t": round(float(t), 3), "dropped": key, "why": why})

    def grasp(self, side: str, position: np.ndarray, t: float, reach_m: float = 0.15) -> None:
        """A hand closes at ``position`` (its grasp frame, m, world): the bystander it closes on
        (the nearest hull centre within ``reach_m``) leaves the layer, as the object it holds."""
        near = [(float(np.linalg.norm(v.mean(axis=0) - position)), k)
                for k, v in self.bystanders.items()]
        near = [x for x in near if x[0] <= reach_m]
        if near:
            self.drop_bystander(min(near)[1], "%s hand closes on it" % side, t)

    def reach(self, side: str, ref: Reference, t: float, margin_m: float = 0.08) -> None:
        """The operator reaches for a bystander: the open hand's REFERENCE grasp point (``ref``
        mapped to the controller's end effector, m, world) is within ``margin_m`` of its hull's
        box. That object is the one this hand is about to grasp, so its hand capsule
        (``hand_<side>_*``) is freed from it (the arm links stay held); the hull stays until
        the hand closes on it (``grasp``)."""
        reference = np.asarray(ref.position, float)
        if side in self.T_frame_ee:
            reference = quat_to_matrix(ref.quaternion) @ self.T_frame_ee[side][:3, 3] + reference
        pattern = "hand_%s_*" % side
        for key, vertices in self.bystanders.items():
            excluded = self.bystander_excluded.get(key, [])
            if pattern in excluded or "hand_*" in excluded:
                continue
            if covered_by(reference, vertices, margin_m):
                excluded = excluded + [pattern]
                self.controller.set_obstacle_excluded_capsules(key, excluded)
                self.bystander_excluded[key] = excluded
                self.bystander_events.append({"t": round(float(t), 3), "released": key,
                                              "why": "%s hand reaches for it" % side})

    def d_safety_of(self, key: str) -> Optional[float]:
        """The own safety distance (m) of obstacle ``key`` (``own_d_safety``)."""
        return own_d_safety(self.obstacle_d_safety, key)

    def step(self, references: Dict[str, Optional[Reference]], dt: float) -> Dict[str, float]:
        for side, ref in references.items():
            if ref is None:
                continue
            T = np.eye(4)
            T[:3, :3] = quat_to_matrix(ref.quaternion)
            T[:3, 3] = ref.position
            twist = np.concatenate([ref.linear_velocity, np.zeros(3)])
            if side in self.T_frame_ee:
                T = T @ self.T_frame_ee[side]
            self.controller.set_reference(side, T, twist, bool(ref.engaged))
        q = self.q()
        result = self.controller.step(q, dt)
        self.last_result = result  # the StepResult (q_command: the certified published point)
        self.statuses[result.status] += 1
        self.last_solve_us = float(result.step_time_us)
        if result.status not in ("ok", "idle"):
            return {}
        q_new = q + np.asarray(result.qdot) * dt
        return dict(zip(self.joint_names, (float(v) for v in q_new[BASE_DOFS:])))

    @property
    def last_constraints(self) -> Optional[Dict[str, int]]:
        """``constraint_counts`` of the last step's pairs, counted when first asked for (the
        replay and the reactive operator look every few steps, not at each 500 Hz step)."""
        result = self.last_result
        if result is None:
            return None
        if self._counts_of is not result:
            self._counts = constraint_counts(result.pairs)
            self._counts_of = result
        return self._counts

    def constraints(self) -> Optional[Dict[str, int]]:
        """Velocity-damping pairs of the last step: tight self / obstacle pairs, obstacle pairs
        in the QP (closer than d_i)."""
        return self.last_constraints

    def d_influence_m(self) -> float:
        """The controller's influence distance d_i (m)."""
        return float(self.controller.params.d_influence_m)

    def solve_us(self) -> Optional[float]:
        return self.last_solve_us

    def status_counts(self) -> Dict[str, int]:
        return dict(self.statuses)
