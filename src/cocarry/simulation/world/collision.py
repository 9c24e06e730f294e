"""Overlap tests between oriented rectangles and circles, vectorised over many walls."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]


def rectangle_corners(center: Array, half_extents: Array, angle: float) -> Array:
    """The 4 corners (4, 2) of a rectangle of ``half_extents`` (along, across) at ``angle``."""
    c, s = np.cos(angle), np.sin(angle)
    ax = np.array([c, s]) * half_extents[0]
    ay = np.array([-s, c]) * half_extents[1]
    return np.array([center + ax + ay, center - ax + ay, center - ax - ay, center + ax - ay])


class BoxSet:
    """A fixed set of oriented rectangles (the walls), tested against moving shapes.

    A bounding-circle broad phase selects the few boxes near a query; only those get the
    exact test, so a query far from every wall costs one vectorised distance check.

    Args:
        centers: (N, 2) centres [m].
        half_extents: (N, 2) half lengths along and across each box [m].
        angles: (N,) orientations [rad].
    """

    def __init__(self, centers: Array, half_extents: Array, angles: Array) -> None:
        self.centers = np.asarray(centers, dtype=float).reshape(-1, 2)
        self.half = np.asarray(half_extents, dtype=float).reshape(-1, 2)
        angles = np.asarray(angles, dtype=float).reshape(-1)
        self.axes_u = np.stack([np.cos(angles), np.sin(angles)], axis=1)  # (N, 2)
        self.axes_v = np.stack([-np.sin(angles), np.cos(angles)], axis=1)
        au = self.axes_u * self.half[:, :1]
        av = self.axes_v * self.half[:, 1:]
        c = self.centers
        self.corners = np.stack([c + au + av, c - au + av, c - au - av, c + au - av], axis=1)
        flat = self.corners.reshape(-1, 4, 2)
        # Axis-aligned bounding boxes, for the broad phase (plain tuples: few walls, hot loop).
        self._bounds = [
            (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))
            for lo, hi in zip(flat.min(axis=1), flat.max(axis=1), strict=True)
        ]

    def __len__(self) -> int:
        return len(self.centers)

    def near(self, x0: float, y0: float, x1: float, y1: float) -> list[int]:
        """Indices of the boxes whose bounding box meets the box [x0, x1] x [y0, y1]."""
        return [
            i
            for i, (lx, ly, ux, uy) in enumerate(self._bounds)
            if lx <= x1 and ux >= x0 and ly <= y1 and uy >= y0
        ]

    def overlaps_rectangle(
        self, center: Array, half_extents: Array, angle: float
    ) -> NDArray[np.bool_]:
        """Which boxes overlap the rectangle (separating-axis test on the 4 candidate axes)."""
        hits = np.zeros(len(self), dtype=bool)
        ca, sa = abs(math.cos(angle)), abs(math.sin(angle))
        hx = ca * half_extents[0] + sa * half_extents[1]
        hy = sa * half_extents[0] + ca * half_extents[1]
        cx, cy = float(center[0]), float(center[1])
        near = self.near(cx - hx, cy - hy, cx + hx, cy + hy)
        if not near:
            return hits
        corners = rectangle_corners(center, half_extents, angle)  # (4, 2)
        half, axes_u, axes_v = self.half[near], self.axes_u[near], self.axes_v[near]
        # Axes of the walls: project the moving rectangle's corners.
        d = corners[None, :, :] - self.centers[near][:, None, :]  # (n, 4, 2)
        pu = np.einsum("nkj,nj->nk", d, axes_u)
        pv = np.einsum("nkj,nj->nk", d, axes_v)
        sep = (pu.min(axis=1) > half[:, 0]) | (pu.max(axis=1) < -half[:, 0])
        sep |= (pv.min(axis=1) > half[:, 1]) | (pv.max(axis=1) < -half[:, 1])
        # Axes of the moving rectangle: project the walls' corners.
        c, s = math.cos(angle), math.sin(angle)
        e = self.corners[near] - center  # (n, 4, 2)
        qu = e @ np.array([c, s])
        qv = e @ np.array([-s, c])
        sep |= (qu.min(axis=1) > half_extents[0]) | (qu.max(axis=1) < -half_extents[0])
        sep |= (qv.min(axis=1) > half_extents[1]) | (qv.max(axis=1) < -half_extents[1])
        hits[near] = ~sep
        return hits

    def overlaps_circle(self, center: Array, radius: float) -> NDArray[np.bool_]:
        """Which boxes a disc of ``radius`` at ``center`` overlaps."""
        hits = np.zeros(len(self), dtype=bool)
        cx, cy = float(center[0]), float(center[1])
        near = self.near(cx - radius, cy - radius, cx + radius, cy + radius)
        if not near:
            return hits
        half, u, v, c = self.half[near], self.axes_u[near], self.axes_v[near], self.centers[near]
        d = center - c
        lu = np.clip(np.einsum("nj,nj->n", d, u), -half[:, 0], half[:, 0])
        lv = np.clip(np.einsum("nj,nj->n", d, v), -half[:, 1], half[:, 1])
        gap = center - (c + u * lu[:, None] + v * lv[:, None])
        hits[near] = np.einsum("nj,nj->n", gap, gap) < radius * radius
        return hits
