"""Button mapping (YAML) and the button logic: clutch, gripper toggle, push-to-talk.

The mapping file (``config/vr_buttons.yaml``) names each input of a controller (the same for
left and right; CSV streams have one column per input under that name) and binds the actions:

* ``clutch``: ``mode: hold`` (engaged while held: a dead-man switch) or ``mode: toggle``
  (a press engages, the next press disengages). After a tracking loss, only a fresh press
  engages again, even while the button is still held.
* ``gripper``: toggles open/closed on each press (never on hold or release).
* ``ptt``: push-to-talk, true while the input is held on any of ``devices``.

An input counts as pressed when its value reaches ``press`` and as released when it falls to
``release`` (hysteresis, so an analog trigger near the threshold does not chatter).
"""

from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Optional, Tuple

from safe_teleop.errors import BadInput
from safe_teleop.vr.params import ARMS
from safe_teleop.yaml_file import read_yaml

#: Inputs the OpenVR backend can read from a Vive controller (see backends/openvr_backend.py).
OPENVR_SOURCES = ("trigger", "grip", "menu", "trackpad", "trackpad_touch", "trackpad_x",
                  "trackpad_y", "a_button")
INPUT_KINDS = ("button", "axis")
ACTIONS = ("clutch", "gripper", "ptt")
CLUTCH_MODES = ("hold", "toggle")


@dataclass
class InputSpec:
    """One controller input: its name (CSV column), kind and where OpenVR reads it."""

    name: str
    kind: str
    openvr: str


@dataclass
class ActionSpec:
    """An action bound to an input, with press/release thresholds (input units)."""

    name: str
    input: str
    press: float = 0.5
    release: float = 0.5
    mode: str = "hold"                       # clutch only
    devices: List[str] = field(default_factory=lambda: list(ARMS))


@dataclass
class ButtonMapping:
    """The whole mapping file, validated."""

    inputs: Dict[str, InputSpec]
    actions: Dict[str, ActionSpec]

    def action_inputs(self) -> List[str]:
        """Names of the inputs the actions use (the CSV columns a stream must have)."""
        return sorted({a.input for a in self.actions.values()})

    def table(self) -> List[Tuple[str, str, str]]:
        """(action, input, behaviour) rows for the documentation."""
        rows = []
        for name in ACTIONS:
            a = self.actions[name]
            if name == "clutch":
                how = ("engaged while held" if a.mode == "hold"
                       else "press to engage, press again to release")
            elif name == "gripper":
                how = "each press toggles open/closed"
            else:
                how = "/safe_teleop/ptt true while held (%s)" % ", ".join(a.devices)
            rows.append((name, a.input, how))
        return rows


def mapping_from_dict(data: Dict) -> ButtonMapping:
    """Validate a mapping dict (the YAML's content); BadInput says what is wrong."""
    if not isinstance(data, dict) or "inputs" not in data or "actions" not in data:
        raise BadInput("button mapping must have 'inputs' and 'actions' sections")
    raw_inputs, raw_actions = data["inputs"], data["actions"]
    if not isinstance(raw_inputs, dict) or not raw_inputs:
        raise BadInput("button mapping: 'inputs' must map input names to {kind, openvr}")
    inputs = {}
    for name, spec in raw_inputs.items():
        if not isinstance(spec, dict):
            raise BadInput("button mapping: input %r must be a mapping" % name)
        kind, source = spec.get("kind"), spec.get("openvr", name)
        if kind not in INPUT_KINDS:
            raise BadInput("button mapping: input %r kind must be one of %s" % (name, INPUT_KINDS))
        if source not in OPENVR_SOURCES:
            raise BadInput("button mapping: input %r openvr source %r is not one of %s"
                           % (name, source, OPENVR_SOURCES))
        unknown = set(spec) - {"kind", "openvr"}
        if unknown:
            raise BadInput("button mapping: input %r has unknown key(s) %s"
                           % (name, sorted(unknown)))
        inputs[str(name)] = InputSpec(str(name), kind, source)
    if not isinstance(raw_actions, dict) or set(raw_actions) != set(ACTIONS):
        raise BadInput("button mapping: 'actions' must bind exactly %s" % (ACTIONS,))
    actions = {}
    for name in ACTIONS:
        spec = raw_actions[name]
        if not isinstance(spec, dict) or spec.get("input") not in inputs:
            raise BadInput("button mapping: action %r must name one of the inputs %s"
                           % (name, sorted(inputs)))
        unknown = set(spec) - {"input", "press", "release", "mode", "devices"}
        if unknown:
            raise BadInput("button mapping: action %r has unknown key(s) %s"
                           % (name, sorted(unknown)))
        try:
            press = float(spec.get("press", 0.5))
            release = float(spec.get("release", min(press, 0.5)))
        except (TypeError, ValueError):
            raise BadInput("button mapping: action %r thresholds must be numbers" % name) from None
        if not release <= press:
            raise BadInput("button mapping: action %r needs release <= press" % name)
        mode = spec.get("mode", "hold")
        if mode not in CLUTCH_MODES or (name != "clutch" and "mode" in spec):
            raise BadInput("button mapping: 'mode' (hold|toggle) is for the clutch only")
        devices = spec.get("devices", list(ARMS))
        if not isinstance(devices, list) or not devices or not set(devices) <= set(ARMS):
            raise BadInput("button mapping: action %r devices must be a list of left/right" % name)
        actions[name] = ActionSpec(name, spec["input"], press, release, mode, list(devices))
    return ButtonMapping(inputs, actions)


