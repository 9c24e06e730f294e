"""The hands' position servo: X_hands follows the admittance output X with finite bandwidth."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from cocarry.planning.velocity_filter import CriticallyDampedFilter

Vector = NDArray[np.float64]


class HandServo:
    """A critically damped second-order position loop per axis (x, y, z, yaw).

    Reuses the exact discretisation of (11): the servo is the same transfer function
    w^2 / (s + w)^2 from the command X to the hands' pose.
    """

    def __init__(self, bandwidth: float, period_s: float, initial_pose: Vector) -> None:
        self._filter = CriticallyDampedFilter(bandwidth, period_s, channels=4)
        self._filter.reset(np.asarray(initial_pose, dtype=float))
        self.acceleration = np.zeros(4)
        self._inverse_period = 1.0 / period_s
        self._rate = [0.0, 0.0, 0.0, 0.0]

        self.pose = np.array(initial_pose, dtype=float)
        self.velocity = np.zeros(4)

    def step(self, command: Vector) -> Vector:
        previous_rate = self._rate
        y, dy = self._filter.step_values(command.tolist())
        self._rate = dy
        self.pose = np.array(y)
        self.velocity = np.array(dy)
        # The mean acceleration over the period (the impulse the hands deliver per period);
        # the end-of-period sample would be biased against the motion by a staircase command.
        inverse = self._inverse_period
        self.acceleration = np.array(
            [(a - b) * inverse for a, b in zip(dy, previous_rate, strict=True)]
        )
        return self.pose
