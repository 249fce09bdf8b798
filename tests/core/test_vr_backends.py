"""Backends: openvr fails clearly without a VR runtime; CSV/bag replay; the scripted operator."""

import math
import sys
from pathlib import Path

import numpy as np
import pytest

from safe_teleop import rotations
from safe_teleop.errors import BadInput
from safe_teleop.vr.backends import make_backend
from safe_teleop.vr.backends.openvr_backend import (
    OpenVrBackend,
    VrRuntimeUnavailable,
    import_openvr,
)
from safe_teleop.vr.backends.replay_backend import (
    POSE_COLUMNS,
    ReplayBackend,
    read_bag,
    read_csv,
    write_csv,
)
from safe_teleop.vr.backends.scripted_backend import ScriptedBackend, ScriptedOperator
from safe_teleop.vr.buttons import load_mapping
from safe_teleop.vr.data import ControllerSample
from safe_teleop.vr.params import ScriptedParams, VrParams

DATA = Path(__file__).resolve().parents[2] / "tests" / "data" / "vr"
HEADER = ",".join(POSE_COLUMNS + ("trigger", "grip", "menu"))


def runtime_installed() -> bool:
    try:
        return bool(import_openvr().isRuntimeInstalled())
    except VrRuntimeUnavailable:
        return False


@pytest.mark.skipif(runtime_installed(), reason="an OpenVR runtime is installed here")
def test_openvr_backend_fails_with_a_clear_message_without_a_runtime():
    with pytest.raises(VrRuntimeUnavailable) as err:
        OpenVrBackend(load_mapping())
    message = str(err.value)
    assert "SteamVR" in message and "docs/vr.md" in message
    with pytest.raises(VrRuntimeUnavailable):
        make_backend(VrParams.from_dict({"backend": "openvr"}), load_mapping())


def test_openvr_backend_without_pyopenvr_says_how_to_install_it(monkeypatch):
    monkeypatch.setitem(sys.modules, "openvr", None)  # makes `import openvr` raise ImportError
    with pytest.raises(VrRuntimeUnavailable, match="requirements/vr.txt"):
        OpenVrBackend(load_mapping())


def test_pyopenvr_is_installed_as_pinned():
    pinned = (Path(__file__).resolve().parents[2] / "requirements" / "vr.txt").read_text()
    openvr = import_openvr()
    from importlib.metadata import version

    assert "openvr==%s" % version("openvr") in pinned
    assert hasattr(openvr, "init") and hasattr(openvr, "VRApplication_Background")


def test_csv_round_trip(tmp_path):
    mapping = load_mapping()
    samples = ScriptedOperator(ScriptedParams(duration_s=2.0), mapping).generate(90.0)
    back = read_csv(str(write_csv(samples, str(tmp_path / "s.csv"), mapping)), mapping)
    assert len(back) == len(samples) == 360
    for a, b in zip(samples, back):
        assert a.device == b.device and a.t == pytest.approx(b.t, abs=1e-6)
        assert np.allclose(a.position, b.position, atol=1e-6)
        assert a.inputs["grip"] == b.inputs["grip"]


def write(tmp_path, text):
    p = tmp_path / "stream.csv"
    p.write_text(text)
    return str(p)


@pytest.mark.parametrize("text, reason", [
    ("", "empty"),
    (HEADER + "\n", "no samples"),
    ("t,device,x\n0,left,1\n", "lacks column"),
    (HEADER + "\n0,left,0,1,0,0,0,0,1,1,0,0\n", "fields"),
    (HEADER + "\n0,left,0,one,0,0,0,0,1,1,0,0,0\n", "line 2: column y is not a number"),
    (HEADER + "\n0,middle,0,1,0,0,0,0,1,1,0,0,0\n", "left or right"),
    (HEADER + "\n1,left,0,1,0,0,0,0,1,1,0,0,0\n0,left,0,1,0,0,0,0,1,1,0,0,0\n", "back in time"),
    (HEADER + "\n0,left,0,1,0,0,0,0,1,maybe,0,0,0\n", "valid must be"),
    (HEADER + "\nnan,left,0,1,0,0,0,0,1,1,0,0,0\n", "t is not finite"),
])
def test_malformed_csv_is_bad_input_with_a_reason(tmp_path, text, reason):
    with pytest.raises(BadInput, match=reason):
        read_csv(write(tmp_path, text), load_mapping())


