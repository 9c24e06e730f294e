"""Parameters of the gait-force filter."""

from __future__ import annotations

from dataclasses import dataclass

from cocarry.parameters import Parameters, param


@dataclass(frozen=True)
class GaitForceParameters(Parameters):
    """Notches at the walking robot's step frequencies on the force its planner reads.

    Off by default: the planners then read the raw measured force, as in the paper.
    """

    enabled: bool = param(
        False, "-", "filter the gait's own dynamics out of F before the planner's cues"
    )
    step_period_s: float = param(
        0.8, "s", "duration of one step of the walking robot (double support included)", gt=0.1
    )
    harmonics: tuple[float, ...] = param(
        (0.5, 1.0),
        "-",
        "notched frequencies, as multiples of the step frequency (0.5: the left-right sway "
        "of a two-step gait cycle; 1: each step)",
        gt=0.0,
    )
    quality: float = param(
        0.7, "-", "quality factor of each notch (lower: wider, more lag)", gt=0.1, le=50.0
    )
