"""Thin Python helpers around the C++ controller (pybind module ``safe_teleop_core``).

The controller itself exists once, in C++ (cpp_bridge/); this module only loads its YAML
configuration (``config/bridge.yaml``, ``config/capsules.yaml``, ``config/collision_pairs.yaml``)
and builds a ``safe_teleop_core.Controller`` for simulation, replay, benchmarks and tests.
"""

from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple

import numpy as np
import yaml

from safe_teleop import capsules as capsule_fit
from safe_teleop import resources, robot_model
from safe_teleop.errors import BadInput

CONFIG_DIR = resources.config_dir()  # source tree or install space
BRIDGE_YAML = CONFIG_DIR / "bridge.yaml"
CAPSULES_YAML = CONFIG_DIR / "capsules.yaml"
PAIRS_YAML = CONFIG_DIR / "collision_pairs.yaml"


def _core():
    try:
        import safe_teleop_core
    except ImportError as exc:  # pragma: no cover - only without a build
        raise BadInput("the C++ module safe_teleop_core is not built (run scripts/setup.sh): %s"
                       % exc) from exc
    return safe_teleop_core


def _read_yaml(path: Path) -> Any:
    try:
        return yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise BadInput("cannot read %s: %s" % (path, exc)) from exc


def load_params(path: Path = BRIDGE_YAML, **overrides: Any):
    """``safe_teleop_core.ControllerParams`` from the ``controller:`` section of bridge.yaml.

    Keyword overrides win over the file. Unknown keys and bad values raise BadInput.
    """
    core = _core()
    data = _read_yaml(path) or {}
    section = dict(data.get("controller") or {})
    section.update(overrides)
    params = core.ControllerParams()
    for key, value in section.items():
        if not hasattr(params, key):
            raise BadInput("%s: unknown controller parameter %r" % (path, key))
        if key == "task_options":  # '<task>.<key>' -> text; each task parses its own values
            if not isinstance(value, dict):
                raise BadInput("%s: task_options must map '<task>.<key>' to values" % path)
            value = {str(k): " ".join(str(v) for v in val) if isinstance(val, (list, tuple))
                     else str(val) for k, val in value.items()}
        try:
            setattr(params, key, value)
        except TypeError as exc:
            raise BadInput("%s: bad value for %s: %r" % (path, key, value)) from exc
    try:
        params.validate()
    except ValueError as exc:
        raise BadInput("%s: %s" % (path, exc)) from exc
    return params


def node_params(path: Path = BRIDGE_YAML) -> Dict[str, Any]:
    """The ``node:`` section of bridge.yaml (rate, timeouts) as a dict."""
    data = _read_yaml(path) or {}
    return dict(data.get("node") or {})


def obstacle_d_safety(path: Path = BRIDGE_YAML) -> Dict[str, float]:
    """Per-obstacle safety distances (object id -> m) of ``node.obstacle_d_safety_m``.

    The node gives these ids their own d_s (``set_obstacle(..., d_safety_m=...)``); every other
    obstacle uses ``controller.d_safety_m``. Default when the key is absent:
    ``{"support_surface": 0.01}`` (the node's default too).
    """
    raw = node_params(path).get("obstacle_d_safety_m", {"support_surface": 0.01})
    if not isinstance(raw, dict):
        raise BadInput("%s: node.obstacle_d_safety_m must map object ids to metres" % path)
    try:
        return {str(k): float(v) for k, v in raw.items()}
    except (TypeError, ValueError) as exc:
        raise BadInput("%s: node.obstacle_d_safety_m: %s" % (path, exc)) from exc


def load_capsules(path: Path = CAPSULES_YAML) -> List[Any]:
    """``safe_teleop_core.Capsule`` list from capsules.yaml."""
    core = _core()
    return [core.Capsule(c["name"], c["link"], np.array(c["p0"]), np.array(c["p1"]), c["radius"])
            for c in capsule_fit.load_capsules(path)]


PatternPairs = List[Tuple[str, str]]


