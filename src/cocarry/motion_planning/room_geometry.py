"""The room as the motion planner sees it: wall polygons, the goal box and the planning bounds.

Built from plain numbers (wall segments with a thickness, the goal's corners), so that the
planner does not depend on how a simulator stores its world.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from shapely.geometry import LineString, Polygon

from cocarry.errors import InvalidParameter

#: A wall: ((x0, y0), (x1, y1), thickness), world frame [m].
WallSegment = tuple[tuple[float, float], tuple[float, float], float]


@dataclass(frozen=True)
class RoomGeometry:
    """Walls, goal and bounds of one planning problem.

    Attributes:
        walls: Wall polygons (each segment grown by half its thickness, flat ends).
        goal_min: Lower-left corner of the goal box (x, y) [m].
        goal_max: Upper-right corner of the goal box [m].
        bounds_min: Lower-left corner of the region the planner samples [m].
        bounds_max: Upper-right corner of that region [m].
    """

    walls: tuple[Polygon, ...]
    goal_min: tuple[float, float]
    goal_max: tuple[float, float]
    bounds_min: tuple[float, float]
    bounds_max: tuple[float, float]

    @classmethod
    def from_segments(
        cls,
        walls: Sequence[WallSegment],
        goal_min: tuple[float, float],
        goal_max: tuple[float, float],
        start: tuple[float, float],
        pad_m: float = 0.3,
    ) -> RoomGeometry:
        """Walls from segments; bounds of X: walls, goal and start, grown by ``pad_m``.

        X (the robot's hands) stays within the walls' extent except through a door into an
        open goal area, which the goal box covers: a wider region would only spend samples.
        """
        if not (goal_min[0] < goal_max[0] and goal_min[1] < goal_max[1]):
            raise InvalidParameter("goal", [goal_min, goal_max], "min_corner < max_corner")
        polygons = []
        xs = [goal_min[0], goal_max[0], start[0]]
        ys = [goal_min[1], goal_max[1], start[1]]
        for a, b, thickness in walls:
            polygons.append(LineString([a, b]).buffer(0.5 * thickness, cap_style="flat"))
            xs += [a[0], b[0]]
            ys += [a[1], b[1]]
        pad = pad_m
        # Bounded: past the walls' extent the planner cannot gain anything but wasted samples.
        lo = (min(xs) - pad, min(ys) - pad)
        hi = (max(xs) + pad, max(ys) + pad)
        if not all(math.isfinite(v) for v in (*lo, *hi)):
            raise InvalidParameter("walls", walls, "finite coordinates")
        return cls(tuple(polygons), goal_min, goal_max, lo, hi)
