"""The hands' command within its limits: speed, acceleration and reach to the body."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from cocarry.safety.safety_parameters import SafetyParameters

Vector = NDArray[np.float64]


class MotionLimiter:
    """Limits the admittance output X, tick by tick, and says which limit acted.

    The law's new state is kept bit for bit when no limit acts. Otherwise the velocity is
    clamped (speed, then reach, then acceleration) and the position integrated from
    the last command, so the law goes on from a state the hands can really take.

    Reach: beyond ``reach_free_m`` from the CoM the outward component of the velocity is
    allowed less and less, none at ``reach_max_m``; inward motion is always free. It slows
    the hands to what the legs can follow.

    Args:
        params: The supervisor's parameters.
        period_s: Control period [s].
    """

    def __init__(self, params: SafetyParameters, period_s: float) -> None:
        self.params = params
        self.period_s = period_s
        self.speed = False
        self.acceleration = False
        self.reach = False
        self.reach_m = math.nan
        self._position: Vector | None = None
        self._velocity = np.zeros(4)

    def reset(self, position: Vector, velocity: Vector | None = None) -> None:
        self._position = np.array(position, dtype=float)
        self._velocity = np.zeros(4) if velocity is None else np.array(velocity, dtype=float)

    def step(
        self,
        position: Vector,
        velocity: Vector,
        body_xy: tuple[float, float] | None,
        hold: bool = False,
    ) -> tuple[Vector, Vector]:
        """The limited (X, dX).

        Args:
            position: The law's new X.
            velocity: The law's new dX.
            body_xy: The robot's CoM (x, y) [m], world; None when the host has no legs.
            hold: Bring the hands to rest (within the acceleration limit) and keep them there.
        """
        p = self.params
        dt = self.period_s
        if self._position is None:
            self._position = np.array(position, dtype=float)
        last_x, last_v = self._position, self._velocity
        v = np.zeros(4) if hold else np.array(velocity, dtype=float)
        changed = hold
        # Speed.
        speed = math.hypot(float(v[0]), float(v[1]))
        fast = speed > p.max_speed_m_s
        if fast:
            v[:2] *= p.max_speed_m_s / speed
        for axis, limit in ((2, p.max_vertical_speed_m_s), (3, p.max_yaw_rate_rad_s)):
            if abs(v[axis]) > limit:
                v[axis] = math.copysign(limit, v[axis])
                fast = True
        # Reach to the body.
        reach = False
        self.reach_m = math.nan
        if body_xy is not None:
            rx = float(last_x[0]) + float(v[0]) * dt - body_xy[0]
            ry = float(last_x[1]) + float(v[1]) * dt - body_xy[1]
            distance = math.hypot(rx, ry)
            self.reach_m = distance
            if distance > p.reach_free_m:
                nx, ny = rx / distance, ry / distance
                outward = float(v[0]) * nx + float(v[1]) * ny
                room = (p.reach_max_m - distance) / (p.reach_max_m - p.reach_free_m)
                allowed = p.max_speed_m_s * min(max(room, 0.0), 1.0)
                if outward > allowed:
                    v[0] -= (outward - allowed) * nx
                    v[1] -= (outward - allowed) * ny
                    reach = True
        # Acceleration last, so that no limit above makes the hands jerk: horizontal as a
        # vector, z and yaw on their own.
        dv = v[:2] - last_v[:2]
        size = math.hypot(float(dv[0]), float(dv[1]))
        bound = p.max_acceleration_m_s2 * dt
        accel = False
        if size > bound:
            v[:2] = last_v[:2] + dv * (bound / size)
            accel = True
        for axis, limit in ((2, p.max_acceleration_m_s2), (3, p.max_yaw_acceleration_rad_s2)):
            change = v[axis] - last_v[axis]
            if abs(change) > limit * dt:
                v[axis] = last_v[axis] + math.copysign(limit * dt, change)
                accel = True
        self.speed, self.acceleration, self.reach = fast, accel, reach
        if changed or fast or accel or reach:
            x = last_x + v * dt
        else:
            x = np.array(position, dtype=float)
            v = np.array(velocity, dtype=float)
        self._position, self._velocity = x, v
        return x, v
