"""Xd within what the legs can follow: the walking generator's limits fed back on Xd."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from cocarry.planning.desired_trajectory import DesiredTrajectory

Vector = NDArray[np.float64]


class DesiredLimiter:
    """Passes Xd through unchanged while it stays within the legs' limits, else follows it.

    The limits are the walking pattern generator's reference limits in the frame of Xd's own
    heading (forward, backward, lateral [m/s], yaw rate [rad/s]) and an acceleration bound.
    While the planner's Xd moves within them, the output is the planner's sample itself (bit
    for bit). When it asks for more, the output moves toward it at the largest allowed
    velocity and acceleration, so that the hands never lead the legs by more than they can
    make up; it rejoins the planner's Xd once it has caught up.

    Args:
        forward: Largest forward speed [m/s].
        backward: Largest backward speed [m/s] (a positive number).
        lateral: Largest lateral speed [m/s].
        yaw_rate: Largest yaw rate [rad/s].
        acceleration: Largest horizontal acceleration [m/s^2].
        period_s: Control period [s].
    """

    def __init__(
        self,
        forward: float,
        backward: float,
        lateral: float,
        yaw_rate: float,
        acceleration: float,
        period_s: float,
    ) -> None:
        self.forward, self.backward, self.lateral = forward, backward, lateral
        self.yaw_rate, self.acceleration = yaw_rate, acceleration
        self.period_s = period_s
        self.active = False
        # The last output's (x, y, yaw) and (vx, vy, wz), as plain floats: at control rate,
        # cheaper than copying three arrays every tick.
        self._last: tuple[float, float, float, float, float, float] | None = None

    def reset(self, sample: DesiredTrajectory) -> None:
        """Restart from ``sample`` (at engagement and re-engagement)."""
        p0, p1, _, p3 = sample.position.tolist()
        v0, v1, _, v3 = sample.velocity.tolist()
        self._last = (p0, p1, p3, v0, v1, v3)
        self.active = False

    def _inside(self, vx: float, vy: float, wz: float, c: float, s: float) -> bool:
        """(vx, vy) world [m/s] and wz [rad/s] within the limits in the frame (c, s) = (cos,
        sin) of Xd's heading."""
        if abs(wz) > self.yaw_rate + 1e-9:
            return False
        frontal, lateral = c * vx + s * vy, -s * vx + c * vy
        return (
            -self.backward - 1e-9 <= frontal <= self.forward + 1e-9
            and abs(lateral) <= self.lateral + 1e-9
        )

    def step(self, planned: DesiredTrajectory) -> DesiredTrajectory:
        """The Xd sample the law may use this tick."""
        last = self._last
        dt = self.period_s
        p0, p1, p2, p3 = planned.position.tolist()
        u0, u1, u2, u3 = planned.velocity.tolist()
        if last is None:
            self._last = (p0, p1, p3, u0, u1, u3)
            return planned
        q0, q1, q3, l0, l1, l3 = last
        cp, sp = math.cos(p3), math.sin(p3)
        # Within the limits, and (when following) close enough to be rejoined in one tick.
        if self._inside(u0, u1, u3, cp, sp) and self._inside(
            (p0 - q0) / dt, (p1 - q1) / dt, (p3 - q3) / dt, cp, sp
        ):
            self.active = False
            self._last = (p0, p1, p3, u0, u1, u3)
            return planned
        n0, n1, n3 = (p0 - q0) / dt, (p1 - q1) / dt, (p3 - q3) / dt
        self.active = True
        c, s = math.cos(q3), math.sin(q3)
        frontal = c * n0 + s * n1
        lateral = -s * n0 + c * n1
        frontal = min(max(frontal, -self.backward), self.forward)
        lateral = min(max(lateral, -self.lateral), self.lateral)
        v0 = c * frontal - s * lateral
        v1 = s * frontal + c * lateral
        v3 = min(max(n3, -self.yaw_rate), self.yaw_rate)
        d0, d1 = v0 - l0, v1 - l1
        size = math.hypot(d0, d1)
        bound = self.acceleration * dt
        if size > bound:
            v0, v1 = l0 + d0 * (bound / size), l1 + d1 * (bound / size)
        x0, x1, x3 = q0 + v0 * dt, q1 + v1 * dt, q3 + v3 * dt
        a2 = float(planned.acceleration[2])
        self._last = (x0, x1, x3, v0, v1, v3)
        return DesiredTrajectory(
            np.array([x0, x1, p2, x3]),
            np.array([v0, v1, u2, v3]),
            np.array([(v0 - l0) / dt, (v1 - l1) / dt, a2, (v3 - l3) / dt]),
        )
