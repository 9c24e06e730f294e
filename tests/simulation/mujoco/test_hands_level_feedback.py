"""The hands' level feedback: the tilt measured in the heading frame, integrated and bounded."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cocarry.errors import InvalidParameter
from cocarry.simulation.mujoco.hands_level_feedback import (
    HandsLevelFeedback,
    tilt_in_heading_frame,
)


def _rotation(yaw: float, pitch: float, roll: float) -> np.ndarray:
    cy, sy = math.cos(yaw), math.sin(yaw)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cr, sr = math.cos(roll), math.sin(roll)
    rz = np.array([[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]])
    ry = np.array([[cp, 0.0, sp], [0.0, 1.0, 0.0], [-sp, 0.0, cp]])
    rx = np.array([[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]])
    return rz @ ry @ rx


@pytest.mark.parametrize(("yaw", "pitch", "roll"), [(0.0, 0.1, -0.05), (2.5, -0.07, 0.12)])
def test_tilt_in_heading_frame_recovers_roll_and_pitch(yaw, pitch, roll) -> None:
    z_axis = _rotation(yaw, pitch, roll)[:, 2]
    assert tilt_in_heading_frame(z_axis, yaw) == pytest.approx((roll, pitch), abs=1e-12)


def test_feedback_integrates_against_the_tilt_and_is_bounded() -> None:
    level = HandsLevelFeedback(gain_per_s=3.0, max_rad=0.2, period_s=0.005)
    level.step(0.1, -0.05)
    assert level.roll_rad == pytest.approx(-3.0 * 0.005 * 0.1)
    assert level.pitch_rad == pytest.approx(3.0 * 0.005 * 0.05)
    for _ in range(10_000):
        level.step(0.3, -0.3)
    assert (level.roll_rad, level.pitch_rad) == (-0.2, 0.2)
    expected = _rotation(0.0, 0.2, -0.2)
    np.testing.assert_allclose(level.rotation(), expected, atol=1e-12)
    level.reset()
    assert (level.roll_rad, level.pitch_rad) == (0.0, 0.0)


@pytest.mark.parametrize(("key", "value"), [("gain_per_s", 0.0), ("max_rad", -0.1)])
def test_invalid_feedback_parameter_raises(key, value) -> None:
    kwargs = {"gain_per_s": 3.0, "max_rad": 0.2, "period_s": 0.005, key: value}
    with pytest.raises(InvalidParameter, match=key):
        HandsLevelFeedback(**kwargs)
