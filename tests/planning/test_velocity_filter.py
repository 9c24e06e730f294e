"""The smoothing filter (11): exact discretisation, critically damped, configured rise time."""

import math

import numpy as np
import pytest

from cocarry.errors import InvalidParameter
from cocarry.planning import CriticallyDampedFilter, omega_from_rise_time


@pytest.mark.parametrize("rise", [0.3, 0.6, 1.5])
def test_step_response_is_critically_damped_with_the_rise_time(rise):
    period = 0.005
    w = omega_from_rise_time(rise)
    f = CriticallyDampedFilter(w, period, channels=1)
    y = []
    for k in range(1, int(10 * rise / period)):
        y.append(f.step(np.array([0.5]))[0] / 0.5)
        t = k * period
        # Samples of the continuous step response 1 - (1 + w t) exp(-w t), to rounding.
        assert y[-1] == pytest.approx(1.0 - (1.0 + w * t) * math.exp(-w * t), abs=1e-12)
    y = np.array(y)
    assert np.all(np.diff(y) >= 0.0) and y.max() <= 1.0  # no overshoot: critically damped
    t10 = (np.argmax(y >= 0.1) + 1) * period
    t90 = (np.argmax(y >= 0.9) + 1) * period
    assert t90 - t10 == pytest.approx(rise, abs=period)


def test_acceleration_matches_finite_differences():
    f = CriticallyDampedFilter(4.0, 0.001, channels=3)
    cmd = np.array([0.5, -0.2, 0.3])
    for _ in range(100):
        f.step(cmd)
    r0 = f.rate.copy()
    a0 = f.acceleration(cmd)
    f.step(cmd)
    a1 = f.acceleration(cmd)
    # The mean acceleration over the period lies between its values at both ends.
    mean = (f.rate - r0) / 0.001
    np.testing.assert_allclose(mean, 0.5 * (a0 + a1), rtol=1e-4)


@pytest.mark.parametrize(
    ("omega", "period"), [(0.0, 0.01), (-1.0, 0.01), (1.0, 0.0), (math.nan, 0.1)]
)
def test_invalid(omega, period):
    with pytest.raises(InvalidParameter):
        CriticallyDampedFilter(omega, period)


@pytest.mark.parametrize("channels", [3, 4])
def test_unrolled_channels_equal_the_general_loop_bit_for_bit(channels):
    # The three- and four-channel filters (the planners', the hands' servo) are unrolled for
    # speed; a six-channel filter runs the general loop on the same inputs twice over.
    rng = np.random.default_rng(5)
    small = CriticallyDampedFilter(4.0, 0.005, channels=channels)
    wide = CriticallyDampedFilter(4.0, 0.005, channels=6)
    start = rng.normal(size=channels)
    small.reset(start, -start)
    wide.reset(np.resize(start, 6), -np.resize(start, 6))
    for _ in range(200):
        command = rng.normal(size=channels).tolist()
        y, dy = small.step_values(command)
        y_wide, dy_wide = wide.step_values((command * 2)[:6])
        assert y == y_wide[:channels] and dy == dy_wide[:channels]
    with pytest.raises(ValueError, match="zip"):
        small.step_values([0.0] * (channels + 1))
