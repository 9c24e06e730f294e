"""The critically damped second-order smoothing filter (11), discretised exactly."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from cocarry.errors import InvalidParameter

Vector = NDArray[np.float64]


def _step_response(omega_t: float) -> float:
    return 1.0 - (1.0 + omega_t) * math.exp(-omega_t)


def _solve_step_response(level: float) -> float:
    """omega * t at which the unit step response reaches ``level`` (bisection)."""
    lo, hi = 0.0, 50.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if _step_response(mid) < level:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


# 10 %-90 % rise time of w0^2/(s + w0)^2 is this constant over w0 (about 3.358).
RISE_TIME_TIMES_OMEGA = _solve_step_response(0.9) - _solve_step_response(0.1)


def omega_from_rise_time(rise_time_s: float) -> float:
    """The w0 of (11) whose 10 %-90 % step rise time is ``rise_time_s`` [s]."""
    return RISE_TIME_TIMES_OMEGA / rise_time_s


class CriticallyDampedFilter:
    """``y = w0^2 / (s + w0)^2 u`` on a vector of channels, exact for inputs held per period.

    The state (y, dy) is propagated with the closed-form matrix exponential of the repeated
    pole -w0, so the discrete filter has the continuous step response at the samples.

    Args:
        omega: w0 in [rad/s].
        period_s: Sampling period in [s].
        channels: Number of independent channels filtered in parallel.
    """

    def __init__(self, omega: float, period_s: float, channels: int = 3) -> None:
        if not (omega > 0.0 and math.isfinite(omega)):
            raise InvalidParameter("filter.omega", omega, "a finite number > 0 in [rad/s]")
        if not (period_s > 0.0 and math.isfinite(period_s)):
            raise InvalidParameter("filter.period_s", period_s, "a finite number > 0 in [s]")
        self.omega = omega
        self.period_s = period_s
        wt = omega * period_s
        decay = math.exp(-wt)
        # (11) in state space, e = y - u, de/dt = dy:  exp(A T) for the double pole -w0.
        self._phi = decay * np.array([[1.0 + wt, period_s], [-omega * omega * period_s, 1.0 - wt]])
        self._p00, self._p01 = float(self._phi[0, 0]), float(self._phi[0, 1])
        self._p10, self._p11 = float(self._phi[1, 0]), float(self._phi[1, 1])
        # The state is kept as plain floats: a handful of channels at control rate.
        self._y = [0.0] * channels
        self._dy = [0.0] * channels

    @property
    def output(self) -> Vector:
        """y, per channel."""
        return np.array(self._y)

    @property
    def rate(self) -> Vector:
        """dy/dt, per channel."""
        return np.array(self._dy)

    def reset(self, output: Vector, rate: Vector | None = None) -> None:
        self._y = [float(v) for v in output]
        self._dy = [0.0] * len(self._y) if rate is None else [float(v) for v in rate]

    def acceleration(self, command: Vector) -> Vector:
        """d^2y/dt^2 at the current state for the held ``command``."""
        w = self.omega
        return np.array(
            [
                w * w * (u - y) - 2.0 * w * dy
                for u, y, dy in zip(command, self._y, self._dy, strict=True)
            ]
        )

    def step_values(self, command: Sequence[float]) -> tuple[list[float], list[float]]:
        """Advance one period with ``command`` held; return (y, dy/dt) as lists."""
        p00, p01, p10, p11 = self._p00, self._p01, self._p10, self._p11
        y, dy = self._y, self._dy
        if len(y) == 3 and len(command) == 3:
            # The planners' three channels, unrolled (the loop below, at control rate).
            u0, u1, u2 = command
            e0, e1, e2 = y[0] - u0, y[1] - u1, y[2] - u2
            d0, d1, d2 = dy
            y_new = [u0 + p00 * e0 + p01 * d0, u1 + p00 * e1 + p01 * d1, u2 + p00 * e2 + p01 * d2]
            dy_new = [p10 * e0 + p11 * d0, p10 * e1 + p11 * d1, p10 * e2 + p11 * d2]
        elif len(y) == 4 and len(command) == 4:
            # The hands' servo: four channels (x, y, z, yaw), unrolled likewise.
            u0, u1, u2, u3 = command
            e0, e1, e2, e3 = y[0] - u0, y[1] - u1, y[2] - u2, y[3] - u3
            d0, d1, d2, d3 = dy
            y_new = [
                u0 + p00 * e0 + p01 * d0,
                u1 + p00 * e1 + p01 * d1,
                u2 + p00 * e2 + p01 * d2,
                u3 + p00 * e3 + p01 * d3,
            ]
            dy_new = [
                p10 * e0 + p11 * d0,
                p10 * e1 + p11 * d1,
                p10 * e2 + p11 * d2,
                p10 * e3 + p11 * d3,
            ]
        else:
            y_new = []
            dy_new = []
            for u, y_i, dy_i in zip(command, y, dy, strict=True):
                e = y_i - u
                y_new.append(u + p00 * e + p01 * dy_i)
                dy_new.append(p10 * e + p11 * dy_i)
        self._y, self._dy = y_new, dy_new
        return y_new, dy_new

    def step(self, command: Vector) -> Vector:
        """Advance one period with ``command`` held; return the new output y."""
        return np.array(self.step_values([float(u) for u in command])[0])
