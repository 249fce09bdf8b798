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
