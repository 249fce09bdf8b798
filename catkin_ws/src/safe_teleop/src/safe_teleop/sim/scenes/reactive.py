"""The reactive synthetic operator: closed loop on the twin, like a person watching the arm.

The paper's protocol: operators drove the robot WITH avoidance, saw the arm held back, went
around and finished the task; their commands were recorded and replayed WITHOUT avoidance. This
operator does the same in simulation (docs/sim.md, "The reactive operator"):

* it aims at the task's waypoints (the generator's plan: home, pre-grasp, grasp, close, lift,
  carry, place, open, retreat, home; the careless plan lifts only 2-5 cm) with a minimum-jerk
  motion of its command point per segment, at a seeded speed;
* it closes the gripper when the hand is at the grasp (within ``grasp_tol_m``, or as close as it
  gets: not moving for ``stall_s``) and opens it likewise at the place;
* it is HELD BACK when its tracking error |command - hand| exceeds ``held_error_m`` and is not
  shrinking while the controller reports a tight obstacle constraint (or a status other than
  ok); once that lasted a seeded reaction time, it reacts: it pulls its command back to the
  hand, then goes around: odd retries lift (up, over the target, down), even retries step
  sideways away from the nearest named obstacle (and a little up), each retry larger; at most
  ``max_retries`` reactions, then it keeps pushing (and the run times out: a failed task);
  detours stay under ``detour_top_m`` above the table (and under a shelf board) and in front
  of a back panel, and step around on the side with more room;
* held back near a waypoint where it does nothing with the gripper (pre-grasp, lift, carry,
  retreat, home) within ``via_accept_m``, it takes it as reached and goes on;
* the hands held back by each other (a tight left-right pair): one of them gives way (the
  crossing scenes' idle hand, else the one farther from its place) to its home and waits
  there until the other has placed its object and retreated, at most ``max_yields`` times;
* it carries the OBJECT along the plan, not the hand: when the hand closed off the grasp point
  (held beside it, at most ``3 * grasp_tol_m`` away), the object sits off the hand by as much,
  so from the lift to the place its waypoints are shifted by that offset, seen once the grasp
  is done (the object's position in the hand, as a person watching the camera sees it), and
  the object, not the hand, is put down on its place;
* the idle arm holds its home pose.

Its commands (one waypoint per tick, ``tick_hz``) are what the replay interpolates at the
control rate and what ``recorded()`` returns: the scene's operator block. Seeded and bounded:
the same scene and seed give the same commands.
"""

from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Tuple

import numpy as np

from safe_teleop.rotations import from_matrix as matrix_to_quat
from safe_teleop.sim.scenes.generator import (
    BACK_MARGIN_M,
    CEILING_MARGIN_M,
    DETOUR_TOP_M,
    REACH_X_MIN_M,
)
from safe_teleop.sim.scenes.operator import (
    GRASP_FRAMES,
    HAND_ORIENTATION,
    OperatorParams,
    _keyframes,
    _top_z,
    home_positions,
    minimum_jerk,
    task_style,
)
from safe_teleop.sim.scenes.scene import (
    OperatorSpec,
    Reference,
    Scene,
    TaskSpec,
    Waypoint,
    reference_at,
)

SIDES = ("left", "right")
REACH_X_M = (REACH_X_MIN_M, 0.85)  # detour points stay this far ahead of the base (x, m)
REACH_Y_M = 0.38  # ... and within this sideways (m)


