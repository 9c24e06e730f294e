"""The hands' position servo: X_hands follows the admittance output X with finite bandwidth."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from cocarry.planning.velocity_filter import CriticallyDampedFilter

Vector = NDArray[np.float64]


class HandServo:
    """A critically damped second-order position loop per axis (x, y, z, yaw).

    Reuses the exact discretisation of (11): the servo is the same transfer function
    w^2 / (s + w)^2 from the command X to the hands' pose. The pose, velocity and
    acceleration are lists of four floats: they stay inside the host, at control rate.
    """

    def __init__(self, bandwidth: float, period_s: float, initial_pose: Vector) -> None:
        self._filter = CriticallyDampedFilter(bandwidth, period_s, channels=4)
        self._filter.reset(np.asarray(initial_pose, dtype=float))
        self._inverse_period = 1.0 / period_s
        self.pose: list[float] = [float(v) for v in initial_pose]
        self.velocity: list[float] = [0.0, 0.0, 0.0, 0.0]
        self.acceleration: list[float] = [0.0, 0.0, 0.0, 0.0]

    def step(self, command: Vector | Sequence[float]) -> list[float]:
        """Move towards ``command`` (x, y, z, yaw) for one period; returns the new pose."""
        previous = self.velocity
        values = command.tolist() if isinstance(command, np.ndarray) else command
        self.pose, self.velocity = self._filter.step_values(values)
        # The mean acceleration over the period (the impulse the hands deliver per period);
        # the end-of-period sample would be biased against the motion by a staircase command.
        inverse = self._inverse_period
        v = self.velocity
        self.acceleration = [
            (v[0] - previous[0]) * inverse,
            (v[1] - previous[1]) * inverse,
            (v[2] - previous[2]) * inverse,
            (v[3] - previous[3]) * inverse,
        ]
        return self.pose
