"""One-Euro filters: bounded lag on ramps, jitter attenuation, velocity estimate, bad input."""

import math

import numpy as np
import pytest

from safe_teleop import rotations
from safe_teleop.errors import BadInput
from safe_teleop.vr.filters import OrientationFilter, PositionFilter
from safe_teleop.vr.params import OneEuroParams, VrParams

RATE_HZ = 100.0


def ramp_lag_s(params: OneEuroParams, speed_mps: float, duration_s: float = 3.0) -> float:
    """Steady-state time lag of the position filter on a ramp along x (s)."""
    f = PositionFilter(params)
    n = int(duration_s * RATE_HZ)
    out = None
    for k in range(n):
        t = k / RATE_HZ
        out = f(t, [speed_mps * t, 0.0, 0.0])
    t_end = (n - 1) / RATE_HZ
    return (speed_mps * t_end - out[0]) / speed_mps


def test_position_lag_is_bounded_by_the_min_cutoff_time_constant():
    slow = OneEuroParams(min_cutoff_hz=3.0, beta=0.0, d_cutoff_hz=5.0)
    lag = ramp_lag_s(slow, 0.2)
    assert lag == pytest.approx(slow.max_lag_s, rel=0.02)  # the bound is tight at beta = 0
    adaptive = OneEuroParams(min_cutoff_hz=3.0, beta=10.0, d_cutoff_hz=5.0)
    for speed in (0.01, 0.1, 0.5, 2.0):
        lag = ramp_lag_s(adaptive, speed)
        assert 0.0 < lag <= adaptive.max_lag_s + 1e-9, speed
    # faster hands, less lag (the One-Euro cutoff grows with speed)
    assert ramp_lag_s(adaptive, 1.0) < 0.5 * ramp_lag_s(adaptive, 0.01)


def test_default_parameters_respect_max_lag():
    p = VrParams.from_dict({})
    assert p.filter.position.max_lag_s <= p.filter.max_lag_s
    assert p.filter.orientation.max_lag_s <= p.filter.max_lag_s
    assert ramp_lag_s(p.filter.position, 0.3) <= p.filter.max_lag_s


def test_lag_bound_is_enforced_by_validation():
    with pytest.raises(BadInput, match="max_lag_s"):
        VrParams.from_dict({"filter": {"position": {"min_cutoff_hz": 1.0}, "max_lag_s": 0.06}})


def test_orientation_lag_is_bounded():
    params = OneEuroParams(min_cutoff_hz=3.0, beta=1.0, d_cutoff_hz=5.0)
    f = OrientationFilter(params)
    w = 1.0  # rad/s about z
    n = int(3.0 * RATE_HZ)
    for k in range(n):
        t = k / RATE_HZ
        out = f(t, rotations.from_rotvec([0.0, 0.0, w * t]))
    truth = rotations.from_rotvec([0.0, 0.0, w * (n - 1) / RATE_HZ])
    lag_s = rotations.angle_between(out, truth) / w
    assert 0.0 < lag_s <= params.max_lag_s + 1e-9
    assert f.angular_velocity == pytest.approx([0.0, 0.0, w], abs=1e-3)


def test_jitter_at_rest_is_attenuated_and_velocity_is_estimated():
    rng = np.random.default_rng(1)
    f = PositionFilter(OneEuroParams(min_cutoff_hz=3.0, beta=10.0, d_cutoff_hz=5.0))
    noisy = 1e-3 * rng.standard_normal((500, 3))
    out = np.array([f(k / RATE_HZ, x) for k, x in enumerate(noisy)])
    assert out[100:].std() < 0.5 * noisy[100:].std()
    g = PositionFilter(OneEuroParams(min_cutoff_hz=3.0, beta=10.0, d_cutoff_hz=5.0))
    for k in range(300):
        g(k / RATE_HZ, [0.0, 0.25 * k / RATE_HZ, 0.0])
    assert g.velocity == pytest.approx([0.0, 0.25, 0.0], abs=1e-6)


def test_reset_passes_the_next_sample_through():
    f = PositionFilter(OneEuroParams())
    for k in range(50):
        f(k / RATE_HZ, [0.0, 0.0, 0.0])
    f.reset()
    assert f(1.0, [1.0, 2.0, 3.0]) == pytest.approx([1.0, 2.0, 3.0])
    assert np.all(f.velocity == 0.0)


def test_bad_samples_are_refused_with_a_reason():
    f = PositionFilter(OneEuroParams())
    f(0.0, [0.0, 0.0, 0.0])
    with pytest.raises(BadInput, match="not finite"):
        f(0.01, [math.nan, 0.0, 0.0])
    with pytest.raises(BadInput, match="backwards"):
        f(-1.0, [0.0, 0.0, 0.0])
    with pytest.raises(BadInput, match="no direction"):
        OrientationFilter(OneEuroParams())(0.0, [0.0, 0.0, 0.0, 0.0])
    # a repeated timestamp is not an error: the value is kept
    assert f(0.0, [5.0, 5.0, 5.0]) == pytest.approx([0.0, 0.0, 0.0])
