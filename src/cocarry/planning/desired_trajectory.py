"""A desired trajectory sample: what every planner hands to the admittance law."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

Vector = NDArray[np.float64]


@dataclass(slots=True)
class DesiredTrajectory:
    """Xd with its two derivatives, per axis (x, y, z, yaw), world frame.

    The three arrays are what the feed-forward of (4) needs; a planner that takes over from
    another one starts from this sample, which is what makes role switching bumpless.
    """

    position: Vector
    velocity: Vector
    acceleration: Vector

    @classmethod
    def at_rest(cls, position: Vector) -> DesiredTrajectory:
        return cls(np.array(position, dtype=float), np.zeros(4), np.zeros(4))

    def copy(self) -> DesiredTrajectory:
        return DesiredTrajectory(
            self.position.copy(), self.velocity.copy(), self.acceleration.copy()
        )
