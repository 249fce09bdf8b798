"""Seeded generator of cluttered, narrow pick-and-place scenes.

A scene is a table or a shelf (a cabinet with a top board and a back panel) in front of the
robot, 4-8 objects of varied shapes and colours on it, one object to pick and a place to put it
on the other side of the working arm, with one or two "blockers" standing on the straight line
between them: the objects the operator will name ("avoid the red sauce bottle").

World frame: x forward from the robot, y to its left, z up; the robot's base_footprint is at the
origin. Metres, radians. The same seed always gives the same scene (numpy default_rng).
"""

import math
from dataclasses import dataclass
from typing import Dict, List, Optional, Tuple

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.sim.scene import ObjectSpec, OperatorSpec, RobotSpec, Scene, SpeechEntry, TaskSpec

# name, shape, description, rgba, size ranges (box: sx sy sz; cylinder: r h; sphere: r)
CATALOG: List[Tuple[str, str, str, Tuple[float, ...], List[Tuple[float, float]]]] = [
    ("ketchup", "cylinder", "red sauce bottle", (0.80, 0.08, 0.08, 1),
     [(0.028, 0.035), (0.17, 0.22)]),
    ("mustard", "cylinder", "yellow mustard bottle", (0.95, 0.80, 0.10, 1),
     [(0.028, 0.035), (0.16, 0.21)]),
    ("soda", "cylinder", "blue soda can", (0.10, 0.25, 0.85, 1), [(0.032, 0.034), (0.12, 0.13)]),
    ("mug", "cylinder", "white mug", (0.93, 0.93, 0.93, 1), [(0.040, 0.045), (0.09, 0.10)]),
    ("thermos", "cylinder", "gray thermos", (0.50, 0.50, 0.52, 1), [(0.035, 0.040), (0.22, 0.26)]),
    ("cereal", "box", "orange cereal box", (0.95, 0.50, 0.08, 1),
     [(0.05, 0.07), (0.14, 0.19), (0.20, 0.26)]),
    ("sugar", "box", "white sugar box", (0.96, 0.96, 0.90, 1),
     [(0.04, 0.05), (0.08, 0.10), (0.16, 0.18)]),
    ("crate", "box", "green crate", (0.15, 0.60, 0.20, 1),
     [(0.10, 0.14), (0.10, 0.14), (0.10, 0.14)]),
    ("toolbox", "box", "yellow toolbox", (0.95, 0.85, 0.05, 1),
     [(0.08, 0.10), (0.16, 0.20), (0.10, 0.13)]),
    ("brick", "box", "purple block", (0.50, 0.15, 0.60, 1),
     [(0.05, 0.07), (0.05, 0.07), (0.05, 0.07)]),
    ("tea", "box", "brown tea box", (0.50, 0.30, 0.12, 1),
     [(0.06, 0.08), (0.06, 0.08), (0.12, 0.15)]),
    ("ball", "sphere", "red ball", (0.90, 0.15, 0.15, 1), [(0.035, 0.045)]),
    ("orange", "sphere", "orange", (1.00, 0.55, 0.05, 1), [(0.035, 0.040)]),
    ("apple", "sphere", "green apple", (0.40, 0.80, 0.20, 1), [(0.035, 0.040)]),
]
# objects that make good picks (graspable from the front) and good blockers (tall)
PICKABLE = ("soda", "mug", "brick", "ball", "orange", "apple", "tea", "sugar")
BLOCKERS = ("ketchup", "mustard", "thermos", "cereal", "toolbox", "sugar", "tea", "crate")

TABLE_FRONT_X_M = 0.42  # distance from the robot's base origin to the table's front edge, m


@dataclass
class GeneratorParams:
    """Ranges of the generated scenes (metres)."""

    n_objects_min: int = 4
    n_objects_max: int = 8
    shelf_probability: float = 0.3
    table_height_m: Tuple[float, float] = (0.70, 0.76)
    footprint_gap_m: float = 0.02  # minimum gap between object footprints, m
    pick_clearance_m: float = 0.07  # free radius around the picked object, m


