"""One segment of a partner's scripted intention."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from cocarry.parameters import Parameters, param
from cocarry.planning.primitive import Primitive


@dataclass(frozen=True)
class IntentionSegment(Parameters):
    """Over ``duration_s``, the intended velocity of X moves smoothly (minimum jerk, over
    ``ramp_s``) from its previous value to ``velocity`` and is then held.

    The velocity is free: curves (frontal and angular together), hesitations, speed changes
    are all expressible, not only the robot's primitives. ``label`` is the ground truth.

    ``pivot_m`` (beyond the paper, optional): the partner turns about the point of the table's
    axis this far ahead of X (0: X itself, the paper's fixed centre; the table's middle; the
    partner's grasp at the table's length), and ``velocity`` is that point's: X's intended
    velocity is ``(frontal, lateral - angular * pivot_m, angular)``, a rigid turn about the
    pivot. It is written to a scenario file only when it is not 0, so files without it read
    and write as before.
    """

    label: str = param("stop", "-", "ground-truth primitive", choices=[p.value for p in Primitive])
    duration_s: float = param(1.0, "s", "duration", gt=0.0, le=3600.0)
    velocity: tuple[float, float, float] = param(
        (0.0, 0.0, 0.0),
        "m/s, m/s, rad/s",
        "target (frontal, lateral, angular) of X (of the pivot when pivot_m is set)",
        length=3,
    )
    ramp_s: float = param(0.8, "s", "time to reach the target velocity", gt=0.0, le=60.0)
    pivot_m: float = param(
        0.0,
        "m",
        "the point of the table's axis, this far ahead of X, about which the partner turns "
        "(0: X, the paper's centre)",
        ge=-5.0,
        le=5.0,
    )

    @property
    def x_velocity(self) -> tuple[float, float, float]:
        """The target velocity of X itself (frontal, lateral, angular)."""
        if self.pivot_m == 0.0:
            return self.velocity
        frontal, lateral, angular = self.velocity
        return (frontal, lateral - angular * self.pivot_m, angular)

    def to_dict(self) -> dict[str, Any]:
        out = super().to_dict()
        if self.pivot_m == 0.0:
            del out["pivot_m"]  # optional: absent from the files of every script without it
        return out
