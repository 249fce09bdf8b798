"""Seeded generator of cluttered, narrow pick-and-place scenes, built by design.

A scene is a table or a shelf (a cabinet with a top board and a back panel) in front of the
robot, one or two pick-and-place tasks, the objects the operator's careless path goes through
(placed there on purpose, and named in the speech because they were placed there), and
distractors that nobody names, some near the path and some far from it. Nothing here replays a
path: what is named follows from where the generator put it.

The seed fixes the kind (``KIND_CYCLE[seed % 8]``) and the language of the speech (seeds with
``seed % 5 == 4``: Spanish, French, Italian in turn), as declared in docs/sim.md ("The pilot
study's evaluation set and goals"):

* ``reach``: table, one arm, pick on its side, place just across the body's midline, 1-2 named
  objects standing on the carry line;
* ``shelf``: the same under a shelf's top board (the free height above the hands is small);
* ``crossing``: the working arm places beyond the other hand's side, across the body, in front
  of and under the other hand, which holds;
* ``both_arms``: each arm picks on its own side and places near the middle at the same time,
  each with a named object on its carry line;
* ``careful``: as reach, but the scripted operator lifts over the named objects.

World frame: x forward from the robot, y to its left, z up; the robot's base_footprint is at the
origin. Metres, radians. The same seed always gives the same scene (numpy default_rng).
"""

import math
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.rotations import from_yaw
from safe_teleop.sim.scenes.scene import (
    ObjectSpec,
    OperatorSpec,
    RobotSpec,
    Scene,
    SpeechEntry,
    TaskSpec,
)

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
KIND_CYCLE = ("reach", "shelf", "crossing", "both_arms", "reach", "careful", "shelf", "crossing")
LANGUAGE_CYCLE = ("es", "fr", "it")
# what an operator says to have a blocker avoided, per language (English: description or name,
# alternating). Every phrase resolves to its object with the lexicon parser (tested).
PHRASES: Dict[str, Dict[str, str]] = {
    "es": {"ketchup": "evita el kétchup", "mustard": "evita la mostaza",
           "thermos": "evita el termo gris", "cereal": "evita la caja de cereales naranja",
           "toolbox": "evita el toolbox amarillo", "sugar": "evita la caja de azúcar blanca",
           "tea": "evita la caja marrón", "crate": "evita la caja verde"},
    "fr": {"ketchup": "évite le ketchup", "mustard": "évite la moutarde",
           "thermos": "évite le thermos gris", "cereal": "évite la boîte de céréales orange",
           "toolbox": "évite le toolbox jaune", "sugar": "évite la boîte de sucre blanche",
           "tea": "évite la boîte de thé marron", "crate": "évite la boîte verte"},
    "it": {"ketchup": "evita il ketchup", "mustard": "evita la senape",
           "thermos": "evita il thermos grigio", "cereal": "evita la scatola di cereali arancione",
           "toolbox": "evita il toolbox giallo", "sugar": "evita la scatola di zucchero bianca",
           "tea": "evita la scatola marrone", "crate": "evita la scatola verde"},
}
CATALOG_BY_NAME = {c[0]: c for c in CATALOG}


class SynthesisError(BadInput):
    """The generator cannot build a scene for this seed (the message says why)."""


@dataclass
class GeneratorParams:
    """Ranges of the generated scenes (metres)."""

    n_objects_min: int = 5
    n_objects_max: int = 8
    table_height_m: Tuple[float, float] = (0.70, 0.76)
    footprint_gap_m: float = 0.02  # minimum gap between object footprints, m
    pick_clearance_m: float = 0.05  # free radius around the picked object, m
    hand_half_width_m: float = 0.06  # half width of the hand (with its payload) along a path, m
    on_path_m: float = 0.02  # a named object's centre is at most this far off its carry line, m
    near_band_m: Tuple[float, float] = (0.05, 0.10)  # a near distractor's gap to a path, m
    keep_out_margin_m: float = 0.05  # minimum gap of every distractor to every hand path, m
    # a named object stands at least this plus its footprint radius from the pick and the place
    # (xy, m): room for the hand there with avoidance on (the controller's hand capsule radius
    # 0.112 m + d_s 0.03 m); closer, the task is impossible by design
    hand_clear_m: float = 0.14
    # the y range of a pick on its arm's side (|y|, m)
    pick_y_m: Tuple[float, float] = (0.36, 0.44)
    # version 2: a named object's footprint radius is grown by the hull's sideways growth
    # (HULL_GROWTH_SIDE_M of its shape) where hand_clear_m is checked
    hull_growth: bool = False


