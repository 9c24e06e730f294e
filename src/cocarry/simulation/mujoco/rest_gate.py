"""Standing still when there is nothing to follow: the regulator's integral alone must not walk.

The body-follows-hands regulator adds a lateral integral term to its output and clears it only
while the generator stands with every error inside its dead-zone. But the generator stands
only once every reference is below its standing threshold (1 mm/s), and the integral is part
of the reference: once the integral holds a few mm/s, the robot steps in place for ever, even
when the partner stopped long ago and the body is where it should be (measured on both
backends: the generator never stood again after its first step in any shipped scenario). On the
humanoid every step shakes the table, the wrist force reads a cue, and the robot fell in the
final stop of four scenarios.

:class:`RestGate` is the host's way of calling the regulator: when the planned motion is at
rest (the feed-forward, the planner's dXd, below the standing threshold on every axis) and the
body is inside every dead-zone, the reference is zero and the integral is cleared, as it would
be once standing. Anything else passes the regulator's output unchanged.
"""

from __future__ import annotations

from cocarry.errors import InvalidParameter
from cocarry.walking.body_regulator import BodyFollowsHandsRegulator


class RestGate:
    """Zero reference when the plan is at rest and the body within the regulator's dead-zones.

    Args:
        standing_threshold: The generator's standing threshold [m/s, rad/s]: a feed-forward
            below it on every axis is at rest.
    """

    def __init__(self, standing_threshold: float) -> None:
        if not standing_threshold > 0.0:
            raise InvalidParameter("standing_threshold", standing_threshold, "> 0")
        self.standing_threshold = float(standing_threshold)
        #: Ticks at which the gate held the reference at zero (telemetry).
        self.closed_ticks = 0

    def at_rest(
        self,
        regulator: BodyFollowsHandsRegulator,
        feedforward: tuple[float, float, float] | None,
    ) -> bool:
        """True when the plan is at rest and the regulator's last errors are in its dead-zones."""
        if feedforward is None or max(abs(v) for v in feedforward) >= self.standing_threshold:
            return False
        p = regulator.params
        ex, ey, eyaw = regulator.error_local
        return (
            abs(ex) <= p.dead_zone_x_m
            and abs(ey) <= p.dead_zone_y_m
            and (abs(eyaw) <= p.dead_zone_yaw_rad)
        )

    def apply(
        self,
        regulator: BodyFollowsHandsRegulator,
        reference: tuple[float, float, float],
        feedforward: tuple[float, float, float] | None,
    ) -> tuple[float, float, float]:
        """The reference to send to the generator, after the regulator's :meth:`step`.

        Args:
            regulator: The regulator just stepped (its errors are this tick's).
            reference: Its output.
            feedforward: The feed-forward it was given (world frame, as passed to its step).
        """
        if not self.at_rest(regulator, feedforward):
            return reference
        regulator.reset()
        self.closed_ticks += 1
        return (0.0, 0.0, 0.0)
