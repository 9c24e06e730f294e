"""What a host tells the supervisor about the robot's legs each tick."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True, slots=True)
class LegsStatus:
    """The robot's body and whether its walking works.

    Attributes:
        body_xy: The CoM (x, y) [m], world frame: the reach of the hands is measured from it.
        failed: The walking cannot follow (a failed or raising solver, a latched safe stop).
        hands_force_xy: A second estimate of the hands' horizontal force on the object (fx,
            fy) [N], world frame, independent of the wrist sensors: from the soles' force
            sensors and the robot's own motion (:mod:`cocarry.sensing.hands_force_from_soles`),
            at the tick of the force reading (its latency aside). None: the host has none
            (the dyad); the supervisor's cross-check (:class:`WrenchCrossCheck`) then stays
            off.
    """

    body_xy: tuple[float, float]
    failed: bool = False
    hands_force_xy: tuple[float, float] | None = None