def test_nan_pose_is_data_not_bad_input(tmp_path):
    text = HEADER + "\n0,left,nan,nan,nan,0,0,0,1,0,0,0,0\n"
    s = read_csv(write(tmp_path, text), load_mapping())[0]
    assert not s.valid and math.isnan(s.position[0])


def test_replay_plays_against_the_clock_with_speed_and_loop():
    mapping = load_mapping()
    samples = read_csv(str(DATA / "sweep_8s.csv"), mapping)
    b = ReplayBackend(samples, speed=2.0)
    b.start(100.0)
    first = b.poll(101.0)                    # 1 s of wall time = 2 s of stream
    assert first and max(s.t for s in first) <= 2.0 and max(s.t for s in first) > 1.95
    assert not b.finished and b.poll(101.0) == []
    b.poll(110.0)
    assert b.finished
    looped = ReplayBackend(samples, speed=1.0, loop=True)
    looped.start(0.0)
    ts = [s.t for s in looped.poll(17.0)]
    assert np.all(np.diff(ts) >= 0.0) and ts[-1] > 16.0 and len(ts) > 2 * len(samples)


def test_scripted_operator_is_deterministic_and_polled_at_rate():
    mapping = load_mapping()
    op = ScriptedOperator(ScriptedParams(scenario="sweep"), mapping)
    a, b = op.sample("left", 3.21), op.sample("left", 3.21)
    assert np.array_equal(a.position, b.position) and a.inputs == b.inputs
    backend = ScriptedBackend(op, rate_hz=100.0)
    backend.start(50.0)
    got = backend.poll(50.5)
    assert len(got) == 2 * 51 and {s.device for s in got} == {"left", "right"}
    with pytest.raises(BadInput, match="scenario"):
        ScriptedOperator(ScriptedParams(scenario="dance"), mapping)


def test_make_backend_replay_needs_a_file():
    with pytest.raises(BadInput, match="replay/file"):
        make_backend(VrParams.from_dict({"backend": "replay"}), load_mapping())
    b = make_backend(VrParams.from_dict({"backend": "replay",
                                         "replay": {"file": str(DATA / "sweep_8s.csv")}}),
                     load_mapping())
    assert isinstance(b, ReplayBackend)


def test_rosbag_stream(tmp_path):
    rosbag = pytest.importorskip("rosbag")
    import rospy
    from geometry_msgs.msg import PoseStamped
    from sensor_msgs.msg import Joy

    path = str(tmp_path / "s.bag")
    with rosbag.Bag(path, "w") as bag:
        for k in range(10):
            stamp = rospy.Time.from_sec(1.0 + k / 100.0)
            joy = Joy()
            joy.header.stamp = stamp
            joy.buttons = [1, 0, 0]              # grip, menu, trackpad (buttons in file order)
            joy.axes = [0.9, 0.0, 0.0]           # trigger, trackpad_x, trackpad_y
            bag.write("/vr/left/joy", joy, stamp)
            pose = PoseStamped()
            pose.header.stamp = stamp
            pose.pose.position.x, pose.pose.position.y = 0.1 * k, 1.0
            pose.pose.orientation.w = 1.0
            bag.write("/vr/left/pose", pose, stamp)
    samples = read_bag(path, load_mapping())
    assert len(samples) == 10 and samples[3].t == pytest.approx(1.03)
    assert samples[3].position == pytest.approx([0.3, 1.0, 0.0])
    assert samples[3].inputs["grip"] == 1.0 and samples[3].inputs["trigger"] == pytest.approx(0.9)
    assert np.allclose(samples[0].orientation, rotations.IDENTITY)
    with pytest.raises(BadInput):
        read_bag(str(tmp_path / "none.bag"), load_mapping())


def test_sample_dataclass_defaults():
    s = ControllerSample(0.0, "left", np.zeros(3), rotations.IDENTITY.copy())
    assert s.valid and s.inputs == {}