def _size(rng: np.random.Generator, ranges: List[Tuple[float, float]]) -> Tuple[float, ...]:
    return tuple(round(float(rng.uniform(a, b)), 3) for a, b in ranges)


def _footprint_radius(shape: str, size: Tuple[float, ...]) -> float:
    if shape == "box":
        return 0.5 * math.hypot(size[0], size[1])
    return size[0]


def _height(shape: str, size: Tuple[float, ...]) -> float:
    return {"box": lambda: size[2], "cylinder": lambda: size[1],
            "sphere": lambda: 2 * size[0]}[shape]()


def _quat_yaw(yaw: float) -> Tuple[float, float, float, float]:
    return (0.0, 0.0, round(math.sin(yaw / 2), 5), round(math.cos(yaw / 2), 5))


def _furniture(rng: np.random.Generator, shelf: bool, top_z: float) -> Tuple[List[ObjectSpec],
                                                                             float, float]:
    """The table (or shelf) boxes; returns them, the depth (x) and width (y) of the top, m."""
    depth = round(float(rng.uniform(0.45, 0.60)), 3)
    width = round(float(rng.uniform(1.0, 1.3)), 3)
    cx = TABLE_FRONT_X_M + depth / 2
    wood = (0.55, 0.38, 0.22, 1.0)
    if not shelf:
        return [ObjectSpec("table", "box", (cx, 0.0, top_z / 2, 0, 0, 0, 1), (depth, width, top_z),
                           wood, "wooden table")], depth, width
    gap = round(float(rng.uniform(0.38, 0.45)), 3)  # free height under the top board, m
    board = 0.03
    white = (0.85, 0.85, 0.82, 1.0)
    parts = [
        ObjectSpec("shelf", "box", (cx, 0.0, top_z / 2, 0, 0, 0, 1), (depth, width, top_z), wood,
                   "wooden shelf"),
        ObjectSpec("shelf_top", "box", (cx, 0.0, top_z + gap + board / 2, 0, 0, 0, 1),
                   (depth, width, board), white, "shelf board"),
        ObjectSpec("shelf_back", "box", (cx + depth / 2 + board / 2, 0.0, top_z + gap / 2, 0, 0,
                                         0, 1), (board, width, gap), white, "shelf back panel"),
    ]
    return parts, depth, width


