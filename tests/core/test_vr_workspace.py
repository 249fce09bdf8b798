"""Workspace box: calibration from a sweep, YAML, clamping that keeps publishing, haptics."""

from pathlib import Path

import numpy as np
import pytest

from safe_teleop import rotations
from safe_teleop.errors import BadInput
from safe_teleop.vr.buttons import load_mapping
from safe_teleop.vr.calibration import Calibrator
from safe_teleop.vr.core import VrCore
from safe_teleop.vr.data import ControllerSample, Reference
from safe_teleop.vr.params import VrParams
from safe_teleop.vr.workspace import (
    Box,
    WorkspaceClamp,
    fit_box,
    haptic_intensity,
    load_box,
    save_box,
)

RATE_HZ = 100.0
REST = np.array([0.2, 1.1, -0.35])
BOX = Box(np.array([0.3, -0.6, 0.5]), np.array([0.8, 0.2, 1.2]))
EE = (np.array([0.6, -0.3, 0.9]), np.array([0.0, 0.0, 0.0, 1.0]))


def test_fit_box_is_the_bounding_box_of_the_swept_hull():
    rng = np.random.default_rng(3)
    pts = rng.uniform([0.3, -0.5, 0.6], [0.9, 0.5, 1.3], size=(2000, 3))
    box = fit_box(np.vstack([pts, [[np.nan, 0.0, 0.0]]]))  # a dropped sample is ignored
    assert box.lo == pytest.approx(pts.min(axis=0))
    assert box.hi == pytest.approx(pts.max(axis=0))
    assert box.samples == 2000
    assert 0.0 < box.hull_volume_m3 <= np.prod(box.hi - box.lo)


@pytest.mark.parametrize("points, reason", [
    (np.zeros((3, 3)), "at least 4"),
    (np.c_[np.random.default_rng(0).uniform(size=(50, 2)), np.zeros(50)], "spans only"),
    (np.zeros((10, 2)), "N x 3"),
])
def test_degenerate_sweeps_are_refused(points, reason):
    with pytest.raises(BadInput, match=reason):
        fit_box(points)


def test_box_yaml_round_trip_and_bad_files(tmp_path):
    path = save_box(BOX, str(tmp_path / "box.yaml"))
    back = load_box(str(path))
    assert back.lo == pytest.approx(BOX.lo) and back.hi == pytest.approx(BOX.hi)
    assert back.frame == "world"
    (tmp_path / "flat.yaml").write_text("min: [0, 0, 0]\nmax: [1, 1, 0]\n")
    with pytest.raises(BadInput, match="max > min"):
        load_box(str(tmp_path / "flat.yaml"))
    (tmp_path / "words.yaml").write_text("min: [a, b, c]\nmax: [1, 1, 1]\n")
    with pytest.raises(BadInput, match="numbers"):
        load_box(str(tmp_path / "words.yaml"))
    with pytest.raises(BadInput, match="does not exist"):
        load_box(str(tmp_path / "none.yaml"))


def test_default_workspace_file_loads():
    cfg = (Path(__file__).resolve().parents[2] / "catkin_ws" / "src" / "safe_teleop" / "config"
           / "workspace_default.yaml")
    box = load_box(str(cfg))
    assert np.all(box.hi - box.lo > 0.5)


def test_distance_and_haptic_intensity_are_monotone():
    # walk from the centre out through the +x face
    xs = np.linspace(0.55, 0.95, 200)
    d = np.array([BOX.distance_inside([x, -0.2, 0.85]) for x in xs])
    assert np.all(np.diff(d) < 0)
    assert d[0] > 0 and d[-1] < 0
    intensity = np.array([haptic_intensity(v, 0.08) for v in d])
    assert np.all(np.diff(intensity) >= 0)          # grows as the point nears the face
    assert intensity[0] == 0.0 and intensity[-1] == 1.0
    assert haptic_intensity(0.04, 0.08) == pytest.approx(0.5)