# version 2 (docs/sim.md "Generator version 2"): what the `complete` meshes add around an object
# seen from the head camera, measured on development seeds 100-107 (v1 layouts, 9 hulls):
# sideways (y) up to 0.047 m (cylinders 0.020-0.022, boxes 0.013-0.047), on top <= 0.007 m,
# in front <= 0.003 m, behind (along the line of sight) 0.07-0.14 m past the footprint
HULL_GROWTH_SIDE_M = {"cylinder": 0.025, "sphere": 0.025, "box": 0.05}
HULL_GROWTH_TOP_M = 0.01
HULL_GROWTH_BACK_M = 0.15
HAND_CAPSULE_RADIUS_M = 0.112  # config/capsules.yaml hand_<side>_safety_box, m
D_SAFETY_M = 0.03  # config/bridge.yaml controller.d_safety_m, m
GENERATOR_VERSIONS = (1, 2)


def check_version(version: int) -> int:
    """``version`` if it is a generator version (GENERATOR_VERSIONS), else BadInput."""
    if version not in GENERATOR_VERSIONS:
        raise BadInput("generator version must be one of %s, got %r" % (GENERATOR_VERSIONS,
                                                                         version))
    return version


def default_params(version: int = 1) -> GeneratorParams:
    """The generator's ranges of ``version``: version 2 counts the hull's sideways growth
    where ``hand_clear_m`` (capsule radius + d_s) is checked and draws the picks further out,
    so that a named object still fits on a carry line."""
    if check_version(version) == 1:
        return GeneratorParams()
    return GeneratorParams(hand_clear_m=HAND_CAPSULE_RADIUS_M + D_SAFETY_M,
                           hull_growth=True, pick_y_m=(0.40, 0.48))


def scene_kind(seed: int) -> str:
    """The kind of scene of ``seed`` (docs/sim.md: fixed by the seed)."""
    return KIND_CYCLE[seed % len(KIND_CYCLE)]


