"""Can the table get from its start into the goal at all? A flood fill on the free floor."""

from __future__ import annotations

import heapq
import math

import numpy as np

from cocarry.world.world_map import WorldMap

#: Grid step of the fill [m].
GRID_M = 0.1
#: Floor around the walls, the start and the goal that the fill may use [m].
MARGIN_M = 1.5


def goal_reachable(
    world: WorldMap,
    start: tuple[float, float],
    goal_min: tuple[float, float],
    goal_max: tuple[float, float],
    radius_m: float,
) -> bool:
    """Whether a disc of ``radius_m`` (the table's half width: it can turn to pass a door
    edgewise) can move from ``start`` to a point of the goal region without touching a wall.

    A necessary condition only (the table is longer than wide), but it catches goals walled
    off, outside the rooms, or past a door too narrow. The floor considered is the bounding
    box of walls, start and goal, grown by ``MARGIN_M``.
    """
    xs = [start[0], goal_min[0], goal_max[0]]
    ys = [start[1], goal_min[1], goal_max[1]]
    for wall in world.walls:
        xs += [wall.start[0], wall.end[0]]
        ys += [wall.start[1], wall.end[1]]
    x0, x1 = min(xs) - MARGIN_M, max(xs) + MARGIN_M
    y0, y1 = min(ys) - MARGIN_M, max(ys) + MARGIN_M
    nx = math.ceil((x1 - x0) / GRID_M) + 1
    ny = math.ceil((y1 - y0) / GRID_M) + 1
    if nx * ny > 400_000:
        return True  # too large a floor to check cheaply: left to the run

    def free(i: int, j: int) -> bool:
        return not world.circle_hits((x0 + i * GRID_M, y0 + j * GRID_M), radius_m)

    si = round((start[0] - x0) / GRID_M)
    sj = round((start[1] - y0) / GRID_M)
    if not free(si, sj):
        return False
    # Best first toward the goal's centre: a reachable goal is found after few cells.
    gx, gy = 0.5 * (goal_min[0] + goal_max[0]), 0.5 * (goal_min[1] + goal_max[1])
    seen = np.zeros((nx, ny), dtype=bool)
    seen[si, sj] = True
    frontier = [(0.0, si, sj)]
    while frontier:
        _, i, j = heapq.heappop(frontier)
        x, y = x0 + i * GRID_M, y0 + j * GRID_M
        if goal_min[0] <= x <= goal_max[0] and goal_min[1] <= y <= goal_max[1]:
            return True
        for a, b in ((i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)):
            if 0 <= a < nx and 0 <= b < ny and not seen[a, b]:
                seen[a, b] = True
                if free(a, b):
                    distance = math.hypot(x0 + a * GRID_M - gx, y0 + b * GRID_M - gy)
                    heapq.heappush(frontier, (distance, a, b))
    return False
