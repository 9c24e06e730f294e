"""A door: a named gap between walls, used for drawing and for checks of the scenario."""

from __future__ import annotations

from dataclasses import dataclass

from cocarry.parameters import Parameters, param


@dataclass(frozen=True)
class Door(Parameters):
    """A doorway of ``width`` centred on ``center``, in a wall running along ``wall_angle_deg``."""

    name: str = param("door", "-", "label")
    center: tuple[float, float] = param((0.0, 0.0), "m", "middle of the opening (x, y)", length=2)
    width: float = param(1.0, "m", "clear width of the opening", gt=0.0, le=20.0)
    wall_angle_deg: float = param(
        90.0, "deg", "direction of the wall the door is in", ge=-360.0, le=360.0
    )