def test_clamp_stretches_for_an_outside_engagement_and_never_jumps():
    clamp = WorkspaceClamp(BOX)
    outside = np.array([1.0, 0.0, 0.9])
    assert clamp.reset(outside) is True
    p, axes = clamp(outside)
    assert p == pytest.approx(outside) and not axes.any()      # no jump at engagement
    p, axes = clamp(outside + [0.05, 0.0, 0.0])                 # further out: held
    assert p[0] == pytest.approx(1.0) and axes[0]
    p, _ = clamp([0.9, 0.0, 0.9])                               # inward: follows
    assert p[0] == pytest.approx(0.9)
    p, _ = clamp([0.95, 0.0, 0.9])                              # and the limit came with it
    assert p[0] == pytest.approx(0.9)
    clamp(BOX.hi - 0.01)
    p, _ = clamp([0.85, 0.0, 0.9])                              # back to the real box
    assert p[0] == pytest.approx(BOX.hi[0])


def push_out_stream(core, speed_mps=0.1, duration_s=6.0):
    """Clutch held, the right controller moves steadily along VR -z (world +x)."""
    outs = []
    n = int(duration_s * RATE_HZ)
    for k in range(n):
        t = k / RATE_HZ
        x = speed_mps * max(0.0, t - 0.2)
        s = ControllerSample(t, "right", REST + [0.0, 0.0, -x], rotations.IDENTITY.copy(), True,
                             {"grip": 1.0})
        outs.append(core.update(s, EE))
    return outs


def test_clamped_reference_keeps_being_published_at_the_face():
    params = VrParams.from_dict({})
    core = VrCore(params, load_mapping(), BOX)
    outs = push_out_stream(core)
    refs = [o.reference for o in outs]
    assert len(refs) == 600                        # one reference per sample, clamped or not
    engaged = [r for r in refs if r.engaged]
    assert len(engaged) > 550
    assert max(r.position[0] for r in refs) == pytest.approx(BOX.hi[0])
    clamped = [r for r in engaged if r.clamped]
    assert len(clamped) > 100
    for r in clamped:
        assert r.position[0] == pytest.approx(BOX.hi[0])
        assert r.linear[0] == 0.0                  # no feedforward into the face
        assert r.position[1:] == pytest.approx(EE[0][1:], abs=1e-6)
    events = [e.kind for o in outs for e in o.events]
    assert "clamped" in events


def test_haptic_pulses_grow_as_the_reference_nears_the_face():
    params = VrParams.from_dict({})
    core = VrCore(params, load_mapping(), BOX)
    outs = push_out_stream(core)
    pulses = [h for o in outs for h in o.haptics]
    assert pulses and all(h.reason == "workspace" for h in pulses)
    values = [h.intensity for h in pulses]
    assert np.all(np.diff(values) >= -1e-12)
    assert values[-1] == 1.0
    assert max(h.duration_us for h in pulses) == params.haptics.max_pulse_us
    times = [h.t for h in pulses]
    assert np.min(np.diff(times)) >= 1.0 / params.haptics.rate_hz - 1e-9
    # no pulse while the reference is farther than margin_m from every face
    first_ref = [o.reference for o in outs if o.haptics][0]
    assert BOX.distance_inside(first_ref.position) <= params.haptics.margin_m


def test_box_in_another_frame_is_refused():
    with pytest.raises(BadInput, match="frame"):
        VrCore(VrParams.from_dict({}), load_mapping(), Box(BOX.lo, BOX.hi, frame="odom"))


def test_calibrator_fits_the_engaged_references_only():
    cal = Calibrator("world", padding_m=0.01)
    rng = np.random.default_rng(5)
    for p in rng.uniform([0.4, -0.4, 0.7], [0.7, 0.4, 1.1], size=(300, 3)):
        assert cal.add(Reference(0.0, "left", p, rotations.IDENTITY, np.zeros(3), np.zeros(3),
                                 True))
    assert not cal.add(Reference(0.0, "left", np.array([5.0, 5.0, 5.0]), rotations.IDENTITY,
                                 np.zeros(3), np.zeros(3), False))
    box = cal.fit()
    assert np.all(box.lo > [0.38, -0.42, 0.68]) and np.all(box.hi < [0.72, 0.42, 1.12])
    with pytest.raises(BadInput):
        Calibrator().fit()
