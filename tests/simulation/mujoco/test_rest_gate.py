"""The rest gate: the regulator's integral alone does not keep the robot stepping."""

from __future__ import annotations

import numpy as np
import pytest

from cocarry.errors import InvalidParameter
from cocarry.simulation.mujoco.rest_gate import RestGate
from cocarry.walking.body_regulator import BodyFollowsHandsRegulator
from cocarry.walking.support_phase import SupportPhase
from cocarry.walking.walking_state import WalkingState


def _state(com_xy: tuple[float, float], walking: bool) -> WalkingState:
    zero = np.zeros(3)
    return WalkingState(
        time_s=1.0,
        com_position=np.array([*com_xy, 0.87]),
        com_velocity=zero,
        com_acceleration=zero,
        zmp=np.zeros(2),
        left_foot_pose=np.array([0.0, 0.085, 0.0, 0.0]),
        right_foot_pose=np.array([0.0, -0.085, 0.0, 0.0]),
        support_phase=SupportPhase.LEFT if walking else SupportPhase.DOUBLE,
        timing_phase="swing" if walking else "standing",
        body_yaw=0.0,
        reference_velocity_local=(0.0, 0.0, 0.0),
    )


def _regulator_with_integral() -> BodyFollowsHandsRegulator:
    regulator = BodyFollowsHandsRegulator()
    regulator.lateral_integral_m_s = 0.01  # left over by the walk before the stop
    return regulator


def test_at_rest_inside_the_dead_zones_the_reference_is_zero_and_the_integral_cleared() -> None:
    regulator = _regulator_with_integral()
    gate = RestGate(1e-3)
    offset = regulator.params.hands_offset_m
    still = (0.0, 0.0, 0.0)
    # the body 1 cm behind where the hands want it: inside every dead-zone
    reference = regulator.step((offset + 0.01, 0.0, 0.0), _state((0.0, 0.0), True), still)
    assert reference[1] == pytest.approx(0.01)  # the integral alone would walk
    assert gate.apply(regulator, reference, still) == (0.0, 0.0, 0.0)
    assert regulator.lateral_integral_m_s == 0.0
    assert gate.closed_ticks == 1


def test_a_planned_motion_or_an_error_beyond_a_dead_zone_passes_through() -> None:
    gate = RestGate(1e-3)
    offset = BodyFollowsHandsRegulator().params.hands_offset_m
    regulator = _regulator_with_integral()
    moving = (0.1, 0.0, 0.0)
    reference = regulator.step((offset, 0.0, 0.0), _state((0.0, 0.0), True), moving)
    assert gate.apply(regulator, reference, moving) == reference
    regulator = _regulator_with_integral()
    still = (0.0, 0.0, 0.0)
    reference = regulator.step((offset + 0.1, 0.0, 0.0), _state((0.0, 0.0), True), still)
    assert reference[0] > 0.0
    assert gate.apply(regulator, reference, still) == reference
    assert regulator.lateral_integral_m_s == 0.01
    # without a feed-forward (the 'admittance' source) the gate never closes
    assert not gate.at_rest(regulator, None)


def test_invalid_threshold_raises() -> None:
    with pytest.raises(InvalidParameter, match="standing_threshold"):
        RestGate(0.0)
