"""From a piecewise-constant template V to a smooth desired trajectory Xd (Section III.A).

V is smoothed by (11) into Vd_l, changed to the world frame, and integrated into Xd. dXd and
ddXd are available for the feed-forward of (4).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from cocarry.planning.desired_trajectory import DesiredTrajectory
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
        #: The template V held at the last step (frontal, lateral, angular).
        self.template: Vector | Sequence[float] = np.zeros(3)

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

    def step(self, template: Vector | Sequence[float]) -> DesiredTrajectory:
        """Advance one period with template V held; return the new Xd sample."""
        self.template = template
        previous = self.sample
        dt = self.period_s
        # The filter's output is Vd_l; its rate is the local acceleration of Xd.
        values = template if isinstance(template, tuple) else np.asarray(template).tolist()
        (vf, vl, w), (af, al, aw) = self.filter.step_values(values)
        # Heading first (trapezoid), then the position with the velocity rotated at the new
        # heading; scalar code, as this runs at control rate on three numbers.
        px, py, pz, yaw0 = previous.position.tolist()
        pvx, pvy, _, pw = previous.velocity.tolist()
        yaw1 = yaw0 + 0.5 * (pw + w) * dt
        c, s = math.cos(yaw1), math.sin(yaw1)
        vx, vy = c * vf - s * vl, s * vf + c * vl
        position = np.array([px + 0.5 * (pvx + vx) * dt, py + 0.5 * (pvy + vy) * dt, pz, yaw1])
        velocity = np.array([vx, vy, 0.0, w])
        # d/dt (R v) = R dv + w R(pi/2) v, as in local_to_world_acceleration.
        acceleration = np.array(
            [
                c * af - s * al + w * (-s * vf - c * vl),
                s * af + c * al + w * (c * vf - s * vl),
                0.0,
                aw,
            ]
        )
        self.sample = DesiredTrajectory(position, velocity, acceleration)
        return self.sample
