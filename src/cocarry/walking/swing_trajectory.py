"""The swing foot between lift-off and touchdown, re-planned when its landing moves."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]


def quintic_step(
    position: Sequence[float],
    velocity: Sequence[float],
    acceleration: Sequence[float],
    target: Sequence[float],
    time_left_s: float,
    dt: float,
) -> tuple[list[float], list[float], list[float]]:
    """Advance by ``dt`` along the quintic that reaches ``target`` at rest in ``time_left_s``.

    The quintic starts from the current position, velocity and acceleration and ends at the
    target with zero velocity and acceleration, so re-planning every tick keeps the motion
    twice differentiable. Per component on plain floats: three numbers at control rate.
    """
    if time_left_s <= dt + 1e-12:
        n = len(target)
        return [float(v) for v in target], [0.0] * n, [0.0] * n
    T = time_left_s
    t = dt
    T3, T4, T5 = T**3, T**4, T**5
    t3, t4, t5 = t**3, t**4, t**5
    pos: list[float] = []
    vel: list[float] = []
    acc: list[float] = []
    add_pos, add_vel, add_acc = pos.append, vel.append, acc.append
    for p0, v0, a0, p1 in zip(position, velocity, acceleration, target, strict=True):
        d = p1 - p0 - v0 * T - a0 * T * T / 2
        e = -v0 - a0 * T
        f = -a0
        # The cubic, quartic and quintic coefficients from the end conditions.
        c3 = (10 * d - 4 * e * T + f * T * T / 2) / T3
        c4 = (-15 * d + 7 * e * T - f * T * T) / T4
        c5 = (6 * d - 3 * e * T + f * T * T / 2) / T5
        add_pos(p0 + v0 * t + a0 * t * t / 2 + c3 * t3 + c4 * t4 + c5 * t5)
        add_vel(v0 + a0 * t + 3 * c3 * t * t + 4 * c4 * t3 + 5 * c5 * t4)
        add_acc(a0 + 6 * c3 * t + 12 * c4 * t * t + 20 * c5 * t3)
    return pos, vel, acc


class SwingTrajectory:
    """Horizontal pose (x, y, yaw) re-planned by quintics; height ``16 h s^2 (1 - s)^2``.

    The height peaks at ``h`` mid-swing and has zero velocity at lift-off and touchdown.

    Args:
        lift_height_m: Swing height h in [m].
    """

    def __init__(self, lift_height_m: float) -> None:
        self.lift_height_m = float(lift_height_m)
        self.duration_s = 0.0
        self.elapsed_s = 0.0
        self._pos = [0.0, 0.0, 0.0]
        self._vel = [0.0, 0.0, 0.0]
        self._acc = [0.0, 0.0, 0.0]

    def start(self, pose_xy_yaw: FloatArray | Sequence[float], duration_s: float) -> None:
        """Lift off from ``pose_xy_yaw`` (x [m], y [m], yaw [rad]) for ``duration_s`` [s]."""
        self._pos = [float(v) for v in pose_xy_yaw]
        self._vel = [0.0, 0.0, 0.0]
        self._acc = [0.0, 0.0, 0.0]
        self.duration_s = float(duration_s)
        self.elapsed_s = 0.0

    def step(self, target_xy_yaw: FloatArray | Sequence[float], dt: float) -> FloatArray:
        """Advance by ``dt`` [s] towards the landing; returns the pose (x, y, z, yaw)."""
        time_left = self.duration_s - self.elapsed_s
        target = target_xy_yaw.tolist() if isinstance(target_xy_yaw, np.ndarray) else target_xy_yaw
        self._pos, self._vel, self._acc = quintic_step(
            self._pos, self._vel, self._acc, target, time_left, dt
        )
        self.elapsed_s = min(self.elapsed_s + dt, self.duration_s)
        return self.pose()

    def pose(self) -> FloatArray:
        """Current pose (x, y, z, yaw)."""
        s = self.elapsed_s / self.duration_s if self.duration_s > 0 else 1.0
        z = 16.0 * self.lift_height_m * s * s * (1.0 - s) ** 2
        x, y, yaw = self._pos
        return np.array([x, y, z, yaw])

    @property
    def velocity(self) -> FloatArray:
        """Horizontal velocity (x [m/s], y [m/s], yaw [rad/s])."""
        return np.array(self._vel)
