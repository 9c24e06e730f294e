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
        self._last: DesiredTrajectory | None = None

    def reset(self, sample: DesiredTrajectory) -> None:
        """Restart from ``sample`` (at engagement and re-engagement)."""
        self._last = sample.copy()
        self.active = False

    def _inside(self, vx: float, vy: float, wz: float, yaw: float) -> bool:
        """(vx, vy) world [m/s] and wz [rad/s] within the limits in the frame of ``yaw``."""
        if abs(wz) > self.yaw_rate + 1e-9:
            return False
        c, s = math.cos(yaw), math.sin(yaw)
        frontal, lateral = c * vx + s * vy, -s * vx + c * vy
        return (
            -self.backward - 1e-9 <= frontal <= self.forward + 1e-9
            and abs(lateral) <= self.lateral + 1e-9
        )

    def step(self, planned: DesiredTrajectory) -> DesiredTrajectory:
        """The Xd sample the law may use this tick."""
        last = self._last
        dt = self.period_s
        if last is None:
            self._last = planned.copy()
            return planned
        p0, p1, _, p3 = planned.position.tolist()
        q0, q1, _, q3 = last.position.tolist()
        u0, u1, _, u3 = planned.velocity.tolist()
        # Within the limits, and (when following) close enough to be rejoined in one tick.
        if self._inside(u0, u1, u3, p3) and self._inside(
            (p0 - q0) / dt, (p1 - q1) / dt, (p3 - q3) / dt, p3
        ):
            self.active = False
            self._last = planned.copy()
            return planned
        needed = (planned.position - last.position) / dt
        needed[2] = planned.velocity[2]
        self.active = True
        yaw = float(last.position[3])
        c, s = math.cos(yaw), math.sin(yaw)
        frontal = c * needed[0] + s * needed[1]
        lateral = -s * needed[0] + c * needed[1]
        frontal = min(max(frontal, -self.backward), self.forward)
        lateral = min(max(lateral, -self.lateral), self.lateral)
        velocity = np.array(
            [
                c * frontal - s * lateral,
                s * frontal + c * lateral,
                planned.velocity[2],
                min(max(needed[3], -self.yaw_rate), self.yaw_rate),
            ]
        )
        change = velocity[:2] - last.velocity[:2]
        size = float(np.hypot(*change))
        bound = self.acceleration * dt
        if size > bound:
            velocity[:2] = last.velocity[:2] + change * (bound / size)
        position = last.position + velocity * dt
        position[2] = planned.position[2]
        acceleration = (velocity - last.velocity) / dt
        acceleration[2] = planned.acceleration[2]
        out = DesiredTrajectory(position, velocity, acceleration)
        self._last = out.copy()
        return out
