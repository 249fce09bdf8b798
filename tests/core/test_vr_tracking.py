"""Tracking loss: invalid pose or a jump disengages that arm, vibrates, logs; a fresh clutch
press resumes."""

import math

import numpy as np
import pytest

from safe_teleop import rotations
from safe_teleop.vr.backends.scripted_backend import ScriptedOperator
from safe_teleop.vr.buttons import load_mapping
from safe_teleop.vr.core import VrCore
from safe_teleop.vr.data import ControllerSample
from safe_teleop.vr.offline import run_stream
from safe_teleop.vr.params import TrackingParams, VrParams
from safe_teleop.vr.tracking import TrackingMonitor

RATE_HZ = 100.0
REST = np.array([0.2, 1.1, -0.35])


def s(t, pos=REST, grip=1.0, valid=True, q=None, device="right"):
    return ControllerSample(t, device, np.asarray(pos, dtype=float),
                            rotations.IDENTITY.copy() if q is None else np.asarray(q, dtype=float),
                            valid, {"grip": grip})


def engaged_core():
    core = VrCore(VrParams.from_dict({}), load_mapping())
    for k in range(20):
        out = core.update(s(k / RATE_HZ))
    assert out.reference.engaged
    return core, 20


@pytest.mark.parametrize("bad, why", [
    (dict(valid=False), "invalid"),
    (dict(pos=[math.nan, 1.0, 0.0]), "not finite"),
    (dict(q=[0.0, 0.0, 0.0, 0.3]), "quaternion norm"),
    (dict(pos=REST + [0.2, 0.0, 0.0]), "position jumped"),
    (dict(q=rotations.from_rotvec([0.0, 1.2, 0.0])), "orientation jumped"),
])
def test_loss_disengages_vibrates_logs_and_needs_a_fresh_press(bad, why):
    core, k = engaged_core()
    held_before = core.arms["right"].reference.position.copy()
    out = core.update(s(k / RATE_HZ, **bad))
    kinds = [e.kind for e in out.events]
    assert "tracking_lost" in kinds and "disengaged" in kinds
    assert why in [e for e in out.events if e.kind == "tracking_lost"][0].message
    assert not out.reference.engaged
    assert out.reference.position == pytest.approx(held_before, abs=1e-3)
    assert out.haptics and out.haptics[0].reason == "tracking_loss"
    assert out.haptics[0].intensity == 1.0
    # tracking comes back while the clutch is still held: the arm stays disengaged
    pulses = list(out.haptics)
    after = REST + [0.2, 0.0, 0.0] if "position" in why else REST  # where the jump went
    for j in range(1, 60):
        out = core.update(s((k + j) / RATE_HZ, pos=after))
        pulses += out.haptics
        assert not out.reference.engaged
    # the alarm lasted loss_vibrate_s at the haptic rate
    alarm = [p for p in pulses if p.reason == "tracking_loss"]
    assert len(alarm) == pytest.approx(0.5 * 20.0, abs=1)
    # release and press again: engaged, from where the reference was held
    k += 60
    core.update(s(k / RATE_HZ, pos=after, grip=0.0))
    out = core.update(s((k + 1) / RATE_HZ, pos=after, grip=1.0))
    assert out.reference.engaged
    assert "engaged" in [e.kind for e in out.events]


def test_small_steps_are_not_jumps_and_the_other_arm_is_unaffected():
    core, k = engaged_core()
    for j in range(20):
        core.update(s((k + j) / RATE_HZ, device="left"))
    out = core.update(s((k + 20) / RATE_HZ, pos=REST + [0.05, 0.0, 0.0]))  # 5 cm < 10 cm bound
    assert out.reference.engaged and not out.events
    out = core.update(s((k + 21) / RATE_HZ, valid=False))
    assert not out.reference.engaged
    assert core.arms["left"].reference.engaged


def test_no_samples_for_longer_than_the_timeout_is_a_loss():
    core, k = engaged_core()
    t_last = (k - 1) / RATE_HZ
    assert not core.tick(t_last + 0.15)["right"].events
    out = core.tick(t_last + 0.25)["right"]
    assert [e.kind for e in out.events][:2] == ["tracking_lost", "disengaged"]
    assert "no sample" in out.events[0].message
    assert not out.reference.engaged and out.haptics


def test_recovery_needs_consecutive_good_samples():
    mon = TrackingMonitor(TrackingParams(recover_samples=5))
    changes = [mon.update(s(k / RATE_HZ)) for k in range(5)]
    assert [c.kind if c else None for c in changes] == [None] * 4 + ["tracking_ok"]
    assert mon.update(s(0.05, valid=False)).kind == "tracking_lost"
    for k in range(4):
        assert mon.update(s(0.06 + k / RATE_HZ)) is None
    mon.update(s(0.06, valid=False))             # a bad sample restarts the count
    assert [mon.update(s(0.2 + k / RATE_HZ)) for k in range(4)] == [None] * 4
    assert mon.update(s(0.3)).kind == "tracking_ok"


def test_scripted_tracking_loss_stream():
    params = VrParams.from_dict({"scripted": {"scenario": "tracking_loss", "duration_s": 20.0}})
    mapping = load_mapping()
    result = run_stream(VrCore(params, mapping), ScriptedOperator(params.scripted, mapping)
                        .generate(90.0))
    lost = [e for e in result["events"] if e["kind"] == "tracking_lost"]
    assert lost and all(e["arm"] == "right" for e in lost)
    assert lost[0]["t"] == pytest.approx(8.0, abs=0.02)
    right = result["references"]["right"]
    # invalid from 8.0 s; the clutch stays held until 9.0 s: no engagement until the fresh
    # press at 10.0 s
    assert not any(r["engaged"] for r in right if 8.0 <= r["t"] < 10.0)
    assert any(r["engaged"] for r in right if 10.0 <= r["t"] < 11.0)
    assert all(r["engaged"] for r in result["references"]["left"] if 2.0 <= r["t"] < 8.9)
    assert any(h["arm"] == "right" and h["intensity"] == 1.0 for h in result["haptics"])
    for r in right:
        assert all(math.isfinite(v) for v in r["pose"])   # a NaN sample never reaches a pose
