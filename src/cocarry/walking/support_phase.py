"""Which feet carry the robot: the support phase, and the foot sides."""

from __future__ import annotations

from enum import StrEnum


class SupportPhase(StrEnum):
    """Support phase of the robot: both feet, or the named single support foot."""

    DOUBLE = "double"
    LEFT = "left"
    RIGHT = "right"


class FootSide(StrEnum):
    """A foot."""

    LEFT = "left"
    RIGHT = "right"

    @property
    def other(self) -> FootSide:
        """The opposite foot."""
        return FootSide.RIGHT if self is FootSide.LEFT else FootSide.LEFT

    @property
    def lateral_sign(self) -> float:
        """+1 for the left foot, -1 for the right foot (the y axis of the robot points left)."""
        return 1.0 if self is FootSide.LEFT else -1.0
