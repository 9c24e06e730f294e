"""A straight wall segment with a thickness."""

from __future__ import annotations

import math
from dataclasses import dataclass

from cocarry.errors import InvalidParameter
from cocarry.parameters import Parameters, param


@dataclass(frozen=True)
class Wall(Parameters):
    """A wall from ``start`` to ``end`` (world, [m]) of the given thickness."""

    start: tuple[float, float] = param((0.0, 0.0), "m", "one end (x, y)", length=2)
    end: tuple[float, float] = param((1.0, 0.0), "m", "other end (x, y)", length=2)
    thickness: float = param(0.1, "m", "thickness", gt=0.0, le=5.0)

    def validate(self) -> None:
        if self.length < 1e-6:
            raise InvalidParameter("end", list(self.end), "a point distinct from start")

    @property
    def length(self) -> float:
        return math.hypot(self.end[0] - self.start[0], self.end[1] - self.start[1])

    @property
    def center(self) -> tuple[float, float]:
        return (0.5 * (self.start[0] + self.end[0]), 0.5 * (self.start[1] + self.end[1]))

    @property
    def angle(self) -> float:
        return math.atan2(self.end[1] - self.start[1], self.end[0] - self.start[0])
