"""Footstep feedback: the generator re-anchors the feet on their measured landed poses."""

from __future__ import annotations

import numpy as np
import pytest

from cocarry.errors import InvalidParameter
from cocarry.walking import WalkingParameters, WalkingPatternGenerator
from cocarry.walking.support_phase import FootSide

PARAMS = WalkingParameters()
REFERENCE = (0.3, 0.0, 0.0)


def _pose(generator: WalkingPatternGenerator, side: FootSide) -> tuple[float, float, float]:
    foot = generator.feet[side]
    return (float(foot[0]), float(foot[1]), float(foot[3]))


def test_exact_measurements_change_nothing() -> None:
    # feet measured where the generator has them: the same walk as without feedback
    a, b = WalkingPatternGenerator(PARAMS), WalkingPatternGenerator(PARAMS)
    for _ in range(800):
        sa = a.step(REFERENCE)
        measured = {side: _pose(b, side) for side in (FootSide.LEFT, FootSide.RIGHT)}
        # while a foot swings its measured pose is not its target: report the target
        if b.timing_state.is_swing:
            swing = b.timing_state.support_side.other
            tx, ty, tyaw = b.swing_target
            measured[swing] = (float(tx), float(ty), float(tyaw))
        sb = b.step(REFERENCE, measured)
        np.testing.assert_allclose(sb.com_position, sa.com_position, atol=1e-9)
        np.testing.assert_allclose(sb.left_foot_pose, sa.left_foot_pose, atol=1e-9)
    assert a.touchdowns == b.touchdowns > 3
    np.testing.assert_allclose(b.last_landing_error, 0.0, atol=1e-9)


def test_each_landing_is_re_anchored_on_the_measured_pose() -> None:
    # every foot lands 2 cm short: the generator keeps the measured poses and walks on
    short = 0.02
    generator = WalkingPatternGenerator(PARAMS)
    landed: list[tuple[FootSide, float, float]] = []
    touchdowns = 0
    for _ in range(1200):
        measured = {side: _pose(generator, side) for side in (FootSide.LEFT, FootSide.RIGHT)}
        if generator.timing_state.is_swing:
            swing = generator.timing_state.support_side.other
            tx, ty, tyaw = generator.swing_target
            measured[swing] = (float(tx) - short, float(ty), float(tyaw))
        generator.step(REFERENCE, measured)
        if generator.touchdowns != touchdowns:
            touchdowns = generator.touchdowns
            side = generator.last_touchdown_side
            assert side is not None
            target_x = float(generator.swing_target[0])
            landed.append((side, float(generator.feet[side][0]), target_x))
            assert generator.last_landing_error[0] == pytest.approx(-short, abs=1e-9)
    assert len(landed) > 4
    for _, x, target_x in landed:
        assert x == pytest.approx(target_x - short, abs=1e-9)
    assert generator.failures == 0
    # the feet stay under the CoM: the plan absorbs the short landings
    state = generator.state()
    middle = 0.5 * (state.left_foot_pose[0] + state.right_foot_pose[0])
    assert abs(state.com_position[0] - middle) < PARAMS.step_forward_max_m


def test_non_finite_measured_foot_raises() -> None:
    generator = WalkingPatternGenerator(PARAMS)
    measured = {FootSide.LEFT: (0.0, 0.1, 0.0), FootSide.RIGHT: (float("nan"), -0.1, 0.0)}
    with pytest.raises(InvalidParameter):
        generator.step(REFERENCE, measured)


def _walk_to_first_touchdown(
    generator: WalkingPatternGenerator, offset: tuple[float, float, float]
) -> np.ndarray:
    """Walk until the first touchdown, the swing foot landing ``offset`` off its target."""
    for _ in range(2000):
        before = generator.state().com_position[:2].copy()
        measured = {side: _pose(generator, side) for side in (FootSide.LEFT, FootSide.RIGHT)}
        if generator.timing_state.is_swing:
            swing = generator.timing_state.support_side.other
            tx, ty, tyaw = generator.swing_target
            measured[swing] = (
                float(tx) + offset[0],
                float(ty) + offset[1],
                float(tyaw) + offset[2],
            )
        generator.step(REFERENCE, measured)
        if generator.touchdowns:
            return before
    raise AssertionError("no touchdown")