@dataclass
class ReactiveParams:
    """The reactive operator's habits (metres, seconds)."""

    tick_hz: float = 50.0  # commands per second (recorded as the operator block)
    speed_m_s: Tuple[float, float] = (0.10, 0.16)  # mean speed of a segment, m/s
    reach_tol_m: float = 0.02  # a via point is reached when the hand is this close, m
    grasp_tol_m: float = 0.025  # close / open when the hand is this close to the target, m
    stall_s: float = 0.8  # ... or when the hand has not moved (< 5 mm) for this long, s
    gripper_pause_s: float = 0.5  # wait after closing / opening, s
    held_error_m: float = 0.03  # tracking error that counts as held back, m
    reaction_s: Tuple[float, float] = (0.3, 0.6)  # time held back before reacting, s
    lift_m: Tuple[float, float] = (0.10, 0.15)  # first lift of a detour (grows per retry), m
    side_m: Tuple[float, float] = (0.08, 0.12)  # first sidestep of a detour (grows), m
    ceiling_margin_m: float = CEILING_MARGIN_M  # keep the command this far under a shelf board, m
    max_retries: int = 4  # reactions per arm, then it keeps pushing
    detour_top_m: float = DETOUR_TOP_M  # detour points stay this far above the table top at most, m
    back_margin_m: float = BACK_MARGIN_M  # ... and this far in front of a shelf's back panel, m
    via_accept_m: float = 0.08  # held this close to a gripper-less waypoint: reached, m
    max_yields: int = 2  # times one hand gives way to the other (per run)
    max_wait_s: float = 15.0  # a hand that gave way waits at most this long, s
    settle_s: float = 0.5  # after the last waypoint, s
    timeout_factor: float = 3.0  # a run ends at this times the scripted duration + 10 s


class _Arm:
    """One arm's plan and state."""

    def __init__(self, side: str, start: np.ndarray, targets: List[Tuple[np.ndarray, str]],
                 rng: np.random.Generator, prm: ReactiveParams) -> None:
        self.side = side
        self.targets = targets  # (position, gripper action at it: "", "close", "open")
        self.index = 0
        self.rng = rng
        self.prm = prm
        self.command = start.copy()
        self.gripper = "open"
        self.seg_from = start.copy()
        self.seg_to = start.copy()
        self.seg_t0 = 0.0
        self.seg_T = 0.0
        self.vias: List[np.ndarray] = []  # detour points before the current target
        self.held_s = 0.0
        self.reaction_s = float(rng.uniform(*prm.reaction_s))
        self.retries = 0
        self.reactions: List[Dict[str, Any]] = []
        self.pause_until = 0.0
        self.still_since = 0.0
        self.last_hand: Optional[np.ndarray] = None
        self.error_hist: List[float] = []
        self.done = not targets
        self.released = False  # opened the gripper at the place
        self.wait_for: Optional[str] = None  # gave way: waits for this arm to finish
        self.wait_until = 0.0  # ... at most until then (s)
        self.accepted: List[Dict[str, Any]] = []  # waypoints taken as reached when held near
        self.close_index: Optional[int] = None  # the grasp target closed at, until carried
        self.carry_shifts: List[Dict[str, Any]] = []  # the carry's offsets (object vs plan)

    def goal(self) -> np.ndarray:
        return self.vias[0] if self.vias else self.targets[self.index][0]

    def start_segment(self, t: float, to: np.ndarray) -> None:
        self.seg_from = self.command.copy()
        self.seg_to = np.asarray(to, float).copy()
        dist = float(np.linalg.norm(self.seg_to - self.seg_from))
        self.seg_t0 = t
        self.seg_T = 0.0 if dist < 1e-6 else max(0.5, dist / float(
            self.rng.uniform(*self.prm.speed_m_s)))

    def at(self, t: float) -> np.ndarray:
        if self.seg_T <= 0.0:
            return self.seg_to.copy()
        s = float(minimum_jerk(np.array([(t - self.seg_t0) / self.seg_T]))[0])
        return self.seg_from + s * (self.seg_to - self.seg_from)


