"""The grounding evaluation and development sets: rendered twin scenes + phrases + expected object.

Each set is one JSON file (``grounding/data/ground_{eval,dev}.json`` here) written once by
``write_set`` and then frozen: the evaluation file is never regenerated or edited to make a
backend pass. A set holds scenes and cases:

* scenes: the objects of a pick-and-place scene (world frame, as in the scene file) and the
  robot's joints, so the twin renders the same frame (head camera, 640x480) every time. The eval
  set takes every committed scene file (``scenes/*.yaml``) plus random clutter scenes (1-8
  catalog objects, colours jittered, some placed against each other); the dev set takes other
  generator seeds and other clutter seeds. Seeds never overlap.
* cases: one phrase each, the kind of phrase, and the object it means (``expected``, a scene
  object name) or ``null`` with the reason when the phrase must not be grounded (two objects fit
  it equally, or the object it names is not in the scene).

Expected objects are written from the scene's intent, never from a backend's output:

* ``description``: the object's own description ("the red sauce bottle");
* ``name``: its canonical name ("the ketchup"), grounded with the known-objects table
  (name + description), as the parser's output is in the live graph;
* ``colour``: "the red one" means the only object of that colour; two -> must not ground;
* ``colour_shape``: "the red cylinder" (box / cylinder / ball);
* ``position``: "the box on the left", "the nearest ball", "the biggest box", "the red one on
  the right": the extreme member of the group (all boxes, all red objects, all objects) by the
  scene's true geometry. Left / right: world y (the robot's left is +y; the robot faces +x and
  the head camera looks along +x). Nearest / farthest: horizontal distance from the head
  camera. Biggest / smallest: volume of the primitive; tallest: its height. When the first and
  the second of the group are closer than the margins below, the phrase is ambiguous (null);
* ``absent``: the description of a catalog object not in the scene (null).

An object is *present* when the true segmentation shows at least ``PRESENT_PX`` of its pixels
and a *target* (phrases are written for it) at ``TARGET_PX``; a present object that is not a
target still makes phrases naming its colour or shape ambiguous.
"""

import json
import math
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from safe_teleop import resources
from safe_teleop.errors import BadInput

DATA_DIR = Path(__file__).resolve().parent / "data"
SCENES_DIR = resources.scenes_dir()  # source tree or install space
FORMAT = 1
WIDTH, HEIGHT = 640, 480          # the xtion's resolution, px
PRESENT_PX = 100                  # an object showing this many pixels is seen by a person
TARGET_PX = 300                   # phrases are written for objects showing this many pixels
MARGIN_Y_M = 0.06                 # left/right: first and second must differ by this, m
MARGIN_DIST_M = 0.06              # nearest/farthest: by this horizontal distance, m
MARGIN_VOLUME = 1.5               # biggest/smallest: volume ratio at least this
MARGIN_HEIGHT_M = 0.04            # tallest: height difference, m
MAX_OBJECTS = 8                   # scenes with more objects are left out (the goal's range)
FURNITURE = ("table", "shelf", "shelf_top", "shelf_back")

# The colour word of each catalog object, from its description (generator.CATALOG).
COLOUR = {"ketchup": "red", "mustard": "yellow", "soda": "blue", "mug": "white",
          "thermos": "gray", "cereal": "orange", "sugar": "white", "crate": "green",
          "toolbox": "yellow", "brick": "purple", "tea": "brown", "ball": "red",
          "orange": "orange", "apple": "green"}
SHAPE_NOUN = {"box": "box", "cylinder": "cylinder", "sphere": "ball"}
COLOUR_TEMPLATES = ("the %s one", "the %s object", "the %s thing")

SPLITS = {
    # committed scene files + clutter seeds 5000..5029
    "eval": {"scene_files": True, "generator_seeds": (), "clutter_seeds": tuple(range(5000, 5030))},
    # other generator seeds (none of them committed) + clutter seeds 7000..7019
    "dev": {"scene_files": False, "generator_seeds": tuple(range(200, 212)),
            "clutter_seeds": tuple(range(7000, 7020))},
    # a second development set (session 2: the first showed too few of the failure kinds):
    # generator seeds 300..311 + clutter seeds 8000..8059, more clutter like the eval set's
    "dev2": {"scene_files": False, "generator_seeds": tuple(range(300, 312)),
             "clutter_seeds": tuple(range(8000, 8060))},
    # a third (session 3), for a failure the pilot met: the pilot's scene files whose names the
    # eval set does not hold (shelves, objects cut by the image border next to the named one)
    "dev3": {"scene_files": tuple("pick_place_%03d" % k for k in (
        2, 3, 6, 8, 9, 12, 16, 17, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31)),
        "generator_seeds": (), "clutter_seeds": ()},
}