def generate_scene(seed: int, params: Optional[GeneratorParams] = None,
                   name: Optional[str] = None) -> Scene:
    """A cluttered pick-and-place scene for ``seed`` (no operator yet: see operator.py)."""
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise BadInput("seed must be a non-negative integer, got %r" % (seed,))
    prm = params or GeneratorParams()
    rng = np.random.default_rng(seed)
    shelf = bool(rng.uniform() < prm.shelf_probability)
    top_z = round(float(rng.uniform(*prm.table_height_m)), 3)
    furniture, depth, width = _furniture(rng, shelf, top_z)
    arm = "right" if rng.uniform() < 0.6 else "left"
    sign = -1.0 if arm == "right" else 1.0  # the arm's side of the robot (y)
    x_lo, x_hi = TABLE_FRONT_X_M + 0.08, TABLE_FRONT_X_M + min(depth - 0.08, 0.30)

    placed: List[Tuple[float, float, float]] = []  # x, y, footprint radius

    def free(x: float, y: float, r: float, extra: float = 0.0) -> bool:
        return all(math.hypot(x - px, y - py) > r + pr + prm.footprint_gap_m + extra
                   for px, py, pr in placed)

    def make(entry, x: float, y: float) -> ObjectSpec:
        cname, shape, desc, rgba, ranges = entry
        size = _size(rng, ranges)
        z = top_z + _height(shape, size) / 2 + 0.001
        yaw = float(rng.uniform(-0.6, 0.6)) if shape == "box" else 0.0
        return ObjectSpec(cname, shape, (round(x, 4), round(y, 4), round(z, 4)) + _quat_yaw(yaw),
                          size, rgba, desc)

    catalog = {c[0]: c for c in CATALOG}
    pick_name = str(rng.choice(PICKABLE))
    blocker_pool = [b for b in BLOCKERS if b != pick_name]
    n_blockers = 1 if rng.uniform() < 0.5 else 2
    blocker_names = [str(b) for b in rng.choice(blocker_pool, size=n_blockers, replace=False)]

    # pick on the arm's side, place across the body, blockers on the line between
    x_line = round(float(rng.uniform(x_lo, x_hi)), 3)
    y_pick = sign * float(rng.uniform(0.26, 0.34))
    y_place = -sign * float(rng.uniform(0.04, 0.12))
    objects: List[ObjectSpec] = []
    pick = make(catalog[pick_name], x_line, y_pick)
    objects.append(pick)
    pick_r = _footprint_radius(pick.shape, pick.size)
    placed.append((pick.pose[0], pick.pose[1], pick_r + prm.pick_clearance_m))
    place_r = pick_r + 0.04
    on_line: List[str] = []
    for bname in blocker_names:
        for _ in range(80):
            y = float(rng.uniform(min(y_pick, y_place), max(y_pick, y_place)))
            x = x_line + float(rng.uniform(-0.02, 0.02))
            obj = make(catalog[bname], x, y)
            r = _footprint_radius(obj.shape, obj.size)
            if free(x, y, r) and abs(y - y_place) > r + place_r:
                objects.append(obj)
                placed.append((x, y, r))
                on_line.append(bname)
                break
    place_xyz = (x_line, round(y_place, 4), round(top_z + _height(pick.shape, pick.size) / 2
                                                   + 0.01, 4))
    placed.append((x_line, y_place, place_r))
    # clutter: the rest, anywhere on the top that is free, not on the pick-place line
    n_total = int(rng.integers(prm.n_objects_min, prm.n_objects_max + 1))
    others = [c for c in CATALOG if c[0] not in [o.name for o in objects]]
    rng.shuffle(others)
    y_max = width / 2 - 0.08
    # keep the clutter away from where the hands wait (home, above the front edge)
    for sgn in (-1.0, 1.0):
        placed.append((TABLE_FRONT_X_M + 0.08, sgn * 0.30, 0.10))
    for entry in others:
        if len(objects) >= n_total:
            break
        for _ in range(60):
            x = float(rng.uniform(x_lo, TABLE_FRONT_X_M + depth - 0.08))
            y = float(rng.uniform(-y_max, y_max))
            obj = make(entry, x, y)
            r = _footprint_radius(obj.shape, obj.size)
            if free(x, y, r):
                objects.append(obj)
                placed.append((x, y, r))
                break
    speech = [SpeechEntry(t=round(0.5 + 0.6 * k, 2), text="avoid the %s" % (
        catalog[b].__getitem__(2) if (seed + k) % 3 else b))
        for k, b in enumerate(on_line)]
    robot = RobotSpec("tiago_dual", (0.0, 0.0, 0.0),
                      {"torso_lift_joint": 0.30, "head_1_joint": 0.0, "head_2_joint": -0.75})
    return Scene(robot=robot, objects=furniture + objects, speech=speech,
                 operator=OperatorSpec(), task=TaskSpec(arm=arm, pick=pick.name,
                                                        place=place_xyz),
                 name=name or "pick_place_%03d" % seed)


def blockers(scene: Scene) -> List[str]:
    """The objects the scene's speech names (canonical names), in speech order."""
    by_desc: Dict[str, str] = {o.description: o.name for o in scene.objects}
    names = []
    for entry in scene.speech:
        phrase = (entry.text or "").replace("avoid the ", "").strip()
        name = by_desc.get(phrase, phrase)
        if name in [o.name for o in scene.objects]:
            names.append(name)
    return names