def default_mapping_path() -> Path:
    """config/vr_buttons.yaml of the safe_teleop package (source tree or installed share)."""
    from safe_teleop import resources

    candidate = resources.config_dir() / "vr_buttons.yaml"
    if candidate.is_file():
        return candidate
    raise BadInput("%s not found; pass a mapping file" % candidate)


def load_mapping(path: Optional[str] = None) -> ButtonMapping:
    """The mapping from a YAML file (None or "": the package default)."""
    return mapping_from_dict(read_yaml(path or default_mapping_path(), "button mapping file"))


class PressDetector:
    """Held state of one input with hysteresis, and its press/release edges."""

    def __init__(self, press: float, release: float):
        self.press, self.release = press, release
        self.held = False

    def update(self, value: float) -> Tuple[bool, bool, bool]:
        """(held, pressed_now, released_now) after a new input value (NaN counts as released)."""
        was = self.held
        if value != value:  # NaN
            self.held = False
        elif self.held:
            self.held = value > self.release
        else:
            self.held = value >= self.press
        return self.held, self.held and not was, was and not self.held


class ClutchSwitch:
    """Whether the operator asks for an arm to be engaged (hold or toggle), with a latch that
    a tracking loss sets: then only a fresh press engages again."""

    def __init__(self, mode: str):
        self.mode = mode
        self.wants = False
        self.latched = False   # True after force_release(): wait for a fresh press

    def update(self, held: bool, pressed: bool) -> bool:
        if self.latched:
            if not pressed:
                return False
            self.latched = False
            self.wants = True
            return True
        if self.mode == "hold":
            self.wants = held
        elif pressed:
            self.wants = not self.wants
        return self.wants

    def force_release(self) -> None:
        """Disengage now and ignore the button until it is pressed again."""
        self.wants = False
        self.latched = True


@dataclass
class ButtonFrame:
    """What one controller's buttons say after a sample (per arm)."""

    clutch_wants: bool
    clutch_pressed: bool
    gripper_toggled: bool
    gripper_closed: bool
    ptt_held: bool


class ArmButtons:
    """The button logic of one controller: clutch switch, gripper toggle, PTT held."""

    def __init__(self, mapping: ButtonMapping, device: str):
        self.mapping = mapping
        self.device = device
        a = mapping.actions
        self._clutch = PressDetector(a["clutch"].press, a["clutch"].release)
        self._gripper = PressDetector(a["gripper"].press, a["gripper"].release)
        self._ptt = PressDetector(a["ptt"].press, a["ptt"].release)
        self.clutch = ClutchSwitch(a["clutch"].mode)
        self.gripper_closed = False

    def update(self, inputs: Dict[str, float]) -> ButtonFrame:
        a = self.mapping.actions
        held, pressed, _ = self._clutch.update(float(inputs.get(a["clutch"].input, 0.0)))
        wants = self.clutch.update(held, pressed)
        _, g_pressed, _ = self._gripper.update(float(inputs.get(a["gripper"].input, 0.0)))
        if g_pressed:
            self.gripper_closed = not self.gripper_closed
        ptt_held, _, _ = self._ptt.update(float(inputs.get(a["ptt"].input, 0.0)))
        ptt_held = ptt_held and self.device in a["ptt"].devices
        return ButtonFrame(wants, pressed, g_pressed, self.gripper_closed, ptt_held)