class ReactiveOperator:
    """A closed-loop operator source for ``replay.run_replay`` (see the module docstring)."""

    name = "reactive"

    def __init__(self, scene: Scene, seed: int = 0, params: Optional[ReactiveParams] = None,
                 operator_params: Optional[OperatorParams] = None,
                 named_positions: Optional[Dict[str, np.ndarray]] = None) -> None:
        self.prm = params or ReactiveParams()
        self.scene = scene
        self.frames = dict(GRASP_FRAMES)
        oprm = operator_params or OperatorParams()
        rng = np.random.default_rng(seed + 104729)
        homes = home_positions(scene)
        careless = task_style(scene, np.random.default_rng(seed + 7919), oprm)
        self.arms: Dict[str, _Arm] = {}
        self.tasks: Dict[str, TaskSpec] = {t.arm: t for t in scene.task.all()}
        for side in SIDES:
            targets: List[Tuple[np.ndarray, str]] = []
            if side in self.tasks:
                frames, grippers, _ = _keyframes(scene, oprm, rng, homes[side], self.tasks[side],
                                                 careless)
                prev = "open"
                for pos, grip in zip(frames[1:], grippers[1:]):
                    action = "" if grip == prev else ("close" if grip == "closed" else "open")
                    if action and targets and np.allclose(targets[-1][0], pos):
                        targets[-1] = (targets[-1][0], action)  # act at the point reached
                    else:
                        targets.append((np.asarray(pos, float), action))
                    prev = grip
            self.arms[side] = _Arm(side, homes[side], targets, rng, self.prm)
            if side not in self.tasks and scene.meta.get("crossing_point") is not None:
                # crossing scenes: the idle hand reaches over the carry line, holds there until
                # the working hand has released its object, then goes home
                self.arms[side] = _Arm(side, homes[side],
                                       [(np.array(scene.meta["crossing_point"], float), "wait"),
                                        (homes[side], "")], rng, self.prm)
        self.quat = {side: np.array(matrix_to_quat(HAND_ORIENTATION[side])) for side in SIDES}
        self.ceiling = _top_z(scene) + self.prm.detour_top_m
        self.x_max = scene.robot.base[0] + REACH_X_M[1]
        for obj in scene.objects:
            if obj.name == "shelf_top":
                self.ceiling = min(self.ceiling, obj.pose[2] - obj.size[2] / 2
                                   - self.prm.ceiling_margin_m)
            if obj.name == "shelf_back":
                self.x_max = min(self.x_max, obj.pose[0] - obj.size[0] / 2
                                 - self.prm.back_margin_m)
        self.homes = homes
        self.yields: List[Dict[str, Any]] = []
        self.cross_tight = False
        self.named = {}
        from safe_teleop.sim.scenes.generator import blockers

        for name in blockers(scene):
            self.named[name] = np.array(scene.object(name).pose[:3])
        if named_positions:
            self.named.update(named_positions)
        scripted = scene.scripted_operator or scene.operator
        self.max_duration_s = self.prm.timeout_factor * scripted.duration() + 10.0
        self.dt_tick = 1.0 / self.prm.tick_hz
        self.track: Dict[str, List[Waypoint]] = {side: [self._waypoint(0.0, side)]
                                                 for side in SIDES}
        self.next_tick = 0.0
        self.end_s: Optional[float] = None
        self.last_bad = 0

    # -------------------------------------------------------------------- source interface
    def _waypoint(self, t: float, side: str) -> Waypoint:
        arm = self.arms[side]
        return Waypoint(t=round(t, 6), pose=tuple(float(v) for v in arm.command)
                        + tuple(float(v) for v in self.quat[side]), engaged=True,
                        gripper=arm.gripper)

    def references(self, t: float) -> Dict[str, Optional[Reference]]:
        return {side: reference_at(self.track[side][-2:], t) for side in SIDES}

    def finished(self, t: float) -> bool:
        return (self.end_s is not None and t >= self.end_s - 1e-9) or t >= self.max_duration_s

    def observe(self, t: float, twin: Any, adapter: Any) -> None:
        """At each tick: look at the hands and the controller, decide the next command."""
        if t + 1e-9 < self.next_tick:
            return
        self.next_tick += self.dt_tick
        tight = False
        counts = getattr(adapter, "last_constraints", None) or {}
        if counts.get("active_obstacle", 0) or counts.get("active_self", 0):
            tight = True
        self.cross_tight = bool(counts.get("tight_cross", 0))
        statuses = adapter.status_counts() if hasattr(adapter, "status_counts") else {}
        bad = sum(v for k, v in statuses.items() if k not in ("ok", "idle"))
        if bad > self.last_bad:
            tight = True
        self.last_bad = bad
        t_next = t + self.dt_tick
        for side in SIDES:
            hand, _ = twin.link_pose(self.frames[side])
            arm = self.arms[side]
            if arm.close_index is not None and t >= arm.pause_until:
                self._shift_carry(arm, t, twin)
            self._decide(arm, t, t_next, np.asarray(hand, float), tight)
            self.track[side].append(self._waypoint(t_next, side))
        if self.end_s is None and all(a.done for a in self.arms.values()):
            self.end_s = t_next + self.prm.settle_s

    # ------------------------------------------------------------------------------ policy
    def _decide(self, arm: _Arm, t: float, t_next: float, hand: np.ndarray,
                tight: bool) -> None:
        prm = self.prm
        if arm.done:
            return
        moved = arm.last_hand is None or float(np.linalg.norm(hand - arm.last_hand)) > 0.005
        if moved:
            arm.last_hand = hand.copy()
            arm.still_since = t
        error = float(np.linalg.norm(arm.command - hand))
        arm.error_hist.append(error)
        arm.error_hist = arm.error_hist[-int(0.2 * prm.tick_hz) - 1:]
        if t < arm.pause_until:
            return
        if arm.wait_for is not None and not arm.vias:  # gave way: wait at home
            other = self.arms[arm.wait_for]
            if not (other.done or (other.released and other.index >= len(other.targets) - 1)
                    or t >= arm.wait_until):
                arm.start_segment(t, arm.command)
                return
            arm.wait_for = None
            arm.still_since = t
            arm.start_segment(t, arm.goal())
        target, action = arm.targets[arm.index]
        goal = arm.goal()
        segment_over = t_next >= arm.seg_t0 + arm.seg_T - 1e-9
        if segment_over and not np.allclose(arm.seg_to, goal):
            arm.start_segment(t, goal)
            segment_over = arm.seg_T <= 0.0
        # held back: error large, not shrinking, a constraint tight
        shrinking = len(arm.error_hist) > 2 and arm.error_hist[-1] < arm.error_hist[0] - 0.002
        if error > prm.held_error_m and tight and not shrinking:
            arm.held_s += self.dt_tick
        else:
            arm.held_s = max(0.0, arm.held_s - self.dt_tick)
        stuck = segment_over and t - arm.still_since > 2.0 * prm.stall_s and \
            float(np.linalg.norm(goal - hand)) > 2 * prm.reach_tol_m
        held = arm.held_s >= arm.reaction_s or stuck
        if held and arm.wait_for is None and self.cross_tight and \
                len(self.yields) < prm.max_yields and self._give_way(t, hand):
            arm.command = arm.at(t_next)
            return
        if held and not action and not arm.vias and arm.wait_for is None and \
                float(np.linalg.norm(target - hand)) < prm.via_accept_m:
            # held near a waypoint where nothing is grasped or released: close enough
            arm.accepted.append({"t": round(t, 3), "index": arm.index,
                                 "off_m": round(float(np.linalg.norm(target - hand)), 3)})
            arm.held_s = 0.0
            arm.index += 1
            if arm.index >= len(arm.targets):
                arm.done = True
                arm.index = len(arm.targets) - 1
                return
            arm.start_segment(t, arm.goal())
            arm.command = arm.at(t_next)
            return
        if held and arm.wait_for is None and arm.retries < prm.max_retries and \
                not (action and not arm.vias and float(np.linalg.norm(target - hand))
                     < 3 * prm.grasp_tol_m):
            self._react(arm, t, hand, target)
            arm.command = arm.at(t_next)
            return
        arm.command = arm.at(t_next)
        if not segment_over:
            return
        dist = float(np.linalg.norm(goal - hand))
        if arm.vias:
            if dist < prm.reach_tol_m * 2 or t - arm.still_since > prm.stall_s:
                arm.vias.pop(0)
                arm.start_segment(t, arm.goal())
            return
        still = t - arm.still_since > prm.stall_s
        if action == "wait":  # hold until every working hand has let go of its object
            if not all(a.released for a in self.arms.values() if a is not arm and a.targets
                       and any(act == "open" for _, act in a.targets)):
                return
        tol = prm.grasp_tol_m if action else prm.reach_tol_m
        if dist < tol or (still and (action or dist < 4 * prm.reach_tol_m)):
            if action == "close":
                arm.gripper = "closed"
                arm.pause_until = t + prm.gripper_pause_s
                arm.close_index = arm.index
            elif action == "open":
                arm.gripper = "open"
                arm.released = True
                arm.pause_until = t + prm.gripper_pause_s
            arm.index += 1
            arm.held_s = 0.0
            if arm.index >= len(arm.targets):
                arm.done = True
                arm.index = len(arm.targets) - 1
                return
            arm.start_segment(t, arm.goal())

    def _shift_carry(self, arm: _Arm, t: float, twin: Any) -> None:
        """The grasp is done: shift the carry's waypoints (after the grasp, up to and with the
        place) so that the object, not the hand, follows the plan. The offset is where the
        object sits in the hand vs where the plan put it (hand at the grasp point), bounded by
        ``3 * grasp_tol_m`` (the hand is then as close to the grasp as the policy lets it
        close); nothing when no object is held (the twin did not attach one)."""
        index, arm.close_index = arm.close_index, None
        task = self.tasks.get(arm.side)
        held = getattr(twin, "held", {}).get(arm.side)
        if task is None or task.pick is None or held is None or held[0] != task.pick:
            return
        hand, _ = twin.link_pose(self.frames[arm.side])
        obj, _ = twin.object_pose(task.pick)
        planned = arm.targets[index][0] - np.array(self.scene.object(task.pick).pose[:3], float)
        shift = (np.asarray(hand, float) - np.asarray(obj, float)) - planned
        norm = float(np.linalg.norm(shift))
        limit = 3.0 * self.prm.grasp_tol_m
        if norm < 1e-4:
            return
        if norm > limit:
            shift = shift * (limit / norm)
        last = next((i for i in range(index + 1, len(arm.targets))
                     if arm.targets[i][1] == "open"), None)
        if last is None:
            return
        for i in range(index + 1, last + 1):
            arm.targets[i] = (arm.targets[i][0] + shift, arm.targets[i][1])
        arm.vias = [v + shift for v in arm.vias]
        if arm.index > index:  # the segment to the next waypoint was started unshifted
            arm.start_segment(t, arm.goal())
        arm.carry_shifts.append({"t": round(t, 3), "index": index,
                                 "shift": [round(float(v), 4) for v in shift],
                                 "seen_m": round(norm, 4)})

    def _react(self, arm: _Arm, t: float, hand: np.ndarray, target: np.ndarray) -> None:
        prm = self.prm
        arm.retries += 1
        n = arm.retries
        arm.held_s = 0.0
        arm.reaction_s = float(arm.rng.uniform(*prm.reaction_s))
        lift = float(arm.rng.uniform(*prm.lift_m)) * ((n + 1) // 2)
        back = hand + 0.3 * (arm.command - hand)  # pull the command back towards the hand
        base_z = max(hand[2], target[2])
        # under a ceiling (a shelf board, the reach) a lift that gains < 3 cm steps around
        lift_kind = n % 2 == 1 and min(base_z + lift, self.ceiling) - base_z >= 0.03
        if lift_kind:  # lift: up, over the target, down
            z = min(base_z + lift, self.ceiling)
            vias = [np.array([hand[0], hand[1], z]), np.array([target[0], target[1], z])]
            kind = "lift"
        else:  # around: in front of or behind the nearest named obstacle, a little up
            side = float(arm.rng.uniform(*prm.side_m)) * max(1, n // 2)
            away = -1.0
            if self.named:
                nearest = min(self.named.values(),
                              key=lambda c: float(np.linalg.norm(c[:2] - hand[:2])))
                # the side with more room once the detour is kept within reach
                room = {a: abs(self._reachable(np.array([hand[0] + a * side, hand[1],
                                                         hand[2]]))[0] - nearest[0])
                        for a in (-1.0, 1.0)}
                away = max(room, key=lambda a: (room[a], -a))
            z = min(base_z + 0.5 * lift, self.ceiling)
            vias = [np.array([hand[0] + away * side, hand[1], z]),
                    np.array([target[0] + away * side, target[1], z])]
            kind = "around"
        vias = [self._reachable(v) for v in vias]
        arm.command = back
        arm.vias = vias + list(arm.vias)
        arm.start_segment(t, arm.goal())
        arm.reactions.append({"t": round(t, 3), "kind": kind, "retry": n,
                              "hand": [round(float(v), 3) for v in hand]})

    def _reachable(self, point: np.ndarray) -> np.ndarray:
        """Clamp a detour point to the box the hands can reach (base frame, m)."""
        bx, by, _ = self.scene.robot.base
        out = np.array(point, float)
        out[0] = min(max(out[0], bx + REACH_X_M[0]), max(self.x_max, bx + REACH_X_M[0]))
        out[1] = min(max(out[1], by - REACH_Y_M), by + REACH_Y_M)
        return out

    def _give_way(self, t: float, hand: np.ndarray) -> bool:
        """The hands hold each other back: one gives way (to its home, then waits there until
        the other has placed and retreated). The crossing scenes' idle hand gives way, else
        the hand farther from its place. False when neither can."""
        working = [a for a in self.arms.values() if not a.done and a.targets]
        if len(working) < 2:
            return False
        waiting = [a for a in working if a.targets[a.index][1] == "wait"]
        if waiting:
            arm = waiting[0]
            arm.index = len(arm.targets) - 1  # the idle hand gives up its reach and goes home
            arm.vias = []
            arm.start_segment(t, arm.goal())
            kind = "idle hand home"
        else:
            def to_place(a: _Arm) -> float:
                places = [p for p, act in a.targets[a.index:] if act == "open"]
                if not places or a.released:
                    return -1.0
                return float(np.linalg.norm(places[0] - a.command))

            candidates = [a for a in working if to_place(a) >= 0.0]
            if not candidates:
                return False
            arm = max(candidates, key=lambda a: (to_place(a), a.side == "right"))
            others = [a for a in working if a is not arm]
            arm.wait_for = others[0].side
            arm.wait_until = t + self.prm.max_wait_s
            home = self.homes[arm.side]
            arm.vias = [np.array([home[0], home[1], max(home[2], arm.command[2])])]
            arm.start_segment(t, arm.goal())
            kind = "wait at home"
        arm.held_s = 0.0
        for a in working:
            a.held_s = 0.0
        self.yields.append({"t": round(t, 3), "side": arm.side, "kind": kind})
        return True

    # ---------------------------------------------------------------------------- results
    def recorded(self) -> OperatorSpec:
        """The commands so far as an operator block (one waypoint per tick)."""
        tracks = {side: _dedupe(self.track[side]) for side in SIDES}
        return OperatorSpec(rate_hz=self.prm.tick_hz, frames=dict(self.frames),
                            left=tracks["left"], right=tracks["right"])

    def report(self) -> Dict[str, Any]:
        return {"finished": all(a.done for a in self.arms.values()),
                "retries": {s: a.retries for s, a in self.arms.items() if a.targets},
                "reactions": {s: a.reactions for s, a in self.arms.items() if a.reactions},
                "accepted": {s: a.accepted for s, a in self.arms.items() if a.accepted},
                "carry_shifts": {s: a.carry_shifts for s, a in self.arms.items()
                                 if a.carry_shifts},
                "yields": list(self.yields),
                "end_s": round(self.end_s, 3) if self.end_s is not None else None,
                "timed_out": self.end_s is None}


def _dedupe(track: List[Waypoint]) -> List[Waypoint]:
    out: List[Waypoint] = []
    for w in track:
        if out and w.t <= out[-1].t + 1e-9:
            out[-1] = w
        else:
            out.append(w)
    return out


def record_reactive(scene: Scene, seed: int = 0) -> Scene:
    """A copy of ``scene`` whose operator block is the reactive operator's recorded commands
    (closed loop on the twin with avoidance, the C++ controller at the replay's rate)."""
    import copy

    from safe_teleop.sim.evaluation.replay import ReplayParams, run_replay

    source = ReactiveOperator(scene, seed=seed)
    result, _, _ = run_replay(scene, avoidance=True, params=ReplayParams(controller="core"),
                              source=source)
    out = copy.deepcopy(scene)
    if out.scripted_operator is None:
        out.scripted_operator = copy.deepcopy(scene.operator)
    out.operator = source.recorded()
    out.meta["reactive"] = {k: v for k, v in result["operator"].items() if k != "reactions"}
    return out
