"""The walls, doors and goal of a scenario, with the collision queries of the simulator."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from cocarry.world.collision import BoxSet, Point
from cocarry.world.door import Door
from cocarry.world.goal_region import GoalRegion
from cocarry.world.wall import Wall

Array = NDArray[np.float64]


class WorldMap:
    """Static geometry: walls (collidable), doors (labels), goal region."""

    def __init__(self, walls: Sequence[Wall], doors: Sequence[Door], goal: GoalRegion) -> None:
        self.walls = tuple(walls)
        self.doors = tuple(doors)
        self.goal = goal
        self.boxes = BoxSet(
            np.array([w.center for w in walls]).reshape(-1, 2),
            np.array([(0.5 * w.length, 0.5 * w.thickness) for w in walls]).reshape(-1, 2),
            np.array([w.angle for w in walls]),
        )
        self._goal_bounds = (tuple(goal.min_corner), tuple(goal.max_corner))

    def rectangle_hits(self, center: Point, half_extents: Point, angle: float) -> bool:
        return any(self.boxes.overlaps_rectangle(center, half_extents, angle))

    def circle_hits(self, center: Point, radius: float) -> bool:
        return any(self.boxes.overlaps_circle(center, radius))

    def rectangle_in_goal(self, center: Point, half_extents: Point, angle: float) -> bool:
        lo, hi = self._goal_bounds
        cx, cy = center[0], center[1]
        # A rectangle inside the box has its centre inside it: the usual tick (the table far
        # from the goal, or NaN) ends here, with the same answer as the full test.
        if not (lo[0] <= cx <= hi[0] and lo[1] <= cy <= hi[1]):
            return False
        # The rectangle's axis-aligned extent, from its half extents projected on x and y.
        c, s = abs(math.cos(angle)), abs(math.sin(angle))
        hx = c * half_extents[0] + s * half_extents[1]
        hy = s * half_extents[0] + c * half_extents[1]
        return bool(
            center[0] - hx >= lo[0]
            and center[0] + hx <= hi[0]
            and center[1] - hy >= lo[1]
            and center[1] + hy <= hi[1]
        )
