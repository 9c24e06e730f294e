"""The proactive follower whose Turn rotates about an estimated centre (beyond the paper).

Everything is the paper's follower (III.C) except two things. The integration of Turn and
Walk/Turn: the template V gains the lateral component ``-w d`` that makes Xd turn about the
point d ahead of X on the table's axis, d estimated online (:class:`RotationCentreEstimator`).
And the haptic cues are read from the velocity of that point rather than of X. With d = 0 it
is the paper's follower exactly.
"""

from __future__ import annotations

import math

import numpy as np

from cocarry.planning.planner import PlannerObservation, PlannerOutput
from cocarry.planning.planner_parameters import FollowerParameters, TemplateParameters
from cocarry.planning.primitive import Primitive
from cocarry.planning.proactive_follower import ProactiveFollower
from cocarry.planning.rotation_centre_estimator import (
    RotationCentreEstimator,
    RotationCentreParameters,
)

_TURNING = (Primitive.TURN, Primitive.WALK_TURN)


class CentredProactiveFollower(ProactiveFollower):
    """:class:`ProactiveFollower` turning about an estimated centre.

    Args:
        template: Filter (11) and default V.
        follower: Thresholds of III.C.
        centre: The estimator's parameters.
        period_s: Control period [s].
    """

    name = "proactive"

    def __init__(
        self,
        template: TemplateParameters,
        follower: FollowerParameters,
        centre: RotationCentreParameters,
        period_s: float,
    ) -> None:
        super().__init__(template, follower, period_s)
        self.centre = RotationCentreEstimator(centre, period_s)

    def step(self, observation: PlannerObservation) -> PlannerOutput:
        yaw = float(observation.position[3])
        w = float(observation.velocity[3])
        fx, fy = float(observation.force[0]), float(observation.force[1])
        d = self.centre.update(-math.sin(yaw) * fx + math.cos(yaw) * fy, w)
        # The cues are read at the centre: a turn about it shows no sideways motion there, so
        # it is read as a turn, not as a side step (at d = 0 the paper's cues exactly).
        shift = w * d
        velocity = observation.velocity.copy()
        velocity[0] -= math.sin(yaw) * shift
        velocity[1] += math.cos(yaw) * shift
        self.decide(
            PlannerObservation(
                observation.time_s,
                observation.position,
                velocity,
                observation.force,
                observation.joystick,
            )
        )
        f, lat, angular = self.template
        if self.fsm.current in _TURNING:
            # A rigid turn at rate w about the point d ahead: X moves sideways at -w d.
            lat = lat - angular * d
        sample = self.trajectory.step((f, lat, angular))
        return PlannerOutput(sample, self.fsm.current, np.array((f, lat, angular)))

    def telemetry(self) -> dict[str, float | str]:
        out = super().telemetry()
        out["rotation_centre_m"] = self.centre.offset_m
        return out
