"""Skipping the exact wall test of a moving shape while it is provably far from every wall."""

from __future__ import annotations

import math

from cocarry.errors import InvalidParameter
from cocarry.world.collision import BoxSet


class ClearanceGuard:
    """Says when a moving shape certainly touches no wall, without testing each wall.

    The shape lies within ``radius`` of a reference point (its bounding circle). When the
    exact test is needed, the guard also measures the clearance D of the point to the walls'
    bounding boxes; until the point has moved by more than ``D - radius`` from there, no wall
    can be within ``radius`` of it, so :meth:`clear` is True and the exact test is skipped.
    The guard is conservative: it never reports clear for a shape that may touch a wall.

    Args:
        boxes: The walls.
        radius: Radius of the shape's bounding circle about its reference point [m].
    """

    def __init__(self, boxes: BoxSet, radius: float) -> None:
        if not radius >= 0.0:
            raise InvalidParameter("radius", radius, "a bounding radius >= 0 in [m]")
        self._boxes = boxes
        self._radius = float(radius)
        self._x = math.nan
        self._y = math.nan
        self._margin = -1.0  # distance the point may move and stay clear; < 0: none

    def clear(self, x: float, y: float) -> bool:
        """True if the shape at (x, y) certainly touches no wall; False: test it exactly."""
        dx, dy = x - self._x, y - self._y
        margin = self._margin
        if margin > 0.0 and dx * dx + dy * dy < margin * margin:
            return True
        # The comparison above is False for NaN (first call): measure again.
        margin = self._boxes.clearance(x, y) - self._radius
        self._x, self._y = x, y
        self._margin = margin
        return margin > 0.0
