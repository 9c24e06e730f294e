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