def set_path(split: str) -> Path:
    """Where the frozen file of ``split`` ("eval", "dev", "dev2" or "dev3") lives."""
    if split not in SPLITS:
        raise BadInput("grounding set must be one of %s, got %r" % (", ".join(SPLITS), split))
    return DATA_DIR / ("ground_%s.json" % split)


def _volume(shape: str, size: Sequence[float]) -> float:
    if shape == "box":
        return float(size[0] * size[1] * size[2])
    if shape == "cylinder":
        return float(math.pi * size[0] ** 2 * size[1])
    return float(4.0 / 3.0 * math.pi * size[0] ** 3)


def _height(shape: str, size: Sequence[float]) -> float:
    return float({"box": lambda: size[2], "cylinder": lambda: size[1],
                  "sphere": lambda: 2 * size[0]}[shape]())


def clutter_scene(seed: int) -> Any:
    """A random clutter scene: the generator's table/shelf and robot for ``seed``, then 1-8
    catalog objects (each at most once) anywhere on the visible part of the top, colours
    jittered by up to 0.04 per channel, about a third of them placed against another one."""
    from safe_teleop.sim.scenes.generator import CATALOG, TABLE_FRONT_X_M, _quat_yaw, generate_scene
    from safe_teleop.sim.scenes.scene import ObjectSpec

    base = generate_scene(seed)
    furniture = [o for o in base.objects if o.name in FURNITURE]
    top = next(o for o in furniture if o.name in ("table", "shelf"))
    depth, width, top_z = top.size
    rng = np.random.default_rng(10_000 + seed)
    n = int(rng.integers(1, 9))
    picks = rng.choice(len(CATALOG), size=n, replace=False)
    placed: List[Tuple[float, float, float]] = []
    objects = []
    for k in picks:
        cname, shape, desc, rgba, ranges = CATALOG[int(k)]
        size = tuple(round(float(rng.uniform(a, b)), 3) for a, b in ranges)
        r = 0.5 * math.hypot(size[0], size[1]) if shape == "box" else size[0]
        for _ in range(200):
            if placed and rng.uniform() < 0.35:
                px, py, pr = placed[int(rng.integers(len(placed)))]
                ang = float(rng.uniform(0, 2 * math.pi))
                x, y = px + (pr + r + 0.003) * math.cos(ang), py + (pr + r + 0.003) * math.sin(ang)
            else:
                x = float(rng.uniform(TABLE_FRONT_X_M + 0.10, TABLE_FRONT_X_M + depth - 0.06))
                y = float(rng.uniform(-0.40, 0.40))
            if not (TABLE_FRONT_X_M + 0.06 + r <= x <= TABLE_FRONT_X_M + depth - 0.03 - r
                    and abs(y) <= min(0.45, width / 2 - 0.04 - r)):
                continue
            if all(math.hypot(x - qx, y - qy) >= r + qr + 0.002 for qx, qy, qr in placed):
                break
        else:
            continue
        placed.append((x, y, r))
        yaw = float(rng.uniform(-0.8, 0.8)) if shape == "box" else 0.0
        color = tuple(float(np.clip(c + rng.uniform(-0.04, 0.04), 0.0, 1.0)) for c in rgba[:3])
        z = top_z + _height(shape, size) / 2 + 0.001
        objects.append(ObjectSpec(cname, shape, (round(x, 4), round(y, 4), round(z, 4))
                                  + _quat_yaw(yaw), size, tuple(round(c, 3) for c in color)
                                  + (1.0,), desc))
    base.objects = furniture + objects
    base.speech = []
    base.name = "clutter_%04d" % seed
    return base


def _scene_entry(scene: Any, origin: str) -> Dict[str, Any]:
    from safe_teleop.sim.scenes.scene import scene_to_dict

    d = scene_to_dict(scene)
    return {"name": scene.name, "origin": origin, "robot": d["robot"], "objects": d["objects"]}


