"""A planned footstep."""

from __future__ import annotations

from dataclasses import dataclass

from cocarry.walking.support_phase import FootSide


@dataclass(frozen=True)
class Footstep:
    """A foot landing in the world frame.

    Attributes:
        side: Which foot lands.
        x: Position of the foot centre in [m], world frame.
        y: Position of the foot centre in [m], world frame.
        yaw: Orientation of the foot in [rad], world frame.
        landing_time_s: Time of the touchdown in [s], on the generator's clock.
        frozen: True once the landing can no longer change.
        closing: True for the step that closes a stop, beside the other foot.
    """

    side: FootSide
    x: float
    y: float
    yaw: float
    landing_time_s: float
    frozen: bool = False
    closing: bool = False
