"""The CoM stabiliser's DCM feedback, measured relative to the support."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cocarry.simulation.mujoco.com_stabilizer import ComStabilizer
from cocarry.simulation.mujoco.mujoco_parameters import BalanceParameters

HEIGHT = 0.87
OMEGA = math.sqrt(9.81 / HEIGHT)


def _stabilizer(gain: float = 0.5, cutoff_hz: float | None = None) -> ComStabilizer:
    # unfiltered unless asked: the static checks below read one tick
    parameters = BalanceParameters(dcm_feedback_gain=gain, dcm_filter_cutoff_hz=cutoff_hz)
    return ComStabilizer(parameters, 90.0, HEIGHT, 0.005)


def _step(
    stabilizer: ComStabilizer,
    com_measured: np.ndarray,
    velocity_measured: np.ndarray,
    support_measured: tuple[float, float, float],
) -> np.ndarray:
    return stabilizer.step(
        np.array([1.0, 0.1, HEIGHT]),
        np.array([0.2, 0.0, 0.0]),
        com_measured,
        velocity_measured,
        np.zeros(3),
        np.zeros(3),
        (1.0, 0.0, 0.3),
        support_measured,
    )


def test_a_drift_of_the_whole_robot_from_the_plan_is_not_fed_back() -> None:
    # the real robot is the planned one moved on the floor (landed short, slipped, turned):
    # relative to its support foot nothing is wrong, so the CoM target is the planned CoM
    turn, shift = 0.05, np.array([-0.08, 0.03])
    c, s = math.cos(turn), math.sin(turn)
    rotation = np.array([[c, -s], [s, c]])
    pivot = np.array([1.0, 0.0])
    com = rotation @ (np.array([1.0, 0.1]) - pivot) + pivot + shift
    velocity = rotation @ np.array([0.2, 0.0])
    support = (*(pivot + shift), 0.3 + turn)
    stabilizer = _stabilizer()
    target = _step(stabilizer, np.array([*com, HEIGHT]), np.array([*velocity, 0.0]), support)
    np.testing.assert_allclose(target, [1.0, 0.1], atol=1e-12)


def test_rocking_on_the_support_moves_the_com_target_against_it() -> None:
    # the robot leans 3 cm to the left of its plan, relative to a foot where it was planned
    stabilizer = _stabilizer(gain=0.5)
    target = _step(
        stabilizer, np.array([1.0, 0.13, HEIGHT]), np.array([0.2, 0.0, 0.0]), (1.0, 0.0, 0.3)
    )
    assert target[0] == pytest.approx(1.0, abs=1e-12)
    assert target[1] == pytest.approx(0.1 - 0.5 * 0.03, abs=1e-12)
    # a lateral velocity counts through the DCM, xi = c + dc / omega
    target = _step(
        stabilizer, np.array([1.0, 0.1, HEIGHT]), np.array([0.2, 0.1, 0.0]), (1.0, 0.0, 0.3)
    )
    assert target[1] == pytest.approx(0.1 - 0.5 * 0.1 / OMEGA, abs=1e-12)
    assert stabilizer.telemetry()["balance/dcm_error_y_m"] == pytest.approx(0.1 / OMEGA)


def test_the_correction_is_bounded() -> None:
    stabilizer = _stabilizer(gain=5.0)
    target = _step(
        stabilizer, np.array([1.0, 0.5, HEIGHT]), np.array([0.2, 0.0, 0.0]), (1.0, 0.0, 0.3)
    )
    bound = BalanceParameters().max_com_offset_m
    assert np.linalg.norm(target - [1.0, 0.1]) == pytest.approx(bound)


def test_the_dcm_offset_is_low_passed() -> None:
    # a constant lean of 3 cm: the offset rises as a first-order low-pass towards -k e
    stabilizer = _stabilizer(gain=0.5, cutoff_hz=10.0)
    alpha = -math.expm1(-2.0 * math.pi * 10.0 * 0.005)
    lean = (np.array([1.0, 0.13, HEIGHT]), np.array([0.2, 0.0, 0.0]), (1.0, 0.0, 0.3))
    first = _step(stabilizer, *lean)
    assert first[1] - 0.1 == pytest.approx(-alpha * 0.5 * 0.03, abs=1e-12)
    for _ in range(200):
        settled = _step(stabilizer, *lean)
    assert settled[1] == pytest.approx(0.1 - 0.5 * 0.03, abs=1e-9)
    # off while standing: the offset decays to zero instead of jumping
    standing = stabilizer.step(
        np.array([1.0, 0.1, HEIGHT]),
        np.array([0.2, 0.0, 0.0]),
        *lean[:2],
        np.zeros(3),
        np.zeros(3),
        (1.0, 0.0, 0.3),
        lean[2],
        feedback=False,
    )
    assert standing[1] - 0.1 == pytest.approx(-(1.0 - alpha) * 0.5 * 0.03, abs=1e-9)
