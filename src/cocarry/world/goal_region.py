"""The region the table must reach for the run to succeed."""

from __future__ import annotations

from dataclasses import dataclass

from cocarry.errors import InvalidParameter
from cocarry.parameters import Parameters, param


@dataclass(frozen=True)
class GoalRegion(Parameters):
    """An axis-aligned box; the goal is reached when the whole table lies inside it."""

    min_corner: tuple[float, float] = param((-1e3, -1e3), "m", "lower-left (x, y)", length=2)
    max_corner: tuple[float, float] = param((1e3, 1e3), "m", "upper-right (x, y)", length=2)

    def validate(self) -> None:
        if not (
            self.min_corner[0] < self.max_corner[0] and self.min_corner[1] < self.max_corner[1]
        ):
            raise InvalidParameter(
                "max_corner",
                list(self.max_corner),
                f"> min_corner {list(self.min_corner)} on x and y",
            )
