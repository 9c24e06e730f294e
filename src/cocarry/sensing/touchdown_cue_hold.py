"""The planner's cues held over the robot's own footfalls (beyond the paper).

A walking humanoid's wrist force jumps at every touchdown: the landing foot stops the body
abruptly, the hands, held on that body, jerk the object, and the wrists read tens of newtons
for about a tenth of a second (MuJoCo TALOS: -68 N then +40 N within 0.15 s of a heel strike
in two_doors, seed 1). Through the sensor's low-pass and the admittance law (3) the jerk
reaches the velocity dX a follower reads its cues on: a walk looked like a stop for a tick
and the paper's follower switched to Stop in the middle of the partner's walk (measured).
The robot knows when its own foot lands (its sole force sensors), unlike a step of the
partner, so during ``hold_s`` after each touchdown the planner reads the wrench and dX from
just before it. The admittance law keeps the raw F: only the cues are held, so the hands
stay compliant through the footfall.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from cocarry.errors import InvalidParameter

Vector = NDArray[np.float64]


class CueFilter(Protocol):
    """What ``CarryController.cue_filter`` calls once per tick."""

    def step(self, wrench: Vector, velocity: Vector) -> tuple[Vector, Vector]: ...


class TouchdownCueHold:
    """A cue filter (``CarryController.cue_filter``) that holds its input after touchdowns.

    Args:
        hold_s: How long the cues are held after a touchdown [s].
        period_s: The control period [s].
        inner: Optional cue filter applied first (e.g. the gait-force notches); its output
            is what is held.

    Raises:
        InvalidParameter: A non-positive hold or period.
    """

    def __init__(self, hold_s: float, period_s: float, inner: CueFilter | None = None) -> None:
        if not hold_s > 0.0:
            raise InvalidParameter("hold_s", hold_s, "> 0")
        if not period_s > 0.0:
            raise InvalidParameter("period_s", period_s, "> 0")
        self.hold_ticks = max(1, round(hold_s / period_s))
        self.inner = inner
        self._remaining = 0
        self._wrench: Vector | None = None
        self._velocity: Vector | None = None
        #: Ticks at which the cues were held (telemetry).
        self.held_ticks = 0

    @property
    def holding(self) -> bool:
        return self._remaining > 0

    def touchdown(self) -> None:
        """A foot has just landed: hold the cues from the next tick for ``hold_s``."""
        self._remaining = self.hold_ticks

    def step(self, wrench: Vector, velocity: Vector) -> tuple[Vector, Vector]:
        """The wrench and dX the planner reads this tick."""
        if self.inner is not None:
            # the inner filter runs every tick (its state stays continuous through a hold)
            wrench, velocity = self.inner.step(wrench, velocity)
        if self._remaining > 0 and self._wrench is not None and self._velocity is not None:
            self._remaining -= 1
            self.held_ticks += 1
            return self._wrench.copy(), self._velocity.copy()
        self._remaining = 0
        self._wrench = np.array(wrench, dtype=float)
        self._velocity = np.array(velocity, dtype=float)
        return wrench, velocity
