"""The carrying dyad's footprint in the plane: the table, the robot's body, the partner's body.

The footprint is rigid in the frame of X (the middle of the robot's hands, heading along the
table's axis towards the partner): the table spans ``[0, L]`` along that axis, the robot's body
is a disc ``robot_offset`` behind X, the partner's a disc ``partner_offset`` beyond the far
edge. Everything is grown by a clearance margin, so that a pose the planner accepts leaves
room for the walking body's sway and the tracking error of the leader.

The exact test (shapely: the outline polygon against the walls) costs tens of microseconds
in Python, and a planner makes tens of thousands. A distance field of the walls, sampled once
on a grid, answers most queries first: the footprint is covered by discs (the two bodies and
discs over the table), and if every covering disc is clear of the walls the pose is free; if
the robot's or the partner's disc (exact parts of the footprint) or a disc inscribed in the
table overlaps a wall, it collides. Only the poses in between go to the exact test, so the
answer is always the exact one.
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
        resolution: Cell size of the walls' distance field [m].
    """

    def __init__(
        self, params: FootprintParameters, obstacles: list[Polygon], resolution: float = 0.02
    ) -> None:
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
        self.exact_tests = 0
        # Covering discs (local centre on the axis, radius): their union contains the outline.
        n = max(1, math.ceil((length + 2 * m) / (0.5 * p.table_width_m + m)))
        half_step = 0.5 * (length + 2 * m) / n
        table_r = math.hypot(half_step, half_width + m)
        cover = [(-p.robot_offset_m, p.robot_radius_m + m)]
        cover += [(-m + (2 * i + 1) * half_step, table_r) for i in range(n)]
        cover.append((length + p.partner_offset_m, p.partner_radius_m + m))
        # Discs inside the outline: any of them touching a wall is a collision.
        inner = [(-p.robot_offset_m, p.robot_radius_m + m)]
        r_in = min(half_width + m, 0.5 * length + m)
        ends = (-m + r_in, length + m - r_in)
        inner += [(u, r_in) for u in np.linspace(*ends, 4).tolist()]
        inner.append((length + p.partner_offset_m, p.partner_radius_m + m))
        self._cover, self._inner = cover, inner
        self._grid = _DistanceGrid(self._obstacles, max(r for _, r in cover) + 0.1, resolution)

    def outline(self, x: float, y: float, yaw: float) -> Polygon:
        """The footprint with X at (x, y) heading ``yaw`` [rad], world frame."""
        c, s = math.cos(yaw), math.sin(yaw)
        local = self.outline_local
        world = np.column_stack(
            (x + c * local[:, 0] - s * local[:, 1], y + s * local[:, 0] + c * local[:, 1])
        )
        return Polygon(world)

    def collides(self, x: float, y: float, yaw: float) -> bool:
        """Whether the footprint at this pose overlaps an obstacle (exact)."""
        c, s = math.cos(yaw), math.sin(yaw)
        distance = self._grid.lower_bound
        clear = True
        for u, r in self._cover:
            if distance(x + c * u, y + s * u) <= r:
                clear = False
                break
        if clear:
            return False
        upper = self._grid.upper_bound
        for u, r in self._inner:
            if upper(x + c * u, y + s * u) < r:
                return True
        return self.collides_exact(x, y, yaw)

    def collides_exact(self, x: float, y: float, yaw: float) -> bool:
        """The exact test alone: the outline polygon against the walls (shapely)."""
        self.exact_tests += 1
        return bool(self._prepared.intersects(self.outline(x, y, yaw)))

    def clearance(self, x: float, y: float, yaw: float) -> float:
        """Distance [m] from the (margin-grown) footprint to the nearest obstacle; 0 if touching."""
        if self._obstacles.is_empty:
            return math.inf
        return float(self._obstacles.distance(self.outline(x, y, yaw)))


class _DistanceGrid:
    """Distances from grid nodes to the obstacles, with bounds valid anywhere in the plane.

    Between nodes the distance changes by at most the distance travelled (it is 1-Lipschitz),
    so the nearest node's value, less or plus half a cell's diagonal, bounds it. Outside the
    grid (which covers the obstacles grown by ``pad``) every point is at least ``pad`` away.
    """

    def __init__(self, obstacles: shapely.Geometry, pad: float, resolution: float) -> None:
        self.empty = obstacles.is_empty
        self.pad = pad
        if self.empty:
            return
        x0, y0, x1, y1 = obstacles.bounds
        self.x0, self.y0 = x0 - pad, y0 - pad
        self.res = resolution
        nx = math.ceil((x1 - x0 + 2 * pad) / resolution) + 1
        ny = math.ceil((y1 - y0 + 2 * pad) / resolution) + 1
        self.nx, self.ny = nx, ny
        gx, gy = np.meshgrid(
            self.x0 + resolution * np.arange(nx),
            self.y0 + resolution * np.arange(ny),
            indexing="ij",
        )
        shapely.prepare(obstacles)
        self.values = shapely.distance(obstacles, shapely.points(gx.ravel(), gy.ravel())).reshape(
            nx, ny
        )
        self.slack = 0.5 * math.sqrt(2.0) * resolution
        self._rows = self.values.tolist()

    def _nearest(self, x: float, y: float) -> float | None:
        i = round((x - self.x0) / self.res)
        j = round((y - self.y0) / self.res)
        if 0 <= i < self.nx and 0 <= j < self.ny:
            return float(self._rows[i][j])
        return None

    def lower_bound(self, x: float, y: float) -> float:
        if self.empty:
            return math.inf
        d = self._nearest(x, y)
        return self.pad if d is None else d - self.slack

    def upper_bound(self, x: float, y: float) -> float:
        if self.empty:
            return math.inf
        d = self._nearest(x, y)
        return math.inf if d is None else d + self.slack
