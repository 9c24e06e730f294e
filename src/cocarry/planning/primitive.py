"""The five motion primitives of Section III.A and the template components each one uses."""

from __future__ import annotations

from enum import StrEnum


class Primitive(StrEnum):
    """Motion primitives. There is deliberately no diagonal Walk/Side."""

    STOP = "stop"
    WALK = "walk"  # forward or backward
    SIDE = "side"  # sideways
    TURN = "turn"  # on the spot, about the middle of the robot's hands (III.B)
    WALK_TURN = "walk_turn"  # turn while walking

    @property
    def active_components(self) -> tuple[bool, bool, bool]:
        """Which of (frontal, lateral, angular) the template V of this primitive may use."""
        return _ACTIVE[self]

    def project(self, template: tuple[float, float, float]) -> tuple[float, float, float]:
        """Zero the components of ``template`` this primitive does not use."""
        f, lat, w = _ACTIVE[self]
        return (template[0] if f else 0.0, template[1] if lat else 0.0, template[2] if w else 0.0)


_ACTIVE: dict[Primitive, tuple[bool, bool, bool]] = {
    Primitive.STOP: (False, False, False),
    Primitive.WALK: (True, False, False),
    Primitive.SIDE: (False, True, False),
    Primitive.TURN: (False, False, True),
    Primitive.WALK_TURN: (True, False, True),
}
