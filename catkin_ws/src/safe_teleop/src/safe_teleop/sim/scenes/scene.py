"""Scene files (docs/architecture.md, "Scene file"): load, validate, save, interpolate the operator.

A scene is a YAML mapping::

    robot:    {model: tiago_dual, base: [x, y, yaw], joints: {arm_left_1_joint: 0.2, ...}}
    objects:  [{name, description, shape: box|cylinder|sphere|mesh, size, pose, color,
                mesh, scale}, ...]
    speech:   [{t: 0.5, text: "avoid the red sauce"} | {t: 0.5, wav: utterance.wav}, ...]
    operator: {rate_hz: 50, frame: {left: arm_left_tool_link, right: arm_right_tool_link},
               left: [{t, pose, engaged, gripper}, ...], right: [...]}
    task:     {arm: right, pick: ketchup, place: [x, y, z]}            (optional)

Units and frames: metres, radians, seconds; every pose is in the world frame as
``[x, y, z, qx, qy, qz, qw]``; ``base`` is the planar pose of ``base_footprint`` in the world.
Sizes: box ``[sx, sy, sz]`` full extents; cylinder ``[radius, height]`` (axis = local z);
sphere ``[radius]``; mesh: ``mesh`` (path, relative to the scene file) and ``scale``.
Operator poses are those of the ``operator.frame`` links (default ``arm_<side>_tool_link``).

Every problem is a ``BadInput`` naming the file and the field path, e.g.
``scene.yaml: objects[2].pose: expected 7 numbers, got 6``.
"""

import copy
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.rotations import slerp

SHAPES = ("box", "cylinder", "sphere", "mesh")
SIDES = ("left", "right")
GRIPPER_STATES = ("open", "closed")
SIZE_LENGTHS = {"box": 3, "cylinder": 2, "sphere": 1}
DEFAULT_COLOR = (0.6, 0.6, 0.6, 1.0)
DEFAULT_FRAMES = {"left": "arm_left_tool_link", "right": "arm_right_tool_link"}


@dataclass
class RobotSpec:
    """The robot: model name, planar base pose in the world (m, m, rad), joint positions."""

    model: str = "tiago_dual"
    base: Tuple[float, float, float] = (0.0, 0.0, 0.0)
    joints: Dict[str, float] = field(default_factory=dict)  # rad or m


@dataclass
class ObjectSpec:
    """One static object of the scene (world frame, metres)."""

    name: str
    shape: str
    pose: Tuple[float, ...]  # x y z qx qy qz qw, world frame
    size: Tuple[float, ...] = ()
    color: Tuple[float, float, float, float] = DEFAULT_COLOR  # RGBA in [0, 1]
    description: str = ""
    mesh: Optional[str] = None  # absolute path once loaded
    scale: float = 1.0


@dataclass
class SpeechEntry:
    """What the operator says at time ``t`` (s): a transcript or a wav file (absolute path)."""

    t: float
    text: Optional[str] = None
    wav: Optional[str] = None


@dataclass
class Waypoint:
    """One operator reference sample: time (s), pose (world), clutch, gripper command."""

    t: float
    pose: Tuple[float, ...]
    engaged: bool = True
    gripper: str = "open"


@dataclass
class OperatorSpec:
    """The recorded (or synthetic) operator: references per arm, interpolated at ``rate_hz``."""

    rate_hz: float = 50.0
    frames: Dict[str, str] = field(default_factory=lambda: dict(DEFAULT_FRAMES))
    left: List[Waypoint] = field(default_factory=list)
    right: List[Waypoint] = field(default_factory=list)

    def track(self, side: str) -> List[Waypoint]:
        """The waypoints of ``side`` ("left" or "right")."""
        return self.left if side == "left" else self.right

    def duration(self) -> float:
        """Time (s) of the last waypoint of either arm (0 when there is none)."""
        ends = [w[-1].t for w in (self.left, self.right) if w]
        return max(ends) if ends else 0.0


@dataclass
class TaskSpec:
    """The pick-and-place task: which arm, which object to pick, where to put it (world, m)."""

    arm: str = "right"
    pick: Optional[str] = None
    place: Optional[Tuple[float, float, float]] = None
    # more pick-and-places done at the same time by the other arm (both-arm scenes)
    also: List["TaskSpec"] = field(default_factory=list)

    def all(self) -> List["TaskSpec"]:
        """This task and the ones in ``also`` (each with its own arm)."""
        return [self] + list(self.also)


