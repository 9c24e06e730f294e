"""Footsteps for the page's top view, placed along the robot's body path."""

from __future__ import annotations

import math
from collections import deque


class FootstepTrail:
    """Alternating left/right footprints laid where the robot's body goes (display only).

    The dyad simulator moves the robot's body kinematically and has no footsteps; this trail
    lays one each ``step_length_m`` travelled or ``step_angle_rad`` turned, at
    ``half_width_m`` either side of the body path, so the page shows where the robot walks.

    Args:
        history: Footsteps kept.
        step_length_m: Distance between two successive steps [m].
        step_angle_rad: Rotation that also triggers a step [rad].
        half_width_m: Lateral offset of a foot from the body centre [m].
    """

    def __init__(
        self,
        history: int = 40,
        step_length_m: float = 0.2,
        step_angle_rad: float = 0.35,
        half_width_m: float = 0.1,
    ) -> None:
        self.step_length_m = step_length_m
        self.step_angle_rad = step_angle_rad
        self.half_width_m = half_width_m
        self.steps: deque[tuple[float, float, float, str]] = deque(maxlen=history)
        self._last: tuple[float, float, float] | None = None
        self._left = True

    def reset(self) -> None:
        self.steps.clear()
        self._last = None

    def update(self, x: float, y: float, yaw: float) -> None:
        """The robot's body at (x, y) [m] with heading ``yaw`` [rad]."""
        if self._last is not None:
            lx, ly, lyaw = self._last
            moved = math.hypot(x - lx, y - ly)
            if moved < self.step_length_m and abs(yaw - lyaw) < self.step_angle_rad:
                return
        self._last = (x, y, yaw)
        side = 1.0 if self._left else -1.0
        fx = x - side * self.half_width_m * math.sin(yaw)
        fy = y + side * self.half_width_m * math.cos(yaw)
        self.steps.append((fx, fy, yaw, "left" if self._left else "right"))
        self._left = not self._left
