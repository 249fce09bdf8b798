"""Clutch: no jump on engage/re-engage, re-engagement from the end-effector pose, no drift."""

import numpy as np
import pytest

from safe_teleop import rotations
from safe_teleop.vr.buttons import load_mapping
from safe_teleop.vr.clutch import Clutch
from safe_teleop.vr.core import VrCore
from safe_teleop.vr.data import ControllerSample
from safe_teleop.vr.params import VrParams

RATE_HZ = 100.0
Q_WV = [0.5, -0.5, -0.5, 0.5]  # VR -z -> world +x, VR +x -> world -y, VR +y -> world +z
REST = np.array([0.2, 1.1, -0.35])


def sample(t, pos, grip, q=None, device="right", **extra):
    inputs = {"grip": float(grip)}
    inputs.update(extra)
    return ControllerSample(t, device, np.asarray(pos, dtype=float),
                            rotations.IDENTITY.copy() if q is None else q, True, inputs)


def test_mapping_is_exact_at_engagement_and_scaled_after():
    c = Clutch(0.7, Q_WV)
    p_e, q_e = np.array([0.6, -0.3, 0.9]), rotations.from_rotvec([0.0, 0.0, 0.4])
    q_c = rotations.from_rotvec([0.1, 0.2, 0.3])
    c.engage(p_e, q_e, REST, q_c)
    p, q = c.map_pose(REST, q_c)
    assert np.allclose(p, p_e) and rotations.angle_between(q, q_e) < 1e-12
    # 10 cm along VR -z (away from the operator) = 7 cm along world +x
    p, _ = c.map_pose(REST + [0.0, 0.0, -0.1], q_c)
    assert p - p_e == pytest.approx([0.07, 0.0, 0.0])
    # turning the controller 0.5 rad about VR up turns the reference 0.5 rad about world z
    turn = rotations.from_rotvec([0.0, 0.5, 0.0])
    _, q = c.map_pose(REST, rotations.multiply(turn, q_c))
    expected = rotations.multiply(rotations.from_rotvec([0.0, 0.0, 0.5]), q_e)
    assert rotations.angle_between(q, expected) < 1e-9
    v, w = c.map_twist([0.0, 0.0, -1.0], [0.0, 1.0, 0.0])
    assert v == pytest.approx([0.7, 0.0, 0.0]) and w == pytest.approx([0.0, 0.0, 1.0])


def run_cycles(core, cycles, stroke_m, ee_error_m=0.0):
    """Ratchet: engaged stroke forward, dwell, release, stroke back, dwell, press again.

    The robot is simulated as following the last reference with a constant error of
    ee_error_m along world z. Returns (references, firsts): firsts holds, per engagement,
    (its first reference, the end-effector pose given then, its index in references)."""
    refs, firsts = [], []
    t = 0.0
    phase = [("rest", 0.3, False)]
    for _ in range(cycles):
        phase += [("rest", 0.05, True), ("out", 0.5, True), ("rest", 0.3, True),
                  ("back", 0.5, False), ("rest", 0.3, False)]
    x = 0.0
    last = None
    for kind, dur, grip in phase:
        n = int(round(dur * RATE_HZ))
        for _ in range(n):
            if kind == "out":
                x += stroke_m / n
            elif kind == "back":
                x -= stroke_m / n
            ee = None
            if last is not None:
                ee = (last.position + [0.0, 0.0, ee_error_m], last.orientation)
            out = core.update(sample(t, REST + [0.0, 0.0, -x], grip), ee)
            r = out.reference
            if any(e.kind == "engaged" for e in out.events):
                firsts.append((r, ee, len(refs)))
            refs.append(r)
            last = r
            t += 1.0 / RATE_HZ
    return refs, firsts


def test_reengage_starts_at_the_end_effector_pose_within_1mm():
    params = VrParams.from_dict({})
    core = VrCore(params, load_mapping())
    refs, firsts = run_cycles(core, 5, 0.05, ee_error_m=0.004)  # the arm lags 4 mm
    assert len(firsts) == 5
    for r, ee, _ in firsts[1:]:
        jump = np.linalg.norm(r.position - ee[0])
        assert jump < 1e-3
        assert rotations.angle_between(r.orientation, ee[1]) < 1e-3
    # while disengaged the reference holds still, and it is flagged disengaged
    disengaged = [r for r in refs if not r.engaged]
    assert disengaged and all(np.all(r.linear == 0.0) for r in disengaged)


def test_offsets_never_accumulate_over_many_clutch_cycles():
    params = VrParams.from_dict({})
    core = VrCore(params, load_mapping())
    cycles, stroke = 20, 0.05
    refs, firsts = run_cycles(core, cycles, stroke)
    start = firsts[0][0].position
    # each engaged stroke moves the reference by scale * stroke along world x, nothing else
    advance = refs[-1].position - start
    assert advance[0] == pytest.approx(cycles * params.position_scale * stroke, abs=1e-3)
    assert np.abs(advance[1:]).max() < 1e-6
    # re-engagement without an end-effector pose: continues from the held reference exactly
    for r, _, i in firsts[1:]:
        assert np.linalg.norm(r.position - refs[i - 1].position) < 1e-3


def test_engagement_without_any_pose_starts_from_home():
    params = VrParams.from_dict({})
    core = VrCore(params, load_mapping())
    for k in range(20):
        out = core.update(sample(k / RATE_HZ, REST, grip=k >= 10))
    assert out.reference.engaged
    assert out.reference.position == pytest.approx(params.home["right"][:3])