def scene_from_entry(entry: Dict[str, Any]) -> Any:
    """The Scene of one set entry (robot + objects; no operator, no speech)."""
    from safe_teleop.sim.scenes.scene import parse_scene

    return parse_scene({"name": entry["name"], "robot": entry["robot"],
                        "objects": entry["objects"]}, source=entry["name"])


def render_entry(entry: Dict[str, Any]) -> Dict[str, Any]:
    """Render one set scene on the twin's head camera (640x480): rgb, cloud, segmentation (body
    ids), T_world_camera, and the body id of every object name."""
    from safe_teleop.sim.twin.camera import Camera, CameraParams
    from safe_teleop.sim.twin.robot import Twin

    scene = scene_from_entry(entry)
    twin = Twin(scene)
    try:
        frame = Camera(twin, CameraParams(width=WIDTH, height=HEIGHT)).render()
        ids = {obj.name: body for body, obj in twin.objects.items()}
    finally:
        twin.close()
    return {"rgb": frame.rgb, "cloud": frame.cloud, "segmentation": frame.segmentation,
            "T_world_camera": frame.T_world_camera, "ids": ids}


def _extreme(members: List[Dict[str, Any]], key: str, largest: bool, margin: float,
             ratio: bool = False) -> Tuple[Optional[str], str]:
    ordered = sorted(members, key=lambda m: m[key], reverse=largest)
    a, b = ordered[0][key], ordered[1][key]
    gap = (max(a, b) / max(min(a, b), 1e-9)) if ratio else abs(a - b)
    if gap < margin:
        return None, "ambiguous: %s and %s differ by %.3g in %s (< %.3g)" % (
            ordered[0]["name"], ordered[1]["name"], gap, key, margin)
    return ordered[0]["name"], ""


RELATIONS = [  # phrase template (noun), key, largest first, margin, ratio
    ("the %s on the left", "y", True, MARGIN_Y_M, False),
    ("the %s on the right", "y", False, MARGIN_Y_M, False),
    ("the nearest %s", "dist", False, MARGIN_DIST_M, False),
    ("the farthest %s", "dist", True, MARGIN_DIST_M, False),
    ("the biggest %s", "volume", True, MARGIN_VOLUME, True),
    ("the smallest %s", "volume", False, MARGIN_VOLUME, True),
    ("the tallest %s", "height", True, MARGIN_HEIGHT_M, False),
]


def cases_for_scene(entry: Dict[str, Any], rendered: Dict[str, Any],
                    rng: np.random.Generator) -> Tuple[List[Dict[str, Any]], Dict[str, int]]:
    """The cases of one scene and the visible pixel count of each object (true segmentation)."""
    from safe_teleop.sim.scenes.generator import CATALOG

    seg = rendered["segmentation"]
    cam = rendered["T_world_camera"][:3, 3]
    pixels = {name: int(np.count_nonzero(seg == body)) for name, body in rendered["ids"].items()}
    objs = []
    for o in entry["objects"]:
        if o["name"] in FURNITURE:
            continue
        x, y = o["pose"][0], o["pose"][1]
        objs.append({"name": o["name"], "description": o.get("description", ""),
                     "shape": o["shape"], "colour": COLOUR[o["name"]], "y": y,
                     "dist": math.hypot(x - cam[0], y - cam[1]),
                     "volume": _volume(o["shape"], o["size"]),
                     "height": _height(o["shape"], o["size"]), "pixels": pixels[o["name"]]})
    present = [o for o in objs if o["pixels"] >= PRESENT_PX]
    targets = [o for o in present if o["pixels"] >= TARGET_PX]
    cases: List[Dict[str, Any]] = []

    def add(kind: str, phrase: str, expected: Optional[str], reason: str = "",
            relation: str = "") -> None:
        case = {"scene": entry["name"], "kind": kind, "phrase": phrase, "expected": expected}
        if reason:
            case["reason"] = reason
        if relation:
            case["relation"] = relation
        cases.append(case)

    for o in targets:
        add("description", "the " + o["description"], o["name"])
        add("name", "the " + o["name"], o["name"])
        same = [p["name"] for p in present if p["colour"] == o["colour"]]
        phrase = COLOUR_TEMPLATES[int(rng.integers(len(COLOUR_TEMPLATES)))] % o["colour"]
        if len(same) == 1:
            add("colour", phrase, o["name"])
        else:
            add("colour", phrase, None, "ambiguous: %s are all %s" % (", ".join(same),
                                                                     o["colour"]))
        noun = SHAPE_NOUN[o["shape"]]
        same = [p["name"] for p in present
                if p["colour"] == o["colour"] and p["shape"] == o["shape"]]
        phrase = "the %s %s" % (o["colour"], noun)
        if len(same) == 1:
            add("colour_shape", phrase, o["name"])
        else:
            add("colour_shape", phrase, None, "ambiguous: %s" % ", ".join(same))
    groups = [(SHAPE_NOUN[s], [o for o in present if o["shape"] == s]) for s in SHAPE_NOUN]
    groups.append(("object", list(present)))
    for colour in sorted({o["colour"] for o in present}):
        groups.append(("%s one" % colour, [o for o in present if o["colour"] == colour]))
    for noun, members in groups:
        if len(members) < 2:
            continue
        for template, key, largest, margin, ratio in RELATIONS:
            if noun.endswith(" one") and key in ("volume", "height"):
                continue  # "the biggest red one" is rarely said; keep left/right/near/far
            expected, reason = _extreme(members, key, largest, margin, ratio)
            if expected is not None and next(m for m in members
                                             if m["name"] == expected)["pixels"] < TARGET_PX:
                continue  # the one meant is hardly visible: no phrase
            add("position", template % noun, expected, reason,
                relation=template.replace("%s", "X"))
    in_scene = {o["name"] for o in objs}
    absent = [c for c in CATALOG if c[0] not in in_scene]
    for k in rng.choice(len(absent), size=min(2, len(absent)), replace=False):
        add("absent", "the " + absent[int(k)][2], None, "not in the scene: %s" % absent[int(k)][0])
    return cases, pixels


