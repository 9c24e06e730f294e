"""One segment of a partner's scripted intention."""

from __future__ import annotations

from dataclasses import dataclass

from cocarry.parameters import Parameters, param
from cocarry.planning.primitive import Primitive


@dataclass(frozen=True)
class IntentionSegment(Parameters):
    """Over ``duration_s``, the intended velocity of X moves smoothly (minimum jerk, over
    ``ramp_s``) from its previous value to ``velocity`` and is then held.

    The velocity is free: curves (frontal and angular together), hesitations, speed changes
    are all expressible, not only the robot's primitives. ``label`` is the ground truth.
    """

    label: str = param("stop", "-", "ground-truth primitive", choices=[p.value for p in Primitive])
    duration_s: float = param(1.0, "s", "duration", gt=0.0, le=3600.0)
    velocity: tuple[float, float, float] = param(
        (0.0, 0.0, 0.0), "m/s, m/s, rad/s", "target (frontal, lateral, angular) of X", length=3
    )
    ramp_s: float = param(0.8, "s", "time to reach the target velocity", gt=0.0, le=60.0)
