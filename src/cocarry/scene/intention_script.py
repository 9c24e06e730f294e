"""A scripted intended trajectory of X, precomputed at control rate from segments."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from cocarry.planning.desired_trajectory import DesiredTrajectory
from cocarry.planning.primitive import Primitive
from cocarry.scene.intention_segment import IntentionSegment

Vector = NDArray[np.float64]
_PRIMITIVES = tuple(Primitive)


class IntentionScript:
    """The intended pose of X over time, with its derivatives and ground-truth labels.

    Implements :class:`cocarry.planning.IntendedTrajectory`. After the last segment the
    intention is to stay where it is.

    Args:
        segments: The script, played from t = 0.
        initial_pose: X at t = 0 (x, y, z, yaw).
        period_s: Sampling period of the precomputed trajectory [s].
    """

    def __init__(
        self, segments: Sequence[IntentionSegment], initial_pose: Vector, period_s: float
    ) -> None:
        self.segments = tuple(segments)
        self.period_s = period_s
        self.duration_s = sum(s.duration_s for s in segments)
        n = max(1, math.ceil(self.duration_s / period_s)) + 1
        self.times = np.arange(n) * period_s
        v_local = np.zeros((n, 3))
        a_local = np.zeros((n, 3))
        labels = np.zeros(n, dtype=np.int8)
        previous = np.zeros(3)
        start = 0.0
        for seg in self.segments:
            end = start + seg.duration_s
            # The velocity of X (a pivot ahead of X adds the lateral motion of a rigid turn).
            target = np.array(seg.x_velocity)
            mask = (self.times >= start - 1e-12) & (self.times < end - 1e-12)
            # The minimum-jerk ramp s(x) = 10x^3 - 15x^4 + 6x^5 on [0, 1] and ds/dx, on every
            # sample of the segment at once (a Reset of the live app builds this while the
            # 200 Hz loop runs). (1 - x)^2 is Python's float power, as in the samples of
            # earlier versions, so that scripts and logs stay bit for bit the same.
            x = np.minimum(np.maximum((self.times[mask] - start) / seg.ramp_s, 0.0), 1.0)
            s = x * x * x * (10.0 + x * (-15.0 + 6.0 * x))
            rest = np.array([(1.0 - v) ** 2 for v in x.tolist()])
            ds = 30.0 * x * x * rest
            v_local[mask] = previous + s[:, None] * (target - previous)
            a_local[mask] = (ds / seg.ramp_s)[:, None] * (target - previous)
            labels[mask] = _PRIMITIVES.index(Primitive(seg.label))
            previous = v_local[mask][-1] if mask.any() else previous
            start = end
        after = self.times >= self.duration_s - 1e-12
        labels[after] = _PRIMITIVES.index(Primitive.STOP)
        self._labels = labels
        # Change of frame and integration (trapezoid on the heading, then on the position).
        pose = np.zeros((n, 4))
        pose[0] = np.asarray(initial_pose, dtype=float)
        yaw = np.empty(n)
        yaw[0] = pose[0, 3]
        yaw[1:] = yaw[0] + np.cumsum(0.5 * (v_local[1:, 2] + v_local[:-1, 2])) * period_s
        cos_yaw, sin_yaw = np.cos(yaw), np.sin(yaw)
        vel = np.zeros((n, 4))
        vel[:, 0] = cos_yaw * v_local[:, 0] - sin_yaw * v_local[:, 1]
        vel[:, 1] = sin_yaw * v_local[:, 0] + cos_yaw * v_local[:, 1]
        vel[:, 3] = v_local[:, 2]
        acc = np.zeros((n, 4))
        w = v_local[:, 2]
        acc[:, 0] = (
            cos_yaw * a_local[:, 0]
            - sin_yaw * a_local[:, 1]
            + w * (-sin_yaw * v_local[:, 0] - cos_yaw * v_local[:, 1])
        )
        acc[:, 1] = (
            sin_yaw * a_local[:, 0]
            + cos_yaw * a_local[:, 1]
            + w * (cos_yaw * v_local[:, 0] - sin_yaw * v_local[:, 1])
        )
        acc[:, 3] = a_local[:, 2]
        pose[1:, :2] = (
            pose[0, :2] + np.cumsum(0.5 * (vel[1:, :2] + vel[:-1, :2]), axis=0) * period_s
        )
        pose[:, 2] = pose[0, 2]
        pose[:, 3] = yaw
        for array in (pose, vel, acc):
            array.flags.writeable = False
        self.poses = pose
        self.velocities = vel
        self.accelerations = acc

    def _index(self, time_s: float) -> int:
        return min(max(int(time_s / self.period_s + 1e-9), 0), len(self.times) - 1)

    def sample(self, time_s: float) -> DesiredTrajectory:
        k = self._index(time_s)
        if time_s >= self.duration_s:
            return DesiredTrajectory.at_rest(self.poses[k])
        # Read-only views of the precomputed rows (the arrays are not writeable).
        return DesiredTrajectory(self.poses[k], self.velocities[k], self.accelerations[k])

    def label(self, time_s: float) -> Primitive:
        return _PRIMITIVES[self._labels[self._index(time_s)]]