@dataclass
class Scene:
    """A whole scene file, validated."""

    robot: RobotSpec
    objects: List[ObjectSpec]
    speech: List[SpeechEntry] = field(default_factory=list)
    operator: OperatorSpec = field(default_factory=OperatorSpec)
    task: TaskSpec = field(default_factory=TaskSpec)
    name: str = "scene"
    source: Optional[str] = None
    # the generator's description of the scene (seed, kind, language, style, named, distractors)
    meta: Dict[str, Any] = field(default_factory=dict)
    # why the generator could not synthesize this seed (a stub scene: counted as failed)
    failed: Optional[str] = None
    # the generator's fixed (scripted) operator path, kept beside the recorded ``operator``
    scripted_operator: Optional[OperatorSpec] = None

    def picked(self) -> List[str]:
        """The objects the task picks (contacts with them are not collisions)."""
        return [t.pick for t in self.task.all() if t.pick is not None]

    def object(self, name: str) -> ObjectSpec:
        """The object called ``name`` (BadInput if there is none)."""
        for obj in self.objects:
            if obj.name == name:
                return obj
        raise BadInput("scene %s has no object %r" % (self.name, name))


# ---------------------------------------------------------------------------------- validation
class _Ctx:
    """Builds error messages that name the file and the field path."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, path: str, message: str) -> BadInput:
        return BadInput("%s: %s: %s" % (self.source, path, message))

    def number(self, value: Any, path: str, positive: bool = False,
               nonnegative: bool = False) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.fail(path, "expected a number, got %r" % (value,))
        out = float(value)
        if not math.isfinite(out):
            raise self.fail(path, "must be finite, got %r" % (value,))
        if positive and out <= 0:
            raise self.fail(path, "must be > 0, got %r" % (value,))
        if nonnegative and out < 0:
            raise self.fail(path, "must be >= 0, got %r" % (value,))
        return out

    def numbers(self, value: Any, path: str, length: Optional[int] = None,
                positive: bool = False) -> Tuple[float, ...]:
        if not isinstance(value, (list, tuple)):
            raise self.fail(path, "expected a list of numbers, got %r" % (value,))
        if length is not None and len(value) != length:
            raise self.fail(path, "expected %d numbers, got %d" % (length, len(value)))
        return tuple(self.number(v, "%s[%d]" % (path, i), positive=positive)
                     for i, v in enumerate(value))

    def pose(self, value: Any, path: str) -> Tuple[float, ...]:
        pose = self.numbers(value, path, 7)
        norm = math.sqrt(sum(q * q for q in pose[3:]))
        if abs(norm - 1.0) > 1e-3:
            raise self.fail(path, "quaternion (qx qy qz qw) must have unit norm, got %.6g" % norm)
        return pose[:3] + tuple(q / norm for q in pose[3:])

    def mapping(self, value: Any, path: str, allowed: Sequence[str]) -> Dict[str, Any]:
        if not isinstance(value, dict):
            raise self.fail(path, "expected a mapping, got %s" % type(value).__name__)
        unknown = sorted(str(k) for k in value if k not in allowed)
        if unknown:
            raise self.fail(path, "unknown field(s) %s (allowed: %s)"
                            % (", ".join(unknown), ", ".join(allowed)))
        return value

    def string(self, value: Any, path: str) -> str:
        if not isinstance(value, str) or not value.strip():
            raise self.fail(path, "expected a non-empty string, got %r" % (value,))
        return value

    def listing(self, value: Any, path: str) -> List[Any]:
        if value is None:
            return []
        if not isinstance(value, list):
            raise self.fail(path, "expected a list, got %s" % type(value).__name__)
        return value


def _robot(ctx: _Ctx, raw: Any) -> RobotSpec:
    raw = ctx.mapping(raw, "robot", ("model", "base", "joints"))
    model = ctx.string(raw.get("model", "tiago_dual"), "robot.model")
    base = ctx.numbers(raw.get("base", [0.0, 0.0, 0.0]), "robot.base", 3)
    joints_raw = raw.get("joints") or {}
    if not isinstance(joints_raw, dict):
        raise ctx.fail("robot.joints", "expected a mapping joint name -> position")
    joints = {str(k): ctx.number(v, "robot.joints.%s" % k) for k, v in joints_raw.items()}
    return RobotSpec(model=model, base=(base[0], base[1], base[2]), joints=joints)


def _object(ctx: _Ctx, raw: Any, i: int, base_dir: Path) -> ObjectSpec:
    path = "objects[%d]" % i
    raw = ctx.mapping(raw, path, ("name", "description", "shape", "size", "pose", "color",
                                  "mesh", "scale"))
    if "name" not in raw:
        raise ctx.fail(path + ".name", "missing")
    name = ctx.string(raw["name"], path + ".name")
    shape = raw.get("shape")
    if shape not in SHAPES:
        raise ctx.fail(path + ".shape", "must be one of %s, got %r" % (", ".join(SHAPES), shape))
    if "pose" not in raw:
        raise ctx.fail(path + ".pose", "missing")
    pose = ctx.pose(raw["pose"], path + ".pose")
    size: Tuple[float, ...] = ()
    mesh = None
    scale = 1.0
    if shape == "mesh":
        mesh_rel = ctx.string(raw.get("mesh"), path + ".mesh")
        mesh_path = Path(mesh_rel)
        if not mesh_path.is_absolute():
            mesh_path = base_dir / mesh_path
        if not mesh_path.is_file():
            raise ctx.fail(path + ".mesh", "file not found: %s" % mesh_path)
        mesh = str(mesh_path)
        scale = ctx.number(raw.get("scale", 1.0), path + ".scale", positive=True)
    else:
        if "size" not in raw:
            raise ctx.fail(path + ".size", "missing")
        size = ctx.numbers(raw["size"], path + ".size", SIZE_LENGTHS[shape], positive=True)
    color = ctx.numbers(raw.get("color", list(DEFAULT_COLOR)), path + ".color", 4)
    if any(c < 0 or c > 1 for c in color):
        raise ctx.fail(path + ".color", "RGBA values must lie in [0, 1], got %r" % (color,))
    description = raw.get("description", "")
    if not isinstance(description, str):
        raise ctx.fail(path + ".description", "expected a string")
    return ObjectSpec(name=name, shape=shape, pose=pose, size=size,
                      color=(color[0], color[1], color[2], color[3]),
                      description=description, mesh=mesh, scale=scale)


def _speech(ctx: _Ctx, raw: Any, base_dir: Path) -> List[SpeechEntry]:
    out = []
    for i, entry in enumerate(ctx.listing(raw, "speech")):
        path = "speech[%d]" % i
        entry = ctx.mapping(entry, path, ("t", "text", "wav"))
        t = ctx.number(entry.get("t"), path + ".t", nonnegative=True)
        text = entry.get("text")
        wav = entry.get("wav")
        if (text is None) == (wav is None):
            raise ctx.fail(path, "give exactly one of text or wav")
        if text is not None:
            text = ctx.string(text, path + ".text")
        if wav is not None:
            wav_path = Path(ctx.string(wav, path + ".wav"))
            if not wav_path.is_absolute():
                wav_path = base_dir / wav_path
            wav = str(wav_path)
        out.append(SpeechEntry(t=t, text=text, wav=wav))
    return sorted(out, key=lambda s: s.t)


def _waypoints(ctx: _Ctx, raw: Any, path: str) -> List[Waypoint]:
    out = []
    last_t = -math.inf
    for i, entry in enumerate(ctx.listing(raw, path)):
        wpath = "%s[%d]" % (path, i)
        entry = ctx.mapping(entry, wpath, ("t", "pose", "engaged", "gripper"))
        t = ctx.number(entry.get("t"), wpath + ".t", nonnegative=True)
        if t <= last_t:
            raise ctx.fail(wpath + ".t", "times must increase (%.6g after %.6g)" % (t, last_t))
        last_t = t
        pose = ctx.pose(entry.get("pose"), wpath + ".pose")
        engaged = entry.get("engaged", True)
        if not isinstance(engaged, bool):
            raise ctx.fail(wpath + ".engaged", "expected true or false, got %r" % (engaged,))
        gripper = entry.get("gripper", "open")
        if gripper not in GRIPPER_STATES:
            raise ctx.fail(wpath + ".gripper", "must be open or closed, got %r" % (gripper,))
        out.append(Waypoint(t=t, pose=pose, engaged=engaged, gripper=gripper))
    return out


def _operator(ctx: _Ctx, raw: Any, key: str = "operator") -> OperatorSpec:
    if raw is None:
        return OperatorSpec()
    raw = ctx.mapping(raw, key, ("rate_hz", "frame", "left", "right"))
    rate = ctx.number(raw.get("rate_hz", 50.0), key + ".rate_hz", positive=True)
    frames = dict(DEFAULT_FRAMES)
    if raw.get("frame") is not None:
        frame_raw = ctx.mapping(raw["frame"], key + ".frame", SIDES)
        for side, link in frame_raw.items():
            frames[side] = ctx.string(link, "%s.frame.%s" % (key, side))
    return OperatorSpec(rate_hz=rate, frames=frames,
                        left=_waypoints(ctx, raw.get("left"), key + ".left"),
                        right=_waypoints(ctx, raw.get("right"), key + ".right"))


def _task(ctx: _Ctx, raw: Any, objects: List[ObjectSpec], path: str = "task") -> TaskSpec:
    if raw is None:
        return TaskSpec()
    raw = ctx.mapping(raw, path, ("arm", "pick", "place") + (("also",) if path == "task"
                                                             else ()))
    arm = raw.get("arm", "right")
    if arm not in SIDES:
        raise ctx.fail(path + ".arm", "must be left or right, got %r" % (arm,))
    pick = raw.get("pick")
    if pick is not None and pick not in [o.name for o in objects]:
        raise ctx.fail(path + ".pick", "no object named %r" % (pick,))
    place = raw.get("place")
    if place is not None:
        p = ctx.numbers(place, path + ".place", 3)
        place = (p[0], p[1], p[2])
    also = [_task(ctx, t, objects, "%s.also[%d]" % (path, i))
            for i, t in enumerate(ctx.listing(raw.get("also"), path + ".also"))]
    arms = [arm] + [t.arm for t in also]
    if len(set(arms)) != len(arms):
        raise ctx.fail(path + ".also", "each task needs its own arm, got %s" % arms)
    return TaskSpec(arm=arm, pick=pick, place=place, also=also)


def parse_scene(data: Any, source: str = "scene", base_dir: Optional[Path] = None) -> Scene:
    """Validate the already-parsed YAML ``data`` and return the Scene (BadInput otherwise)."""
    ctx = _Ctx(source)
    base_dir = Path(base_dir) if base_dir is not None else Path.cwd()
    if not isinstance(data, dict):
        raise BadInput("%s: the scene must be a YAML mapping, got %s"
                       % (source, type(data).__name__))
    ctx.mapping(data, "scene", ("name", "robot", "objects", "speech", "operator", "task",
                                "meta", "failed", "scripted_operator"))
    meta = data.get("meta") or {}
    if not isinstance(meta, dict):
        raise ctx.fail("meta", "expected a mapping, got %s" % type(meta).__name__)
    failed = data.get("failed")
    if failed is not None:
        failed = ctx.string(failed, "failed")
    if "robot" not in data:
        raise ctx.fail("robot", "missing")
    robot = _robot(ctx, data["robot"])
    objects = [_object(ctx, o, i, base_dir)
               for i, o in enumerate(ctx.listing(data.get("objects"), "objects"))]
    names = [o.name for o in objects]
    for i, n in enumerate(names):
        if names.index(n) != i:
            raise ctx.fail("objects[%d].name" % i, "duplicate object name %r" % n)
    name = data.get("name") or Path(source).stem
    scripted = data.get("scripted_operator")
    return Scene(robot=robot, objects=objects, speech=_speech(ctx, data.get("speech"), base_dir),
                 operator=_operator(ctx, data.get("operator")),
                 task=_task(ctx, data.get("task"), objects), name=str(name), source=source,
                 meta=dict(meta), failed=failed,
                 scripted_operator=(_operator(ctx, scripted, "scripted_operator")
                                    if scripted is not None else None))


def load_scene(path: Any) -> Scene:
    """Read and validate a scene YAML file (BadInput for a missing, unreadable or bad file)."""
    import yaml

    path = Path(path)
    if not path.is_file():
        raise BadInput("scene file not found: %s" % path)
    try:
        data = yaml.safe_load(path.read_text())
    except (yaml.YAMLError, UnicodeDecodeError) as exc:
        raise BadInput("%s: not valid YAML: %s" % (path, str(exc).replace("\n", " "))) from exc
    return parse_scene(data, source=str(path), base_dir=path.parent)


def _r(values: Sequence[float], digits: int = 4) -> List[float]:
    return [round(float(v), digits) for v in values]


def scene_to_dict(scene: Scene) -> Dict[str, Any]:
    """The scene as plain data (the inverse of ``parse_scene``)."""
    objects = []
    for o in scene.objects:
        entry: Dict[str, Any] = {"name": o.name}
        if o.description:
            entry["description"] = o.description
        entry["shape"] = o.shape
        if o.shape == "mesh":
            entry["mesh"] = o.mesh
            entry["scale"] = o.scale
        else:
            entry["size"] = _r(o.size)
        entry["pose"] = _r(o.pose, 5)
        entry["color"] = _r(o.color, 3)
        objects.append(entry)
    speech = []
    for s in scene.speech:
        entry = {"t": round(s.t, 3)}
        if s.text is not None:
            entry["text"] = s.text
        else:
            entry["wav"] = s.wav
        speech.append(entry)
    def track(ws: List[Waypoint]) -> List[Dict[str, Any]]:
        return [{"t": round(w.t, 3), "pose": _r(w.pose, 5), "engaged": w.engaged,
                 "gripper": w.gripper} for w in ws]

    def operator_dict(op: OperatorSpec) -> Dict[str, Any]:
        return {"rate_hz": op.rate_hz, "frame": dict(op.frames), "left": track(op.left),
                "right": track(op.right)}

    def task_dict(t: TaskSpec) -> Dict[str, Any]:
        task: Dict[str, Any] = {"arm": t.arm}
        if t.pick is not None:
            task["pick"] = t.pick
        if t.place is not None:
            task["place"] = _r(t.place)
        if t.also:
            task["also"] = [task_dict(a) for a in t.also]
        return task

    out: Dict[str, Any] = {"name": scene.name}
    if scene.meta:
        out["meta"] = dict(scene.meta)
    if scene.failed is not None:
        out["failed"] = scene.failed
    out.update({
        "robot": {"model": scene.robot.model, "base": _r(scene.robot.base),
                  "joints": {k: round(float(v), 4) for k, v in scene.robot.joints.items()}},
        "objects": objects,
        "speech": speech,
        "operator": operator_dict(scene.operator),
    })
    if scene.scripted_operator is not None:
        out["scripted_operator"] = operator_dict(scene.scripted_operator)
    if scene.task.pick is not None or scene.task.place is not None:
        out["task"] = task_dict(scene.task)
    return out


def save_scene(scene: Scene, path: Any) -> Path:
    """Write ``scene`` as YAML (flow style for the short lists) and return the path."""
    import yaml

    class _Dumper(yaml.SafeDumper):
        pass

    def _list(dumper: Any, data: List[Any]) -> Any:
        flow = all(isinstance(v, (int, float, str)) for v in data)
        return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flow)

    def _dict(dumper: Any, data: Dict[str, Any]) -> Any:
        flow = all(not isinstance(v, dict) and not (isinstance(v, list) and v and
                                                    isinstance(v[0], dict))
                   for v in data.values()) and len(data) <= 8 and "joints" not in data
        return dumper.represent_mapping("tag:yaml.org,2002:map", data.items(), flow_style=flow)

    _Dumper.add_representer(list, _list)
    _Dumper.add_representer(dict, _dict)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.dump(scene_to_dict(scene), Dumper=_Dumper, sort_keys=False, width=110))
    return path


# -------------------------------------------------------------------------------- interpolation
@dataclass
class Reference:
    """The operator's reference of one arm at one instant (world frame)."""

    position: np.ndarray  # m, world frame
    quaternion: np.ndarray  # x y z w
    engaged: bool
    gripper: str
    linear_velocity: np.ndarray  # m/s, world frame (finite difference of the track)


