"""Overlap tests between oriented rectangles (the walls) and moving rectangles and circles.

Scenes have a handful of walls and the tests run every control tick on a few shapes, so the
code is scalar Python: an axis-aligned bounding-box broad phase, then the exact test (the
separating-axis theorem for rectangles, the closest point for circles) on the near walls.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]
#: A point or a size in the plane: a pair of floats or a numpy array.
Point = Sequence[float] | NDArray[np.float64]


def rectangle_corners(center: Point, half_extents: Point, angle: float) -> Array:
    """The 4 corners (4, 2) of a rectangle of ``half_extents`` (along, across) at ``angle``."""
    c, s = math.cos(angle), math.sin(angle)
    ax, ay = c * half_extents[0], s * half_extents[0]
    bx, by = -s * half_extents[1], c * half_extents[1]
    x, y = float(center[0]), float(center[1])
    return np.array(
        [
            [x + ax + bx, y + ay + by],
            [x - ax + bx, y - ay + by],
            [x - ax - bx, y - ay - by],
            [x + ax - bx, y + ay - by],
        ]
    )


class _Box:
    """One wall: centre, unit axes, half extents, corners, bounding box."""

    __slots__ = ("bounds", "corners", "cx", "cy", "hu", "hv", "ux", "uy")

    def __init__(self, center: Point, half: Point, angle: float) -> None:
        self.cx, self.cy = float(center[0]), float(center[1])
        self.hu, self.hv = float(half[0]), float(half[1])
        self.ux, self.uy = math.cos(angle), math.sin(angle)
        corners = rectangle_corners(center, half, angle)
        self.corners = [tuple(c) for c in corners.tolist()]
        lo, hi = corners.min(axis=0), corners.max(axis=0)
        self.bounds = (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))


def _project(points: Sequence[tuple[float, float]], ox: float, oy: float, ax: float, ay: float):
    values = [(px - ox) * ax + (py - oy) * ay for px, py in points]
    return min(values), max(values)


class BoxSet:
    """A fixed set of oriented rectangles (the walls), tested against moving shapes.

    Args:
        centers: (N, 2) centres [m].
        half_extents: (N, 2) half lengths along and across each box [m].
        angles: (N,) orientations [rad].
    """

    def __init__(self, centers: Array, half_extents: Array, angles: Array) -> None:
        centers = np.asarray(centers, dtype=float).reshape(-1, 2)
        half = np.asarray(half_extents, dtype=float).reshape(-1, 2)
        angles = np.asarray(angles, dtype=float).reshape(-1)
        self._boxes = [_Box(c, h, float(a)) for c, h, a in zip(centers, half, angles, strict=True)]

    def __len__(self) -> int:
        return len(self._boxes)

    def near(self, x0: float, y0: float, x1: float, y1: float) -> list[int]:
        """Indices of the boxes whose bounding box meets the box [x0, x1] x [y0, y1]."""
        return [
            i
            for i, box in enumerate(self._boxes)
            if box.bounds[0] <= x1
            and box.bounds[2] >= x0
            and box.bounds[1] <= y1
            and box.bounds[3] >= y0
        ]

    def clearance(self, x: float, y: float) -> float:
        """Distance [m] from the point to the nearest box's bounding box (inf if no box).

        A lower bound of the distance to every box: a shape within that distance of the
        point cannot touch any box.
        """
        nearest = math.inf
        for box in self._boxes:
            x0, y0, x1, y1 = box.bounds
            dx = x0 - x if x < x0 else x - x1 if x > x1 else 0.0
            dy = y0 - y if y < y0 else y - y1 if y > y1 else 0.0
            nearest = min(nearest, math.hypot(dx, dy))
        return nearest

    def overlaps_rectangle(self, center: Point, half_extents: Point, angle: float) -> list[bool]:
        """Which boxes overlap the rectangle (separating-axis test on the 4 candidate axes)."""
        hits = [False] * len(self._boxes)
        cx, cy = float(center[0]), float(center[1])
        hu, hv = float(half_extents[0]), float(half_extents[1])
        c, s = math.cos(angle), math.sin(angle)
        ex, ey = abs(c) * hu + abs(s) * hv, abs(s) * hu + abs(c) * hv
        near = self.near(cx - ex, cy - ey, cx + ex, cy + ey)
        if not near:
            return hits
        corners = [tuple(p) for p in rectangle_corners((cx, cy), (hu, hv), angle).tolist()]
        for i in near:
            box = self._boxes[i]
            separated = False
            # The wall's axes, then the moving rectangle's.
            for ax, ay, half, ox, oy, points in (
                (box.ux, box.uy, box.hu, box.cx, box.cy, corners),
                (-box.uy, box.ux, box.hv, box.cx, box.cy, corners),
                (c, s, hu, cx, cy, box.corners),
                (-s, c, hv, cx, cy, box.corners),
            ):
                lo, hi = _project(points, ox, oy, ax, ay)
                if lo > half or hi < -half:
                    separated = True
                    break
            hits[i] = not separated
        return hits

    def overlaps_circle(self, center: Point, radius: float) -> list[bool]:
        """Which boxes a disc of ``radius`` at ``center`` overlaps."""
        hits = [False] * len(self._boxes)
        cx, cy = float(center[0]), float(center[1])
        for i in self.near(cx - radius, cy - radius, cx + radius, cy + radius):
            box = self._boxes[i]
            dx, dy = cx - box.cx, cy - box.cy
            # The closest point of the box, in its own frame, clamped to its extents.
            lu = max(-box.hu, min(box.hu, dx * box.ux + dy * box.uy))
            lv = max(-box.hv, min(box.hv, -dx * box.uy + dy * box.ux))
            gx = dx - (lu * box.ux - lv * box.uy)
            gy = dy - (lu * box.uy + lv * box.ux)
            hits[i] = gx * gx + gy * gy < radius * radius
        return hits
