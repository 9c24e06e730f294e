"""The clearance guard only skips wall tests that could not hit, and does skip far ones."""

import math

import numpy as np
import pytest

from cocarry.errors import InvalidParameter
from cocarry.world import BoxSet
from cocarry.world.clearance_guard import ClearanceGuard

WALLS = BoxSet(
    np.array([[0.0, 0.0], [2.0, 1.0], [-1.5, 2.0]]),
    np.array([[1.0, 0.05], [0.05, 1.5], [0.6, 0.1]]),
    np.array([0.3, 0.0, -0.8]),
)


def test_clearance_is_the_distance_to_the_nearest_bounding_box():
    # the vertical wall's box spans x 1.95..2.05, y -0.5..2.5; far to its right:
    assert WALLS.clearance(5.0, 1.0) == pytest.approx(2.95)
    assert WALLS.clearance(2.0, 1.0) == 0.0  # inside a box
    assert BoxSet(np.zeros((0, 2)), np.zeros((0, 2)), np.zeros(0)).clearance(0, 0) == math.inf


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_a_random_walk_is_never_reported_clear_while_touching_a_wall(seed):
    rng = np.random.default_rng(seed)
    half = np.array([0.6, 0.3])
    rectangle = ClearanceGuard(WALLS, math.hypot(*half))
    circle = ClearanceGuard(WALLS, 0.25)
    x, y, yaw = -3.0, -2.0, 0.0
    skipped = touching = 0
    for _ in range(20000):
        # steps of up to 2 cm: a fast walk at 200 Hz is 0.5 cm
        x = min(max(x + rng.uniform(-0.02, 0.021), -4.0), 5.0)
        y = min(max(y + rng.uniform(-0.02, 0.021), -3.0), 4.0)
        yaw += rng.uniform(-0.05, 0.05)
        hits = any(WALLS.overlaps_rectangle((x, y), half, yaw))
        touching += hits
        if rectangle.clear(x, y):
            skipped += 1
            assert not hits
        if circle.clear(x, y):
            assert not any(WALLS.overlaps_circle((x, y), 0.25))
    assert touching > 100  # the walk does meet the walls
    assert skipped > 5000  # and the guard skips the tests far from them


def test_negative_radius_is_refused():
    with pytest.raises(InvalidParameter, match="radius"):
        ClearanceGuard(WALLS, -0.1)