def reference_at(track: List[Waypoint], t: float,
                 times: Optional[np.ndarray] = None) -> Optional[Reference]:
    """The interpolated reference at time ``t`` (s); None for an empty track.

    Position is linear and orientation slerped between the surrounding waypoints; before the
    first and after the last waypoint the reference holds (zero feedforward). ``engaged`` and
    ``gripper`` are those of the waypoint at or before ``t``.
    """
    if not track:
        return None
    if t <= track[0].t or len(track) == 1:
        w = track[0] if t <= track[0].t else track[-1]
        return Reference(np.array(w.pose[:3]), np.array(w.pose[3:]), w.engaged, w.gripper,
                         np.zeros(3))
    if t >= track[-1].t:
        w = track[-1]
        return Reference(np.array(w.pose[:3]), np.array(w.pose[3:]), w.engaged, w.gripper,
                         np.zeros(3))
    if times is None or len(times) != len(track):  # ``times``: the waypoints' t, precomputed
        times = np.array([w.t for w in track])
    k = int(np.searchsorted(times, t, side="right")) - 1
    a, b = track[k], track[k + 1]
    s = (t - a.t) / (b.t - a.t)
    pa, pb = np.array(a.pose[:3]), np.array(b.pose[:3])
    return Reference(pa + s * (pb - pa), slerp(a.pose[3:], b.pose[3:], s),
                     a.engaged, a.gripper, (pb - pa) / (b.t - a.t))


def copy_scene(scene: Scene) -> Scene:
    """A deep copy (the generator and operator edit copies)."""
    return copy.deepcopy(scene)
