"""Overlap tests between oriented rectangles and circles, vectorised over many walls."""

from __future__ import annotations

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
        # Corners of every box, (N, 4, 2), for projections onto a moving box's axes.
        au = self.axes_u * self.half[:, :1]
        av = self.axes_v * self.half[:, 1:]
        c = self.centers
        self.corners = np.stack([c + au + av, c - au + av, c - au - av, c + au - av], axis=1)

    def __len__(self) -> int:
        return len(self.centers)

    def overlaps_rectangle(
        self, center: Array, half_extents: Array, angle: float
    ) -> NDArray[np.bool_]:
        """Which boxes overlap the rectangle (separating-axis test on the 4 candidate axes)."""
        if len(self) == 0:
            return np.zeros(0, dtype=bool)
        corners = rectangle_corners(center, half_extents, angle)  # (4, 2)
        # Axes of the walls: project the moving rectangle's corners.
        d = corners[None, :, :] - self.centers[:, None, :]  # (N, 4, 2)
        pu = np.einsum("nkj,nj->nk", d, self.axes_u)
        pv = np.einsum("nkj,nj->nk", d, self.axes_v)
        sep = (pu.min(axis=1) > self.half[:, 0]) | (pu.max(axis=1) < -self.half[:, 0])
        sep |= (pv.min(axis=1) > self.half[:, 1]) | (pv.max(axis=1) < -self.half[:, 1])
        # Axes of the moving rectangle: project the walls' corners.
        c, s = np.cos(angle), np.sin(angle)
        u = np.array([c, s])
        v = np.array([-s, c])
        e = self.corners - center  # (N, 4, 2)
        qu = e @ u
        qv = e @ v
        sep |= (qu.min(axis=1) > half_extents[0]) | (qu.max(axis=1) < -half_extents[0])
        sep |= (qv.min(axis=1) > half_extents[1]) | (qv.max(axis=1) < -half_extents[1])
        return ~sep

    def overlaps_circle(self, center: Array, radius: float) -> NDArray[np.bool_]:
        """Which boxes a disc of ``radius`` at ``center`` overlaps."""
        if len(self) == 0:
            return np.zeros(0, dtype=bool)
        d = center - self.centers  # (N, 2)
        lu = np.clip(np.einsum("nj,nj->n", d, self.axes_u), -self.half[:, 0], self.half[:, 0])
        lv = np.clip(np.einsum("nj,nj->n", d, self.axes_v), -self.half[:, 1], self.half[:, 1])
        closest = self.centers + self.axes_u * lu[:, None] + self.axes_v * lv[:, None]
        gap = center - closest
        return np.einsum("nj,nj->n", gap, gap) < radius * radius
