"""The walls, doors and goal of a scenario, with the collision queries of the simulator."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from cocarry.simulation.world.collision import BoxSet
from cocarry.simulation.world.door import Door
from cocarry.simulation.world.goal_region import GoalRegion
from cocarry.simulation.world.wall import Wall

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
        self._goal_min = np.array(goal.min_corner)
        self._goal_max = np.array(goal.max_corner)

    def rectangle_hits(self, center: Array, half_extents: Array, angle: float) -> bool:
        return bool(self.boxes.overlaps_rectangle(center, half_extents, angle).any())

    def circle_hits(self, center: Array, radius: float) -> bool:
        return bool(self.boxes.overlaps_circle(center, radius).any())

    def rectangle_in_goal(self, center: Array, half_extents: Array, angle: float) -> bool:
        # The rectangle's axis-aligned extent, from its half extents projected on x and y.
        c, s = abs(math.cos(angle)), abs(math.sin(angle))
        hx = c * half_extents[0] + s * half_extents[1]
        hy = s * half_extents[0] + c * half_extents[1]
        lo, hi = self._goal_min, self._goal_max
        return bool(
            center[0] - hx >= lo[0]
            and center[0] + hx <= hi[0]
            and center[1] - hy >= lo[1]
            and center[1] + hy <= hi[1]
        )
