"""The carrying dyad's footprint in the plane: the table, the robot's body, the partner's body.

The footprint is rigid in the frame of X (the middle of the robot's hands, heading along the
table's axis towards the partner): the table spans ``[0, L]`` along that axis, the robot's body
is a disc ``robot_offset`` behind X, the partner's a disc ``partner_offset`` beyond the far
edge. Everything is grown by a clearance margin, so that a pose the planner accepts leaves
room for the walking body's sway and the tracking error of the leader.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely
from numpy.typing import NDArray
from shapely.geometry import Point, Polygon, box
from shapely.prepared import prep

from cocarry.errors import InvalidParameter
from cocarry.parameters import Parameters, param

Array = NDArray[np.float64]


@dataclass(frozen=True)
class FootprintParameters(Parameters):
    """Shape of the dyad as the motion planner sees it (a scenario fills it from its parts)."""

    table_length_m: float = param(1.2, "m", "from X to the partner's grasp", gt=0.0, le=10.0)
    table_width_m: float = param(0.6, "m", "table width", gt=0.0, le=5.0)
    robot_offset_m: float = param(0.35, "m", "X to the robot's body centre, backwards", ge=0.0)
    robot_radius_m: float = param(0.3, "m", "the robot's body footprint radius", gt=0.0, le=2.0)
    partner_offset_m: float = param(
        0.35, "m", "far edge to the partner's body centre, forwards", ge=0.0, le=3.0
    )
    partner_radius_m: float = param(0.25, "m", "the partner's footprint radius", gt=0.0, le=2.0)
    margin_m: float = param(0.06, "m", "clearance added all round", ge=0.0, le=1.0)


class DyadFootprint:
    """The dyad's outline at any pose of X, and its test against a set of obstacles.

    Args:
        params: The shapes.
        obstacles: Polygons of the obstacles (walls), world frame [m].
    """

    def __init__(self, params: FootprintParameters, obstacles: list[Polygon]) -> None:
        p = params
        m = p.margin_m
        length, half_width = p.table_length_m, 0.5 * p.table_width_m
        parts = [
            box(-m, -half_width - m, length + m, half_width + m),
            Point(-p.robot_offset_m, 0.0).buffer(p.robot_radius_m + m, quad_segs=8),
            Point(length + p.partner_offset_m, 0.0).buffer(p.partner_radius_m + m, quad_segs=8),
        ]
        outline = shapely.union_all(parts)
        if not isinstance(outline, Polygon):
            raise InvalidParameter(
                "footprint", str(p), "shapes that touch (the bodies overlap the table's ends)"
            )
        self.params = params
        #: Vertices of the outline in the frame of X, (N, 2) [m].
        self.outline_local: Array = np.asarray(outline.exterior.coords, dtype=float)
        self.outline_local.flags.writeable = False
        self.reach_m = float(np.max(np.hypot(*self.outline_local.T)))
        self._obstacles = shapely.union_all(obstacles) if obstacles else Polygon()
        self._prepared = prep(self._obstacles)

    def outline(self, x: float, y: float, yaw: float) -> Polygon:
        """The footprint with X at (x, y) heading ``yaw`` [rad], world frame."""
        c, s = math.cos(yaw), math.sin(yaw)
        local = self.outline_local
        world = np.column_stack(
            (x + c * local[:, 0] - s * local[:, 1], y + s * local[:, 0] + c * local[:, 1])
        )
        return Polygon(world)

    def collides(self, x: float, y: float, yaw: float) -> bool:
        """Whether the footprint at this pose overlaps an obstacle."""
        return bool(self._prepared.intersects(self.outline(x, y, yaw)))

    def clearance(self, x: float, y: float, yaw: float) -> float:
        """Distance [m] from the (margin-grown) footprint to the nearest obstacle; 0 if touching."""
        if self._obstacles.is_empty:
            return math.inf
        return float(self._obstacles.distance(self.outline(x, y, yaw)))
