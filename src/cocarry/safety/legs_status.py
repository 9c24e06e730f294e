"""What a host tells the supervisor about the robot's legs each tick."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True, slots=True)
class LegsStatus:
    """The robot's body and whether its walking works.

    Attributes:
        body_xy: The CoM (x, y) [m], world frame: the reach of the hands is measured from it.
        failed: The walking cannot follow (a failed or raising solver, a latched safe stop).
    """

    body_xy: tuple[float, float]
    failed: bool = False