def load_pair_patterns(path: Path = PAIRS_YAML) -> Tuple[PatternPairs, PatternPairs]:
    """(pairs, exclude) glob patterns of collision_pairs.yaml."""
    data = _read_yaml(path) or {}
    out = []
    for key in ("pairs", "exclude"):
        entries = data.get(key) or []
        try:
            out.append([(str(a), str(b)) for a, b in entries])
        except (TypeError, ValueError) as exc:
            raise BadInput("%s: %s must be a list of [pattern A, pattern B]" % (path, key)) from exc
    return out[0], out[1]


def make_controller(params: Optional[Any] = None, capsules_path: Path = CAPSULES_YAML,
                    pairs_path: Path = PAIRS_YAML, urdf_xml: Optional[str] = None):
    """A ``safe_teleop_core.Controller`` for the TIAGo++ with the project's configuration."""
    core = _core()
    if params is None:
        params = load_params()
    if urdf_xml is None:
        urdf_xml = robot_model.urdf_text(uri_style="package")
    caps = load_capsules(capsules_path)
    patterns, exclude = load_pair_patterns(pairs_path)
    try:
        pairs = core.expand_pair_patterns(caps, patterns, exclude)
        return core.Controller(urdf_xml, params, caps, pairs)
    except ValueError as exc:
        raise BadInput(str(exc)) from exc


def nominal_q(controller: Any) -> np.ndarray:
    """The controller's nominal posture (its postural task target) as a full q."""
    return np.asarray(controller.nominal_posture(), float)


