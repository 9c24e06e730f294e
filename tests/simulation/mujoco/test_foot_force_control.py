"""Foot force difference control: the feet's heights follow the planned load split."""

from __future__ import annotations

import numpy as np
import pytest

from cocarry.errors import InvalidParameter
from cocarry.simulation.mujoco.foot_force_control import (
    FootForceDifferenceControl,
    planned_left_share,
)
from cocarry.simulation.mujoco.mujoco_parameters import FootForceControlParameters
from cocarry.walking.support_phase import SupportPhase

LEFT, RIGHT = np.array([0.0, 0.1]), np.array([0.0, -0.1])


def test_planned_share_follows_the_support_and_the_zmp() -> None:
    assert planned_left_share(SupportPhase.LEFT, np.zeros(2), LEFT, RIGHT) == 1.0
    assert planned_left_share(SupportPhase.RIGHT, np.zeros(2), LEFT, RIGHT) == 0.0
    double = SupportPhase.DOUBLE
    assert planned_left_share(double, np.array([0.0, 0.0]), LEFT, RIGHT) == pytest.approx(0.5)
    assert planned_left_share(double, np.array([0.05, 0.05]), LEFT, RIGHT) == pytest.approx(0.75)
    assert planned_left_share(double, np.array([0.0, 0.3]), LEFT, RIGHT) == 1.0


def test_an_early_touching_swing_foot_is_raised() -> None:
    # left stance, the right (swing) foot already carries 300 N: the right foot goes up
    control = FootForceDifferenceControl(FootForceControlParameters(), 0.005)
    dz_left, dz_right = control.step(1.0, 700.0, 300.0)
    assert dz_right > 0.0 > dz_left
    assert dz_left == pytest.approx(-dz_right)
    assert control.height_difference_m == pytest.approx(0.005 * 1e-4 * (400.0 - 1000.0))


def test_the_difference_leaks_back_to_zero_and_is_bounded() -> None:
    parameters = FootForceControlParameters(max_height_difference_m=0.01)
    control = FootForceDifferenceControl(parameters, 0.005)
    for _ in range(2000):
        control.step(0.5, 1000.0, 0.0)  # far too much on the left, for 10 s
    assert control.height_difference_m == pytest.approx(0.01)
    for _ in range(2000):
        control.step(0.5, 500.0, 500.0)  # balanced: the leak brings it back
    assert abs(control.height_difference_m) < 1e-6


def test_invalid_inputs_raise() -> None:
    control = FootForceDifferenceControl(FootForceControlParameters(), 0.005)
    with pytest.raises(InvalidParameter, match="left_share"):
        control.step(1.5, 500.0, 500.0)
    with pytest.raises(InvalidParameter, match="loads"):
        control.step(0.5, float("nan"), 500.0)
    with pytest.raises(InvalidParameter, match="period_s"):
        FootForceDifferenceControl(FootForceControlParameters(), 0.0)
