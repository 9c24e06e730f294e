"""A planned path of X, sampled densely, with the d-pad command that drives each stretch."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]


@dataclass(frozen=True)
class DyadPath:
    """Poses of X along a path and, per sample, the motion that leads to the next one.

    Attributes:
        poses: (N, 3) x [m], y [m], yaw [rad], world frame, about ``spacing_m`` apart.
        frontal: (N,) +1 forward, -1 backward, 0 at the end: the sign of the motion.
        angular: (N,) +1 turning left, -1 right, 0 straight.
        planning_time_s: Wall-clock time the planner took [s].
        planner: Name of the OMPL planner that found it.
    """

    poses: Array
    frontal: Array
    angular: Array
    planning_time_s: float
    planner: str

    @classmethod
    def from_poses(cls, poses: Array, planning_time_s: float, planner: str) -> DyadPath:
        """Derive the motion signs from consecutive poses."""
        poses = np.asarray(poses, dtype=float).reshape(-1, 3)
        d = np.diff(poses, axis=0)
        heading = poses[:-1, 2]
        along = np.cos(heading) * d[:, 0] + np.sin(heading) * d[:, 1]
        dyaw = np.angle(np.exp(1j * d[:, 2]))
        step = np.hypot(d[:, 0], d[:, 1])
        # A stretch is curved when it turns more than a straight line's rounding would.
        curved = np.abs(dyaw) > 1e-3 * np.maximum(step, 1e-9) + 1e-6
        frontal = np.append(np.where(np.abs(along) > 1e-9, np.sign(along), 0.0), 0.0)
        angular = np.append(np.where(curved, np.sign(dyaw), 0.0), 0.0)
        for array in (poses, frontal, angular):
            array.flags.writeable = False
        return cls(poses, frontal, angular, planning_time_s, planner)

    @property
    def length_m(self) -> float:
        return float(np.sum(np.hypot(*np.diff(self.poses[:, :2], axis=0).T)))

    @property
    def cusps(self) -> int:
        """Changes between forward and backward motion."""
        f = self.frontal[self.frontal != 0.0]
        return int(np.count_nonzero(f[1:] != f[:-1]))

    def nearest(self, x: float, y: float, yaw: float, start: int, window: int) -> int:
        """Index of the sample nearest (x, y, yaw) among ``start .. start + window``."""
        stop = min(len(self.poses), start + window + 1)
        segment = self.poses[start:stop]
        dyaw = np.angle(np.exp(1j * (segment[:, 2] - yaw)))
        # Heading weighted as a lever of 0.5 m, so that the two sides of a cusp differ.
        cost = np.hypot(segment[:, 0] - x, segment[:, 1] - y) + 0.5 * np.abs(dyaw)
        return start + int(np.argmin(cost))

    def error(self, index: int, x: float, y: float, yaw: float) -> tuple[float, float]:
        """Lateral offset [m] of (x, y) from sample ``index`` (left positive) and heading error
        [rad] (path minus pose)."""
        px, py, pyaw = self.poses[index].tolist()
        lateral = -math.sin(pyaw) * (x - px) + math.cos(pyaw) * (y - py)
        return lateral, math.atan2(math.sin(pyaw - yaw), math.cos(pyaw - yaw))
