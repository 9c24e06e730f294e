"""The linear inverted pendulum: exact jerk integration, closed form, prediction matrices."""

from __future__ import annotations

import numpy as np
import pytest

from cocarry.errors import InvalidParameter
from cocarry.walking import LinearInvertedPendulum


def test_jerk_integration_matches_the_cubic_closed_form() -> None:
    lipm = LinearInvertedPendulum(0.8)
    state = np.array([0.1, -0.3, 0.5])
    jerk, dt, n = 2.0, 0.005, 40
    for _ in range(n):
        state = lipm.integrate(state, jerk, dt)
    t = n * dt
    x0, v0, a0 = 0.1, -0.3, 0.5
    expected = [
        x0 + v0 * t + a0 * t**2 / 2 + jerk * t**3 / 6,
        v0 + a0 * t + jerk * t**2 / 2,
        a0 + jerk * t,
    ]
    np.testing.assert_allclose(state, expected, atol=1e-12)


def test_integration_agrees_with_the_closed_form_lipm_solution() -> None:
    # Hold the ZMP still: c_ddd = omega^2 c_d. Integrated at 1 kHz from a state on the
    # fixed-ZMP manifold, the jerk model follows c(t) = z + (c0 - z) cosh + v0/w sinh.
    lipm = LinearInvertedPendulum(0.8)
    w2 = lipm.omega_rad_s**2
    zmp, c0, v0 = 0.02, 0.05, -0.1
    state = np.array([c0, v0, w2 * (c0 - zmp)])
    dt, T = 1e-4, 0.6
    for _ in range(round(T / dt)):
        state = lipm.integrate(state, w2 * state[1], dt)
    position, velocity = lipm.closed_form_fixed_zmp(c0, v0, zmp, T)
    assert state[0] == pytest.approx(position, abs=2e-5)  # first order in dt
    assert state[1] == pytest.approx(velocity, abs=1e-4)
    assert lipm.zmp(state) == pytest.approx(zmp, abs=1e-4)


def test_prediction_matrices_by_hand_for_two_samples() -> None:
    h, g, T = 0.8, 9.81, 0.1
    P = LinearInvertedPendulum(h, g).prediction_matrices(T, 2)
    Pvs, Pvu = P["velocity"]
    Pzs, Pzu = P["zmp"]
    np.testing.assert_allclose(Pvs, [[0, 1, T], [0, 1, 2 * T]])
    np.testing.assert_allclose(Pvu, [[T**2 / 2, 0], [3 * T**2 / 2, T**2 / 2]])
    np.testing.assert_allclose(
        Pzs, [[1, T, T**2 / 2 - h / g], [1, 2 * T, 2 * T**2 - h / g]], atol=1e-15
    )
    np.testing.assert_allclose(
        Pzu,
        [[T**3 / 6 - T * h / g, 0], [7 * T**3 / 6 - T * h / g, T**3 / 6 - T * h / g]],
        atol=1e-15,
    )
    assert not Pzu.flags.writeable


def test_invalid_height_raises() -> None:
    with pytest.raises(InvalidParameter):
        LinearInvertedPendulum(0.0)
