"""The re-anchoring of the IK's frame, blended out of the hands' target."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cocarry.errors import InvalidParameter
from cocarry.simulation.mujoco.reanchor_blend import ReanchorBlend


def _planar(transform: np.ndarray, point: tuple[float, float]) -> np.ndarray:
    return (transform @ np.array([point[0], point[1], 0.0, 1.0]))[:2]


def _move(point: np.ndarray, translation: np.ndarray, yaw: float, pivot: np.ndarray):
    c, s = math.cos(yaw), math.sin(yaw)
    r = point - pivot
    return pivot + np.array([c * r[0] - s * r[1], s * r[0] + c * r[1]]) + translation


def test_the_offset_starts_as_the_move_and_decays_to_identity() -> None:
    blend = ReanchorBlend(0.2, 0.005)
    assert not blend.active
    np.testing.assert_allclose(blend.step(), np.eye(4))
    translation, yaw, pivot = np.array([0.02, -0.01]), 0.05, np.array([3.0, 1.0])
    blend.add_move(translation, yaw, pivot)
    hands = np.array([3.4, 1.2])
    # first tick: the hands' target moves exactly as the IK's frame did (no jump)
    np.testing.assert_allclose(
        _planar(blend.step(), tuple(hands)), _move(hands, translation, yaw, pivot), atol=1e-12
    )
    for _ in range(400):  # 2 s, ten time constants
        offset = blend.step()
    np.testing.assert_allclose(_planar(offset, tuple(hands)), hands, atol=1e-5)


def test_successive_moves_compose() -> None:
    blend = ReanchorBlend(100.0, 0.005)  # hardly decays over two ticks
    first = (np.array([0.01, 0.0]), 0.03, np.array([1.0, 0.0]))
    second = (np.array([0.0, 0.02]), -0.02, np.array([1.3, 0.2]))
    blend.add_move(*first)
    blend.add_move(*second)
    point = np.array([1.5, -0.1])
    expected = _move(_move(point, *first), *second)
    np.testing.assert_allclose(_planar(blend.step(), tuple(point)), expected, atol=1e-12)


def test_invalid_time_constant_raises() -> None:
    with pytest.raises(InvalidParameter, match="time_constant_s"):
        ReanchorBlend(0.0, 0.005)