def box_mesh(center: Any, size: Any) -> Tuple[np.ndarray, np.ndarray]:
    """Vertices (8 x 3, m) and triangles (12 x 3) of an axis-aligned box in the world frame."""
    c = np.asarray(center, float)
    h = 0.5 * np.asarray(size, float)
    signs = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    vertices = c + signs * h
    triangles = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                          [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    return vertices, triangles


def _capsule_link_graph(urdf_xml: str) -> Dict[str, Tuple[str, bool]]:
    """child link -> (parent link, joint moves) of a URDF."""
    import xml.etree.ElementTree as ET

    out = {}
    for joint in ET.fromstring(urdf_xml).iter("joint"):
        parent, child = joint.find("parent"), joint.find("child")
        if parent is None or child is None:
            continue
        out[child.get("link")] = (parent.get("link"), joint.get("type") != "fixed")
    return out


def _moving_joints_between(graph: Dict[str, Tuple[str, bool]], a: str, b: str) -> int:
    """Number of moving joints on the kinematic path between links a and b."""
    def chain(link):
        path = [(link, 0)]
        moving = 0
        while link in graph:
            link, moves = graph[link]
            moving += int(moves)
            path.append((link, moving))
        return dict(path)

    ca, cb = chain(a), chain(b)
    common = [(ca[link] + cb[link]) for link in ca if link in cb]
    return min(common) if common else 10 ** 6


def generate_self_pairs(samples: int = 3000, seed: int = 0, always: float = 0.95,
                        urdf_xml: Optional[str] = None,
                        capsules_path: Path = CAPSULES_YAML,
                        ee_links: Optional[Tuple[str, str]] = None,
                        clearance_geometry: str = "mesh") -> Dict[str, Any]:
    """Self-collision pairs from ``samples`` random configurations (see commands/generate_pairs).

    ``clearance_geometry``: a pair with two moving joints between its links is dropped when
    its links' collision "mesh"es (or their convex "hull"s) provably never touch over both
    joint ranges.

    Returns {"pairs": [(a, b), ...], "counts": {reason: n}, "min_distance": {"a|b": m}}.
    """
    if samples < 1 or not 0.0 < always <= 1.0:
        raise BadInput("samples must be >= 1 and always in (0, 1]")
    core = _core()
    if urdf_xml is None:
        urdf_xml = robot_model.urdf_text(uri_style="package")
    # the capsules alone (no pair list: this makes it)
    overrides = {} if ee_links is None else {"left_ee_link": ee_links[0],
                                              "right_ee_link": ee_links[1]}
    try:
        ctl = core.Controller(urdf_xml, load_params(use_head=True, **overrides),
                              load_capsules(capsules_path), [])
    except ValueError as exc:
        raise BadInput(str(exc)) from exc
    d_i = float(ctl.params.d_influence_m)
    graph = _capsule_link_graph(urdf_xml)
    caps = list(ctl.capsules())
    lo, hi = np.asarray(ctl.lower_limits()), np.asarray(ctl.upper_limits())
    q0 = nominal_q(ctl)
    rng = np.random.default_rng(seed)
    counts = {"same_link": 0, "rigid": 0, "adjacent": 0, "two_joint_never_touch": 0,
              "always_colliding": 0, "never_within_d_i": 0, "kept": 0}
    from safe_teleop import pair_clearance

    path_urdf = robot_model.resolve_uris(urdf_xml, "path")
    meshes = capsule_fit.collision_meshes(path_urdf)
    certified = {}  # type: Dict[Tuple[str, int, str, int], Any]

    def never_touch(a: Any, b: Any) -> bool:
        """Two moving joints between the links and their collision meshes (or hulls) provably
        apart over both joint ranges (pair_clearance: grid + bound)."""
        ea = capsule_fit.element_of(a.name, a.link)[0]
        eb = capsule_fit.element_of(b.name, b.link)[0]
        key = (a.link, ea, b.link, eb)
        if key not in certified:
            certified[key] = pair_clearance.two_joint_clearance(
                ctl, path_urdf, a.link, [meshes[a.link][ea]], b.link, [meshes[b.link][eb]],
                geometry=clearance_geometry)
        result = certified[key]
        return result is not None and result["certified_min_m"] > 0.0

    candidates = []
    for i in range(len(caps)):
        for j in range(i + 1, len(caps)):
            a, b = caps[i], caps[j]
            if a.link == b.link:
                counts["same_link"] += 1
                continue
            moving = _moving_joints_between(graph, a.link, b.link)
            if moving == 0:
                counts["rigid"] += 1
            elif moving == 1:
                counts["adjacent"] += 1
            elif moving == 2 and never_touch(a, b):
                # the real geometry cannot touch anywhere in the joint ranges (a certificate
                # over both joints, not a sample): a row would only hold the arm where the
                # conservative capsules overlap (arm_*_2_link against its shoulder housing)
                counts["two_joint_never_touch"] += 1
            else:
                candidates.append((i, j))
    closest = {c: np.inf for c in candidates}
    colliding = {c: 0 for c in candidates}
    for _ in range(samples):
        q = q0.copy()
        finite = np.isfinite(lo) & np.isfinite(hi)
        finite[:3] = False  # the base does not change self distances
        q[finite] = rng.uniform(lo[finite], hi[finite])
        world = ctl.capsules_at(q)
        for (i, j) in candidates:
            d = core.capsule_capsule_distance(world[i]["a"], world[i]["b"], world[i]["radius"],
                                              world[j]["a"], world[j]["b"],
                                              world[j]["radius"])["distance"]
            closest[(i, j)] = min(closest[(i, j)], d)
            colliding[(i, j)] += d < 0.0
    pairs = []
    for (i, j) in candidates:
        if colliding[(i, j)] >= always * samples:
            counts["always_colliding"] += 1
        elif closest[(i, j)] > d_i:
            counts["never_within_d_i"] += 1
        else:
            pairs.append((caps[i].name, caps[j].name))
    counts["kept"] = len(pairs)
    return {"pairs": pairs, "counts": counts,
            "min_distance": {"%s|%s" % (caps[i].name, caps[j].name): float(closest[(i, j)])
                             for (i, j) in candidates},
            "certified": {"%s_%d|%s_%d" % k: v for k, v in certified.items() if v is not None}}


def write_pairs_yaml(path: Path, result: Dict[str, Any], command: str) -> None:
    """collision_pairs.yaml with the generated pairs (explicit names) and how they were made."""
    lines = ["# Self-collision pairs of the bridge, GENERATED (do not edit by hand):",
             "#   " + command,
             "# From random configurations of the torso, arms and head: dropped pairs on the same",
             "# link, rigidly attached or adjacent links, links with two moving joints between",
             "# them whose collision geometry provably never touches over both joint ranges",
             "# (safe_teleop.pair_clearance), always colliding, never closer than d_i.",
             "# counts: " + ", ".join("%s %d" % kv for kv in result["counts"].items()),
             "pairs:"]
    lines += ["  - [%s, %s]" % pair for pair in result["pairs"]]
    lines.append("exclude: []")
    Path(path).write_text("\n".join(lines) + "\n")