def build_set(split: str) -> Dict[str, Any]:
    """Render every scene of ``split`` and write its cases (see the module docstring)."""
    from safe_teleop.sim.scenes.generator import generate_scene
    from safe_teleop.sim.scenes.scene import load_scene

    spec = SPLITS[split]
    scenes = []
    if spec["scene_files"] is True:
        for path in sorted(SCENES_DIR.glob("*.yaml")):
            scenes.append((load_scene(path), "scene file %s" % path.name))
    elif spec["scene_files"]:       # these scene files only
        for name in spec["scene_files"]:
            path = SCENES_DIR / ("%s.yaml" % name)
            scenes.append((load_scene(path), "scene file %s" % path.name))
    for seed in spec["generator_seeds"]:
        scenes.append((generate_scene(seed), "generate_scene(%d)" % seed))
    for seed in spec["clutter_seeds"]:
        scenes.append((clutter_scene(seed), "clutter_scene(%d)" % seed))
    rng = np.random.default_rng({"eval": 1, "dev": 2}.get(split, 3))
    out = {"format": FORMAT, "split": split, "camera": {"width": WIDTH, "height": HEIGHT},
           "present_px": PRESENT_PX, "target_px": TARGET_PX, "scenes": [], "cases": []}
    for scene, origin in scenes:
        n_objects = sum(1 for o in scene.objects if o.name not in FURNITURE)
        if n_objects > MAX_OBJECTS:   # the goal covers scenes of up to 8 objects
            out.setdefault("skipped", []).append("%s: %d objects" % (origin, n_objects))
            continue
        entry = _scene_entry(scene, origin)
        rendered = render_entry(entry)
        cases, pixels = cases_for_scene(entry, rendered, rng)
        entry["visible_px"] = pixels
        out["scenes"].append(entry)
        out["cases"].extend(cases)
    return out


def write_set(split: str) -> Path:
    """Build ``split`` and write its JSON file (refuses to overwrite the frozen eval set)."""
    path = set_path(split)
    if split == "eval" and path.exists():
        raise BadInput("%s is frozen: never regenerate the evaluation set" % path)
    data = build_set(split)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data, indent=1, sort_keys=False) + "\n")
    return path


def load_set(split: str) -> Dict[str, Any]:
    """The frozen set ``split`` (BadInput if missing or of another format)."""
    path = set_path(split)
    if not path.is_file():
        raise BadInput("grounding set %s not found (%s)" % (split, path))
    data = json.loads(path.read_text())
    if data.get("format") != FORMAT:
        raise BadInput("%s: format %r, expected %d" % (path, data.get("format"), FORMAT))
    return data


if __name__ == "__main__":  # python -m safe_teleop_eval.grounding.ground_cases eval|dev
    import sys

    for name in sys.argv[1:] or ["dev"]:
        print(write_set(name))
