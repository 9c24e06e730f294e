"""From a piecewise-constant template V to a smooth desired trajectory Xd (Section III.A).

V is smoothed by (11) into Vd_l, changed to the world frame, and integrated into Xd. dXd and
ddXd are available for the feed-forward of (4).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from cocarry.planning.desired_trajectory import DesiredTrajectory
from cocarry.planning.frame_change import local_to_world_acceleration, local_to_world_velocity
from cocarry.planning.velocity_filter import CriticallyDampedFilter

Vector = NDArray[np.float64]


class TemplateTrajectory:
    """Filter (11), frame change and integration, with a state a planner can hand over.

    Args:
        omega: w0 of (11) in [rad/s].
        period_s: Control period in [s].
    """

    def __init__(self, omega: float, period_s: float) -> None:
        self.filter = CriticallyDampedFilter(omega, period_s, channels=3)
        self.period_s = period_s
        self.sample = DesiredTrajectory.at_rest(np.zeros(4))
        self.template = np.zeros(3)

    @property
    def velocity_local(self) -> Vector:
        """Vd_l, the smoothed template (frontal, lateral, angular)."""
        return self.filter.output

    def reset(self, start: DesiredTrajectory) -> None:
        """Continue from ``start`` with no jump in Xd, dXd or ddXd (bumpless take-over)."""
        self.sample = start.copy()
        yaw = float(start.position[3])
        c, s = math.cos(yaw), math.sin(yaw)
        vx, vy, w = start.velocity[0], start.velocity[1], start.velocity[3]
        f, lat = c * vx + s * vy, -s * vx + c * vy
        ax, ay = start.acceleration[0], start.acceleration[1]
        # Inverse of local_to_world_acceleration: dv = R^T a - w J v.
        df = c * ax + s * ay + w * lat
        dlat = -s * ax + c * ay - w * f
        self.filter.reset(np.array([f, lat, w]), np.array([df, dlat, start.acceleration[3]]))
        self.template = np.array([f, lat, w])

    def step(self, template: Vector) -> DesiredTrajectory:
        """Advance one period with template V held; return the new Xd sample."""
        self.template = np.asarray(template, dtype=float)
        previous = self.sample
        yaw0 = float(previous.position[3])
        v_local = self.filter.step(self.template)
        # Heading first (trapezoid), then the position with the velocity rotated at mid-heading.
        yaw1 = yaw0 + 0.5 * (previous.velocity[3] + v_local[2]) * self.period_s
        velocity = local_to_world_velocity(v_local, yaw1)
        position = previous.position + 0.5 * (previous.velocity + velocity) * self.period_s
        position[3] = yaw1
        acceleration = local_to_world_acceleration(
            v_local, self.filter.acceleration(self.template), yaw1
        )
        self.sample = DesiredTrajectory(position, velocity, acceleration)
        return self.sample
