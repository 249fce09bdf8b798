"""Button mapping file and logic: gripper toggles on press (not hold), clutch modes, PTT."""

import numpy as np
import pytest
import yaml

from safe_teleop import rotations
from safe_teleop.errors import BadInput
from safe_teleop.vr.buttons import (
    ArmButtons,
    ClutchSwitch,
    PressDetector,
    load_mapping,
    mapping_from_dict,
)
from safe_teleop.vr.core import VrCore
from safe_teleop.vr.data import ControllerSample
from safe_teleop.vr.params import VrParams


def default_dict():
    from safe_teleop.vr.buttons import default_mapping_path

    return yaml.safe_load(default_mapping_path().read_text())


def test_default_mapping_binds_every_action_to_a_known_input():
    m = load_mapping()
    assert m.actions["clutch"].input == "grip" and m.actions["clutch"].mode == "hold"
    assert m.actions["gripper"].input == "trigger"
    assert m.actions["ptt"].input == "menu"
    assert m.action_inputs() == ["grip", "menu", "trigger"]
    assert [row[0] for row in m.table()] == ["clutch", "gripper", "ptt"]


@pytest.mark.parametrize("edit, reason", [
    (lambda d: d.pop("actions"), "'inputs' and 'actions'"),
    (lambda d: d["actions"].pop("ptt"), "exactly"),
    (lambda d: d["actions"]["clutch"].update(input="nope"), "must name one of the inputs"),
    (lambda d: d["inputs"]["grip"].update(kind="lever"), "kind must be"),
    (lambda d: d["inputs"]["grip"].update(openvr="joystick"), "openvr source"),
    (lambda d: d["actions"]["gripper"].update(press=0.2, release=0.6), "release <= press"),
    (lambda d: d["actions"]["gripper"].update(mode="toggle"), "clutch only"),
    (lambda d: d["actions"]["ptt"].update(devices=["middle"]), "left/right"),
    (lambda d: d["actions"]["ptt"].update(colour="red"), "unknown key"),
    (lambda d: d["actions"]["gripper"].update(press="hard"), "numbers"),
])
def test_bad_mappings_are_refused_with_a_reason(edit, reason):
    d = default_dict()
    edit(d)
    with pytest.raises(BadInput, match=reason):
        mapping_from_dict(d)


def test_missing_or_garbage_mapping_file(tmp_path):
    with pytest.raises(BadInput, match="does not exist"):
        load_mapping(str(tmp_path / "none.yaml"))
    bad = tmp_path / "bad.yaml"
    bad.write_text("inputs: [unclosed\n")
    with pytest.raises(BadInput, match="not valid YAML"):
        load_mapping(str(bad))


def test_gripper_toggles_once_per_press_not_while_held():
    arm = ArmButtons(load_mapping(), "right")
    trigger = [0.0] * 5 + [1.0] * 100 + [0.0] * 5 + [1.0] * 3 + [0.0] * 5
    toggles = [arm.update({"trigger": v}).gripper_toggled for v in trigger]
    assert sum(toggles) == 2
    assert arm.gripper_closed is False  # closed, then open again


def test_analog_trigger_hysteresis_does_not_chatter():
    d = PressDetector(press=0.8, release=0.4)
    values = [0.0, 0.85, 0.7, 0.79, 0.81, 0.5, 0.45, 0.81, 0.3, 0.9]
    edges = [d.update(v)[1] for v in values]
    assert edges == [False, True, False, False, False, False, False, False, False, True]
    assert d.update(float("nan")) == (False, False, True)  # NaN counts as released


def test_clutch_hold_and_toggle_modes_and_the_loss_latch():
    hold = ClutchSwitch("hold")
    assert [hold.update(h, p) for h, p in [(True, True), (True, False), (False, False)]] == [
        True, True, False]
    toggle = ClutchSwitch("toggle")
    assert [toggle.update(h, p) for h, p in [(True, True), (False, False), (True, True),
                                             (False, False)]] == [True, True, False, False]
    hold.update(True, True)
    hold.force_release()
    assert hold.update(True, False) is False   # still held: stays released
    assert hold.update(False, False) is False
    assert hold.update(True, True) is True     # a fresh press engages again


def ptt_sample(t, device, menu):
    return ControllerSample(t, device, np.array([0.0, 1.0, 0.0]), rotations.IDENTITY.copy(), True,
                            {"menu": float(menu)})


def test_push_to_talk_is_true_while_held_on_either_controller():
    core = VrCore(VrParams.from_dict({}), load_mapping())
    changes = []
    script = [(0.0, "left", 0), (0.1, "left", 1), (0.2, "right", 1), (0.3, "left", 0),
              (0.4, "right", 0), (0.5, "right", 0)]
    for t, dev, menu in script:
        out = core.update(ptt_sample(t, dev, menu))
        changes.append(out.ptt)
        assert core.ptt == any([menu] + [core.arms[a].ptt_held for a in core.arms])
    # pressed at 0.1 (left), still held when left lets go at 0.3 (right holds), released at 0.4
    assert changes == [None, True, None, None, False, None]


def test_push_to_talk_can_be_limited_to_one_controller():
    d = default_dict()
    d["actions"]["ptt"]["devices"] = ["left"]
    core = VrCore(VrParams.from_dict({}), mapping_from_dict(d))
    assert core.update(ptt_sample(0.0, "right", 1)).ptt is None
    assert core.update(ptt_sample(0.1, "left", 1)).ptt is True
