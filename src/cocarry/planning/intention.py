"""The interface of a partner's true intended trajectory, as handed to the oracle follower."""

from __future__ import annotations

from typing import Protocol

from cocarry.planning.desired_trajectory import DesiredTrajectory
from cocarry.planning.primitive import Primitive


class IntendedTrajectory(Protocol):
    """A partner's intention expressed at X: the pose it wants the robot's hands to take."""

    def sample(self, time_s: float) -> DesiredTrajectory:
        """Intended (x, y, z, yaw) of X with its derivatives at ``time_s``."""
        ...

    def label(self, time_s: float) -> Primitive:
        """Ground-truth primitive the partner intends at ``time_s``."""
        ...
