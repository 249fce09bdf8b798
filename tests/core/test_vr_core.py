"""The VR core end to end: parameters, feedforward twist, scaling, bad input, generated streams."""

import math
from pathlib import Path

import numpy as np
import pytest

from safe_teleop import rotations
from safe_teleop.errors import BadInput
from safe_teleop.vr.backends.replay_backend import read_csv
from safe_teleop.vr.buttons import load_mapping
from safe_teleop.vr.core import VrCore
from safe_teleop.vr.data import ControllerSample
from safe_teleop.vr.offline import run_stream
from safe_teleop.vr.params import VrParams, load_params

ROOT = Path(__file__).resolve().parents[2]
CONFIG = ROOT / "catkin_ws" / "src" / "safe_teleop" / "config"
DATA = ROOT / "tests" / "data" / "vr"
RATE_HZ = 100.0
REST = np.array([0.2, 1.1, -0.35])


def test_config_file_holds_the_defaults():
    assert load_params(str(CONFIG / "vr.yaml")).as_dict() == VrParams.from_dict({}).as_dict()


@pytest.mark.parametrize("data, reason", [
    ({"rate_hz": 50}, ">= 90"),
    ({"position_scale": 0.3}, r"\[0.5, 1.0\]"),
    ({"position_scale": "fast"}, "number"),
    ({"q_world_vr": [0, 0, 0, 2]}, "unit quaternion"),
    ({"backend": "keyboard"}, "backend"),
    ({"tracking": {"max_jump_m": -1}}, "max_jump_m"),
    ({"haptics": {"max_pulse_us": 5000}}, "1..3999"),
    ({"filtre": {}}, "unknown key"),
    ({"home": {"left": [0, 0, 0, 0, 0, 0, 1]}}, "left and right"),
    ({"rate_hz": float("nan")}, "finite"),
])
def test_bad_parameters_are_refused_with_the_key(data, reason):
    with pytest.raises(BadInput, match=reason):
        VrParams.from_dict(data)


def test_feedforward_is_the_scaled_controller_velocity_in_the_world_frame():
    params = VrParams.from_dict({"position_scale": 0.5})
    core = VrCore(params, load_mapping())
    v_vr = np.array([0.1, 0.0, -0.2])      # m/s: VR +x (world -y), VR -z (world +x)
    w_vr = np.array([0.0, 0.4, 0.0])       # rad/s about VR up (world +z)
    for k in range(200):
        t = k / RATE_HZ
        q = rotations.from_rotvec(w_vr * t)
        out = core.update(ControllerSample(t, "left", REST + v_vr * t, q, True, {"grip": 1.0}))
    r = out.reference
    assert r.engaged
    assert r.linear == pytest.approx([0.5 * 0.2, -0.5 * 0.1, 0.0], abs=1e-4)
    assert r.angular == pytest.approx([0.0, 0.0, 0.4], abs=1e-4)


def test_bad_samples_and_poses_are_refused():
    core = VrCore(VrParams.from_dict({}), load_mapping())
    sample = ControllerSample(0.0, "middle", REST, rotations.IDENTITY.copy())
    with pytest.raises(BadInput, match="unknown device"):
        core.update(sample)
    core.update(ControllerSample(1.0, "left", REST, rotations.IDENTITY.copy()))
    with pytest.raises(BadInput, match="back in time"):
        core.update(ControllerSample(0.5, "left", REST, rotations.IDENTITY.copy()))
    with pytest.raises(BadInput, match="not finite"):
        core.update(ControllerSample(1.1, "left", REST, rotations.IDENTITY.copy()),
                    (np.array([math.nan, 0.0, 0.0]), rotations.IDENTITY))


@pytest.mark.parametrize("name", ["sweep", "clutch_cycles", "tracking_loss", "sweep_8s"])
def test_generated_streams_run_through_the_core(name):
    mapping = load_mapping()
    samples = read_csv(str(DATA / (name + ".csv")), mapping)
    result = run_stream(VrCore(VrParams.from_dict({}), mapping), samples)
    for arm in ("left", "right"):
        refs = result["references"][arm]
        assert len(refs) == sum(1 for s in samples if s.device == arm)
        assert any(r["engaged"] for r in refs) and not refs[0]["engaged"]
        for r in refs:
            q = np.array(r["pose"][3:])
            assert abs(np.linalg.norm(q) - 1.0) < 1e-9
        # consecutive references never jump more than a hand can move in one sample
        # (scaled), except at a re-engagement from a tf pose, which offline never happens
        p = np.array([r["pose"][:3] for r in refs])
        assert np.linalg.norm(np.diff(p, axis=0), axis=1).max() < 0.03