def test_com_kept_as_planned_by_default() -> None:
    # off (the default): the touchdown moves the feet, not the CoM
    generator = WalkingPatternGenerator(PARAMS)
    before = _walk_to_first_touchdown(generator, (0.03, -0.02, 0.0))
    moved = generator.state().com_position[:2] - before
    plain = WalkingPatternGenerator(PARAMS)
    plain_before = _walk_to_first_touchdown(plain, (0.0, 0.0, 0.0))
    plain_moved = plain.state().com_position[:2] - plain_before
    np.testing.assert_allclose(moved, plain_moved, atol=1e-4)


def test_com_moved_with_the_landed_foot_translation() -> None:
    # feedback_moves_com: the CoM moves by the landed foot's correction at the touchdown
    offset = (0.03, -0.02, 0.0)
    moving = WalkingPatternGenerator(PARAMS, feedback_moves_com=True)
    plain = WalkingPatternGenerator(PARAMS)
    before = _walk_to_first_touchdown(moving, offset)
    plain_before = _walk_to_first_touchdown(plain, offset)
    np.testing.assert_allclose(before, plain_before, atol=1e-12)
    # the same tick's integration (same jerk) plus the rigid shift
    shift = moving.state().com_position[:2] - plain.state().com_position[:2]
    np.testing.assert_allclose(shift, offset[:2], atol=2e-3)
    np.testing.assert_allclose(moving.last_landing_error, offset, atol=1e-9)


def test_com_turned_with_the_landed_foot_about_it() -> None:
    # a landing turned by 0.1 rad: the CoM turned about the landed foot
    yaw = 0.1
    moving = WalkingPatternGenerator(PARAMS, feedback_moves_com=True)
    plain = WalkingPatternGenerator(PARAMS)
    _walk_to_first_touchdown(moving, (0.0, 0.0, yaw))
    _walk_to_first_touchdown(plain, (0.0, 0.0, yaw))
    side = moving.last_touchdown_side
    assert side is not None
    foot = moving.feet[side][:2]
    com_plain = plain.state().com_position[:2]
    c, s = np.cos(yaw), np.sin(yaw)
    expected = foot + np.array([[c, -s], [s, c]]) @ (com_plain - foot)
    np.testing.assert_allclose(moving.state().com_position[:2], expected, atol=2e-3)
    # the body yaw is the integrated reference heading: kept (turning it made two_doors fall)
    assert moving.body_yaw == pytest.approx(plain.body_yaw, abs=1e-12)


def test_drifting_walk_with_com_moved_stays_feasible() -> None:
    # every landing 2 cm short and 1 cm outwards, then a stop: no failed solve, CoM over the feet
    generator = WalkingPatternGenerator(PARAMS, feedback_moves_com=True)
    for k in range(1800):
        reference = REFERENCE if k < 900 else (0.0, 0.0, 0.0)
        measured = {side: _pose(generator, side) for side in (FootSide.LEFT, FootSide.RIGHT)}
        if generator.timing_state.is_swing:
            swing = generator.timing_state.support_side.other
            tx, ty, tyaw = generator.swing_target
            measured[swing] = (float(tx) - 0.02, float(ty) + swing.lateral_sign * 0.01, float(tyaw))
        generator.step(reference, measured)
    assert generator.failures == 0
    assert generator.touchdowns > 4
    state = generator.state()
    assert state.timing_phase == "standing"
    # standing still, the CoM (= ZMP) inside the double support (feet side by side, no turn)
    middle = 0.5 * (state.left_foot_pose[:2] + state.right_foot_pose[:2])
    spacing = abs(state.left_foot_pose[1] - state.right_foot_pose[1])
    assert abs(state.com_position[0] - middle[0]) < PARAMS.foot_length_m / 2
    assert abs(state.com_position[1] - middle[1]) < spacing / 2
