"""Where along the table the dyad turns, estimated online from motion and force (beyond the paper).

The paper turns about the middle of the robot's hands (III.B) and leaves "choose the centre of
rotation dynamically" for later. When the partner swings the table, the point that stays
still is somewhere on the table's axis: at X if the partner pivots the table about the robot,
at the middle if both turn, at the partner's grasp if the robot walks around a partner who
turns on the spot. While the dyad turns (from the motion: the yaw rate) about the wrong
centre, the partner drags the robot's end sideways and the robot, holding it, feels a
lateral force that does not go away (from the force). Turning at rate w about the point d
ahead of X moves X sideways at ``-w d``; a partner who wants that pulls X that way, so the
robot's force on the object points along ``+w d``. The estimate follows the lateral force
in the direction of the turn,

    dd/dt = gain * F_lateral * sign(w),    d in [0, max_offset],

until the lateral force averages zero, and forgets slowly when the dyad does not turn.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from cocarry.parameters import Parameters, param


@dataclass(frozen=True)
class RotationCentreParameters(Parameters):
    """The turn primitive's centre of rotation."""

    mode: str = param(
        "hands",
        "-",
        "hands: the paper's fixed centre (the middle of the robot's hands); estimated: the "
        "point of the table's axis that the interaction shows to stay still",
        choices=["hands", "estimated"],
    )
    gain: float = param(
        0.08, "m/(N.s)", "speed of the estimate per newton of lateral force", gt=0.0, le=10.0
    )
    min_yaw_rate: float = param(
        0.05, "rad/s", "slower turns carry no information on the centre", gt=0.0, le=2.0
    )
    forget_s: float = param(
        8.0, "s", "time constant with which d returns to 0 while the dyad does not turn", gt=0.0
    )
    max_offset_m: float = param(
        1.2, "m", "largest distance of the centre ahead of X (the table's length)", ge=0.0
    )
    heading_lag_s: float = param(
        2.0,
        "s",
        "centred follower: the heading X has turned away from Xd counts as a yaw rate of "
        "lag / heading_lag_s in its cues and its V (a slow turn the velocity cue misses); 0: off",
        ge=0.0,
        le=60.0,
    )
    frontal_lag_s: float = param(
        4.0,
        "s",
        "centred follower: on a self-transition of a walking primitive, V's frontal speed "
        "gains the frontal offset of X from Xd over frontal_lag_s (the paper keeps the "
        "offset, and its spring force, for the whole walk); 0: off",
        ge=0.0,
    )
    lateral_lag_s: float = param(
        60.0,
        "s",
        "centred follower: the sideways offset of the centre from Xd's counts as a lateral "
        "speed of offset / lateral_lag_s in its cues; 0: off",
        ge=0.0,
        le=60.0,
    )


class RotationCentreEstimator:
    """Adaptive estimate of the centre's distance d ahead of X on the table's axis.

    Args:
        params: Gain, gates, bounds.
        period_s: Control period [s].
    """

    def __init__(self, params: RotationCentreParameters, period_s: float) -> None:
        self.params = params
        self.period_s = period_s
        self._forget = math.exp(-period_s / params.forget_s)
        self.offset_m = 0.0

    def reset(self) -> None:
        self.offset_m = 0.0

    def update(self, lateral_force: float, yaw_rate: float) -> float:
        """Add one sample; return d [m], in [0, max_offset_m].

        Args:
            lateral_force: The robot's force on the object, lateral axis of its frame [N].
            yaw_rate: Yaw rate of X [rad/s].
        """
        p = self.params
        if abs(yaw_rate) >= p.min_yaw_rate:
            step = p.gain * lateral_force * math.copysign(1.0, yaw_rate) * self.period_s
            self.offset_m = min(p.max_offset_m, max(0.0, self.offset_m + step))
        else:
            self.offset_m *= self._forget
        return self.offset_m
