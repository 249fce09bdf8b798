"""The sim configuration (config/sim.yaml): twin, camera, replay and node settings, validated."""

from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any, Dict, Optional

from safe_teleop import resources
from safe_teleop.errors import BadInput
from safe_teleop.sim.evaluation.replay import ReplayParams
from safe_teleop.sim.twin.camera import CameraParams
from safe_teleop.sim.twin.robot import TwinParams

DEFAULT_PATH = resources.config_dir() / "sim.yaml"  # source tree or install space


@dataclass
class NodeParams:
    """sim_node rates (Hz) and timeouts (s)."""

    camera_rate_hz: float = 8.0
    joint_state_rate_hz: float = 50.0
    contacts_rate_hz: float = 10.0
    command_timeout_s: float = 0.5

    def validate(self) -> "NodeParams":
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not value > 0:
                raise BadInput("sim node.%s must be a positive number, got %r" % (f.name, value))
        return self


@dataclass
class SimConfig:
    """Everything in sim.yaml."""

    twin: TwinParams = field(default_factory=TwinParams)
    camera: CameraParams = field(default_factory=CameraParams)
    replay: ReplayParams = field(default_factory=ReplayParams)
    node: NodeParams = field(default_factory=NodeParams)


def _section(cls: Any, raw: Any, name: str, source: str) -> Any:
    if raw is None:
        return cls()
    if not isinstance(raw, dict):
        raise BadInput("%s: %s must be a mapping" % (source, name))
    known = {f.name: f for f in fields(cls)}
    unknown = sorted(set(raw) - set(known))
    if unknown:
        raise BadInput("%s: %s: unknown field(s) %s" % (source, name, ", ".join(unknown)))
    obj = cls(**raw)
    try:
        return obj.validate()
    except BadInput as exc:
        raise BadInput("%s: %s" % (source, exc)) from exc
    except TypeError as exc:
        raise BadInput("%s: %s: %s" % (source, name, exc)) from exc


def config_from_dict(data: Dict[str, Any], source: str = "sim.yaml") -> SimConfig:
    """Validate a parsed sim.yaml."""
    if not isinstance(data, dict):
        raise BadInput("%s: must be a YAML mapping" % source)
    unknown = sorted(set(data) - {"twin", "camera", "replay", "node"})
    if unknown:
        raise BadInput("%s: unknown section(s) %s" % (source, ", ".join(unknown)))
    return SimConfig(twin=_section(TwinParams, data.get("twin"), "twin", source),
                     camera=_section(CameraParams, data.get("camera"), "camera", source),
                     replay=_section(ReplayParams, data.get("replay"), "replay", source),
                     node=_section(NodeParams, data.get("node"), "node", source))


def load_sim_config(path: Optional[Path] = None) -> SimConfig:
    """Read sim.yaml (the package's when ``path`` is None)."""
    import yaml

    path = Path(path) if path is not None else DEFAULT_PATH
    if not path.is_file():
        raise BadInput("sim config not found: %s" % path)
    try:
        data = yaml.safe_load(path.read_text()) or {}
    except yaml.YAMLError as exc:
        raise BadInput("%s: not valid YAML: %s" % (path, str(exc).replace("\n", " "))) from exc
    return config_from_dict(data, str(path))