def scene_language(seed: int) -> str:
    """The language of the speech of ``seed``: en, or es/fr/it for seeds with seed % 5 == 4."""
    return LANGUAGE_CYCLE[(seed // 5) % len(LANGUAGE_CYCLE)] if seed % 5 == 4 else "en"


def phrase(name: str, language: str, k: int) -> str:
    """The utterance naming catalog object ``name`` (k-th utterance of the scene)."""
    if language != "en":
        return PHRASES[language][name]
    entry = CATALOG_BY_NAME[name]
    return "avoid the %s" % (entry[2] if k % 2 == 0 else name)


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
    x, y, z, w = (round(float(v), 5) for v in from_yaw(yaw))
    return (x, y, z, w)


def segment_distance(p: Sequence[float], a: Sequence[float], b: Sequence[float]) -> float:
    """Distance (m) in the plane from point ``p`` to the segment ``a``-``b``."""
    p, a, b = (np.asarray(v, float)[:2] for v in (p, a, b))
    ab = b - a
    s = 0.0 if float(ab @ ab) < 1e-12 else float(np.clip((p - a) @ ab / (ab @ ab), 0.0, 1.0))
    return float(np.linalg.norm(a + s * ab - p))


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
    gap = round(float(rng.uniform(0.40, 0.46)), 3)  # free height under the top board, m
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


# home grasp-frame positions of the hands, relative to the robot and the top (operator.py)
HOME_X_M, HOME_Y_M, HOME_DZ_M = 0.50, 0.30, 0.26


def generate_scene(seed: int, params: Optional[GeneratorParams] = None,
                   name: Optional[str] = None, version: int = 1, attempt: int = 0) -> Scene:
    """The scene of ``seed`` (no operator yet: see operator.py).

    ``version`` 1 is the generator of the frozen evaluation set (seeds 0-31), unchanged;
    version 2 draws layout ``attempt`` of the seed (``numpy default_rng([seed, 2, attempt])``),
    records ``meta.generator_version`` and ``meta.attempt``, and rejects a layout without a
    passage for the hand over, in front of or behind each named object (``carry_passages``;
    the checks that need the robot are operator.generate_with_operator's).

    Raises SynthesisError (a BadInput) naming the reason when the seed cannot be built.
    """
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise BadInput("seed must be a non-negative integer, got %r" % (seed,))
    check_version(version)
    prm = params or default_params(version)
    rng = np.random.default_rng(seed if version == 1 else [seed, 2, int(attempt)])
    kind, language = scene_kind(seed), scene_language(seed)
    top_z = round(float(rng.uniform(*prm.table_height_m)), 3)
    furniture, depth, width = _furniture(rng, kind == "shelf", top_z)
    first = "right" if rng.uniform() < 0.6 else "left"
    arms = [first, "left" if first == "right" else "right"] if kind == "both_arms" else [first]
    x_lo, x_hi = TABLE_FRONT_X_M + 0.16, TABLE_FRONT_X_M + min(depth - 0.10, 0.32)
    y_max = width / 2 - 0.08

    placed: List[Tuple[float, float, float]] = []  # x, y, footprint radius

    def free(x: float, y: float, r: float) -> bool:
        return all(math.hypot(x - px, y - py) > r + pr + prm.footprint_gap_m
                   for px, py, pr in placed)

    def make(entry, x: float, y: float) -> ObjectSpec:
        cname, shape, desc, rgba, ranges = entry
        size = _size(rng, ranges)
        z = top_z + _height(shape, size) / 2 + 0.001
        yaw = float(rng.uniform(-0.6, 0.6)) if shape == "box" else 0.0
        return ObjectSpec(cname, shape, (round(x, 4), round(y, 4), round(z, 4)) + _quat_yaw(yaw),
                          size, rgba, desc)

    objects: List[ObjectSpec] = []
    tasks: List[TaskSpec] = []
    named: List[str] = []
    # the hand paths (xy segments) every distractor keeps clear of
    paths: List[Tuple[np.ndarray, np.ndarray]] = []
    lines = sorted(rng.uniform(x_lo, x_hi, size=len(arms)))
    for i, arm in enumerate(arms):
        sign = -1.0 if arm == "right" else 1.0  # the arm's side of the robot (y)
        taken = [o.name for o in objects]
        pick_name = str(rng.choice([p for p in PICKABLE if p not in taken]))
        # both arms: one carries along the near line, the other along the far one, each from
        # its own side to near the middle; otherwise from the arm's side to just across the
        # middle (the fingers-forward hand reaches ~0.05 m across, docs/sim.md)
        x_line = round(float(lines[i] if kind != "both_arms" else (x_lo, x_hi)[i]), 3)
        if kind == "both_arms":
            y_pick, y_place = sign * float(rng.uniform(*prm.pick_y_m)), sign * float(
                rng.uniform(0.0, 0.04))
        else:
            y_pick, y_place = sign * float(rng.uniform(*prm.pick_y_m)), -sign * float(
                rng.uniform(-0.02, 0.04))
        pick = make(CATALOG_BY_NAME[pick_name], x_line, y_pick)
        pick_r = _footprint_radius(pick.shape, pick.size)
        if not free(pick.pose[0], pick.pose[1], pick_r + prm.pick_clearance_m):
            raise SynthesisError("seed %d: no room for the %s arm's pick (%s)" % (seed, arm,
                                                                                   pick_name))
        objects.append(pick)
        placed.append((pick.pose[0], pick.pose[1], pick_r + prm.pick_clearance_m))
        place_r = pick_r + 0.02
        n_named_before = len(named)
        n_blockers = 1 if kind == "both_arms" or rng.uniform() < 0.5 else 2
        pool = [b for b in BLOCKERS if b not in [o.name for o in objects]]
        # blockers in a seeded order; one that does not fit on this line makes way for the next
        for bname in [str(b) for b in rng.permutation(pool)]:
            if len(named) - n_named_before >= n_blockers:
                break
            for _ in range(120):
                y = float(rng.uniform(min(y_pick, y_place), max(y_pick, y_place)))
                x = x_line + float(rng.uniform(-prm.on_path_m, prm.on_path_m))
                obj = make(CATALOG_BY_NAME[bname], x, y)
                r = _footprint_radius(obj.shape, obj.size)
                rg = r + (HULL_GROWTH_SIDE_M[obj.shape] if prm.hull_growth else 0.0)
                if (free(x, y, r) and abs(y - y_place) > max(r + place_r, rg + prm.hand_clear_m)
                        and abs(y - y_pick) > rg + prm.hand_clear_m):
                    objects.append(obj)
                    placed.append((x, y, r))
                    named.append(bname)
                    break
        if len(named) == n_named_before and (kind != "both_arms" or i == len(arms) - 1
                                             and not named):
            raise SynthesisError("seed %d: no room for a named object on the %s arm's carry "
                                 "line (%.2f m long)" % (seed, arm, abs(y_pick - y_place)))
        place_xyz = (x_line, round(y_place, 4),
                     round(top_z + _height(pick.shape, pick.size) / 2 + 0.01, 4))
        placed.append((x_line, y_place, place_r))
        tasks.append(TaskSpec(arm=arm, pick=pick.name, place=place_xyz))
        home = np.array([HOME_X_M, sign * HOME_Y_M])
        pre = np.array([x_line - 0.12, y_pick])
        paths += [(np.array([x_line, y_pick]), np.array([x_line, y_place])),  # carry
                  (pre, np.array([x_line, y_pick])),  # approach
                  (home, pre),  # reach
                  (np.array([x_line - 0.12, y_place]), np.array([x_line, y_place])),  # retreat
                  (np.array([x_line - 0.12, y_place]), home)]  # home
    crossing_point = None
    for other in ("left", "right"):  # the hands wait above the front edge
        if other not in arms:
            s = 1.0 if other == "left" else -1.0
            home = np.array([HOME_X_M, s * HOME_Y_M])
            if kind == "crossing":
                # the idle hand reaches over the carry line to just across the middle, above
                # where the working hand passes: the hands' paths cross
                crossing_point = [round(float(rng.uniform(0.52, 0.58)), 3),
                                  round(-s * float(rng.uniform(0.0, 0.04)), 3),
                                  round(top_z + float(rng.uniform(0.28, 0.32)), 3)]
                paths.append((home, np.array(crossing_point[:2])))
            else:
                paths.append((home, home))

    def gap_to_paths(x: float, y: float, r: float) -> float:
        return min(segment_distance((x, y), a, b) for a, b in paths) - r - prm.hand_half_width_m

    # distractors: never named, never on a hand path; at least one near a path, one far
    n_total = int(rng.integers(prm.n_objects_min, prm.n_objects_max + 1))
    others = [c for c in CATALOG if c[0] not in [o.name for o in objects]]
    rng.shuffle(others)
    near: List[str] = []
    far: List[str] = []
    for entry in others:
        if len(objects) - len(named) - len(arms) >= n_total - 3 and near and far:
            break
        want_near = (not near) or (bool(far) and rng.uniform() < 0.5)
        for _ in range(200):
            x = float(rng.uniform(TABLE_FRONT_X_M + 0.06, TABLE_FRONT_X_M + depth - 0.06))
            y = float(rng.uniform(-y_max, y_max))
            obj = make(entry, x, y)
            r = _footprint_radius(obj.shape, obj.size)
            gap = gap_to_paths(x, y, r)
            if gap < prm.keep_out_margin_m or not free(x, y, r):
                continue
            is_near = prm.near_band_m[0] <= gap <= prm.near_band_m[1]
            if want_near != is_near:
                continue
            objects.append(obj)
            placed.append((x, y, r))
            (near if is_near else far).append(obj.name)
            break
    if not near or not far:
        raise SynthesisError("seed %d: no room for a near and a far distractor (near %s, far %s)"
                             % (seed, near, far))
    speech = [SpeechEntry(t=round(0.5 + 0.6 * k, 2), text=phrase(b, language, k + seed))
              for k, b in enumerate(named)]
    robot = RobotSpec("tiago_dual", (0.0, 0.0, 0.0),
                      {"torso_lift_joint": 0.30, "head_1_joint": 0.0, "head_2_joint": -0.75})
    task = tasks[0]
    task.also = tasks[1:]
    meta = {"seed": seed, "kind": kind, "language": language,
            "style": "careful" if kind == "careful" else "careless", "named": list(named),
            "distractors_near": near, "distractors_far": far}
    if crossing_point is not None:
        meta["crossing_point"] = crossing_point
    if version != 1:
        meta["generator_version"] = int(version)
        meta["attempt"] = int(attempt)
    scene = Scene(robot=robot, objects=furniture + objects, speech=speech,
                  operator=OperatorSpec(), task=task, name=name or "pick_place_%03d" % seed,
                  meta=meta)
    if version != 1:
        blocked = [p for p in carry_passages(scene) if not p["open"]]
        if blocked:
            raise LayoutRejected("seed %d attempt %d: no passage for the hand past %s"
                                 % (seed, attempt, ", ".join(
                                     "%s (%s)" % (p["object"], p["why"]) for p in blocked)))
    return scene


class LayoutRejected(SynthesisError):
    """Version 2: this layout of the seed violates a check (the next attempt is drawn)."""


# the reactive operator's bounds, defined here (sim/scenes/reactive.py's ReactiveParams defaults and
# REACH_X_M read them) so that the passage check and the operator share one set of numbers
DETOUR_TOP_M = 0.45  # detours stay this far above the table top at most, m
CEILING_MARGIN_M = 0.12  # ... this far under a shelf board, m
BACK_MARGIN_M = 0.15  # ... this far in front of a shelf's back panel, m
REACH_X_MIN_M = 0.45  # ... and this far ahead of the base at least (x), m


def carry_passages(scene: Scene) -> List[Dict[str, Any]]:
    """Version 2 check (c): for each named object on a carry line, is there a way for the hand
    capsule (radius r = 0.112 m, kept d_s = 0.03 m off the object's hull, the hull grown by its
    measured growth) past it within the operator's bounds? Over it, in front of it (towards the
    robot) or behind it. World frame, m. One dict per named object: ``object``, ``open``, and
    per way the room it leaves (m, >= 0: open) and ``why`` when none is open.

    * over: the grasp frame (the capsule's axis) must rise to top + growth_top + r + d_s, under
      ceiling = min(top of the table + 0.45, board underside - max(0.12, r + d_s));
    * in front: centre x - footprint radius - r - d_s >= 0.45 (the nearest x the hands reach;
      the hull grows <= 3 mm in front);
    * behind: centre x + footprint radius + growth_back + r + d_s <= back panel - 0.15 (no
      shelf: the table's far edge - 0.10, where the picks end).
    """
    top = next(o.pose[2] + o.size[2] / 2 for o in scene.objects if o.name in ("table",
                                                                               "shelf"))
    table = next(o for o in scene.objects if o.name in ("table", "shelf"))
    clear = HAND_CAPSULE_RADIUS_M + D_SAFETY_M
    ceiling = top + DETOUR_TOP_M
    x_max = table.pose[0] + table.size[0] / 2 - 0.10
    for obj in scene.objects:
        if obj.name == "shelf_top":
            ceiling = min(ceiling, obj.pose[2] - obj.size[2] / 2 - max(CEILING_MARGIN_M,
                                                                       clear))
        if obj.name == "shelf_back":
            x_max = obj.pose[0] - obj.size[0] / 2 - BACK_MARGIN_M
    out = []
    for name in scene.meta.get("named", []):
        obj = scene.object(name)
        r = _footprint_radius(obj.shape, obj.size)
        obj_top = obj.pose[2] + _height(obj.shape, obj.size) / 2
        ways = {"over_m": round(ceiling - (obj_top + HULL_GROWTH_TOP_M + clear), 4),
                "front_m": round(obj.pose[0] - r - clear - REACH_X_MIN_M, 4),
                "behind_m": round(x_max - (obj.pose[0] + r + HULL_GROWTH_BACK_M + clear), 4)}
        entry: Dict[str, Any] = {"object": name, "open": max(ways.values()) >= 0.0}
        entry.update(ways)
        if not entry["open"]:
            entry["why"] = "over %.3f, front %.3f, behind %.3f m short" % (
                -ways["over_m"], -ways["front_m"], -ways["behind_m"])
        out.append(entry)
    return out


def blockers(scene: Scene) -> List[str]:
    """The objects the scene's speech names (canonical names, speech order).

    The generator's own record (``meta.named``) when there is one, else the objects whose
    description or name follows "avoid the" in an English utterance."""
    if scene.meta.get("named") is not None:
        return [str(n) for n in scene.meta["named"]]
    by_desc: Dict[str, str] = {o.description: o.name for o in scene.objects}
    names = []
    for entry in scene.speech:
        said = (entry.text or "").replace("avoid the ", "").strip()
        name = by_desc.get(said, said)
        if name in [o.name for o in scene.objects]:
            names.append(name)
    return names
