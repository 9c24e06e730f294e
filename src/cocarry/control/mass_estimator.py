"""Start-up estimate of the object mass M from the measured vertical force (Section II.B)."""

from __future__ import annotations

import math

from cocarry.control.axes import STANDARD_GRAVITY
from cocarry.errors import CocarryError


class MassEstimator:
    """Averages the vertical force while the robot holds the object alone and at rest.

    The estimate is ``M = mean(F_z) / g``: F_z is the upward force the hands apply.
    """

    def __init__(self) -> None:
        self._sum = 0.0
        self._count = 0

    def add(self, vertical_force_n: float) -> None:
        """Add one sample of the vertical force in [N]; non-finite samples are skipped."""
        if math.isfinite(vertical_force_n):
            self._sum += vertical_force_n
            self._count += 1

    @property
    def samples(self) -> int:
        return self._count

    def estimate(self) -> float:
        """The mass in [kg].

        Raises:
            CocarryError: No valid sample, or a non-positive mean force (nothing is held).
        """
        if self._count == 0:
            raise CocarryError("mass estimation: no valid vertical force sample at start-up")
        mass = self._sum / self._count / STANDARD_GRAVITY
        if mass <= 0.0:
            raise CocarryError(
                f"mass estimation: mean vertical force {self._sum / self._count:.3f} N "
                "is not an upward load; is the object held?"
            )
        return mass
