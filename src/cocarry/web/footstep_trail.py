"""The robot's landed footsteps, for the page's top view, from the walking pattern generator."""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Sequence


class FootstepTrail:
    """Keeps the last ``history`` places where a foot landed (flat on the ground).

    Args:
        history: Footsteps kept.
        min_move_m: A foot flat on the ground counts as a new step once it is this far from
            its previous landing [m] (or turned by 0.02 rad).
    """

    def __init__(self, history: int = 40, min_move_m: float = 0.01) -> None:
        self.min_move_m = min_move_m
        self.steps: deque[tuple[float, float, float, str]] = deque(maxlen=history)
        self._last: dict[str, tuple[float, float, float]] = {}

    def reset(self) -> None:
        self.steps.clear()
        self._last.clear()

    def update(self, side: str, foot_pose: Sequence[float]) -> None:
        """A foot's pose (x, y, z, yaw) at this tick; recorded when it has landed somewhere new."""
        x, y, z, yaw = (float(v) for v in foot_pose)
        if not all(math.isfinite(v) for v in (x, y, z, yaw)) or abs(z) > 1e-6:
            return
        last = self._last.get(side)
        if last is not None and (
            math.hypot(x - last[0], y - last[1]) < self.min_move_m and abs(yaw - last[2]) < 0.02
        ):
            return
        self._last[side] = (x, y, yaw)
        self.steps.append((x, y, yaw, side))
