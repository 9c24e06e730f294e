"""The proactive follower whose Turn rotates about an estimated centre (beyond the paper).

Everything is the paper's follower (III.C) except three things.

1. The integration of Turn and Walk/Turn: the template V gains the lateral component ``-w d``
   that makes Xd turn about the point d ahead of X on the table's axis, d estimated online
   (:class:`RotationCentreEstimator`).
2. The haptic cues are read from the motion of that point rather than of X.
3. The cues read the pose the partner has imposed as well as the velocity. A slow turn
   (a pivot about the partner's grasp, a wide curve) stays under the paper's yaw-rate
   threshold, and the follower would hold the heading against it for the whole turn. The
   heading X has turned away from Xd, ``e = yaw - yaw_d``, is what the partner has turned
   that the plan has not; read as a rate over ``heading_lag_s``, it is added to the yaw rate
   of the cues and of the self-transitions' V:

       w_cue = w + e / heading_lag_s,

   and likewise the sideways offset ``s`` of the centre from Xd's over ``lateral_lag_s``:
   ``v_lat_cue = v_lat + s / lateral_lag_s``. When the plan follows the partner, e and s stay
   near 0 and the cues are the paper's.

With the paper's centre (d = 0) and no offsets it is the paper's follower exactly.
"""

from __future__ import annotations

import math

import numpy as np

from cocarry.angles import wrap_angle
from cocarry.planning.adaptive_parameters import IntentionEstimatorParameters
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
        lever_m: Distance from X to the partner's grasp [m] (bounds the centre; the lever
            of the intention filter); None: ``centre.max_offset_m`` and a 1.2 m lever.
        intention: The partner model of the centre's intention filter (None: defaults).
        name: The name it reports (``proactive`` when the paper's follower was asked for
            with ``planner.rotation_centre.mode = "estimated"``).
    """

    name = "centred"

    def __init__(
        self,
        template: TemplateParameters,
        follower: FollowerParameters,
        centre: RotationCentreParameters,
        period_s: float,
        name: str = "centred",
        lever_m: float | None = None,
        intention: IntentionEstimatorParameters | None = None,
    ) -> None:
        super().__init__(template, follower, period_s)
        self.name = name
        self.centre_params = centre
        self.centre = RotationCentreEstimator(centre, period_s, lever_m, intention)
        self.heading_lag_rad = 0.0
        self.lateral_lag_m = 0.0
        self.frontal_lag_m = 0.0

    def step(self, observation: PlannerObservation) -> PlannerOutput:
        yaw = float(observation.position[3])
        c, s = math.cos(yaw), math.sin(yaw)
        w = float(observation.velocity[3])
        fx, fy = float(observation.force[0]), float(observation.force[1])
        vx, vy = float(observation.velocity[0]), float(observation.velocity[1])
        d = self.centre.update(
            (c * vx + s * vy, -s * vx + c * vy, w),
            (c * fx + s * fy, -s * fx + c * fy, float(observation.force[3])),
        )
        desired = self.trajectory.sample.position
        p = self.centre_params
        # What the partner has turned and shifted that the plan has not.
        self.heading_lag_rad = wrap_angle(yaw - float(desired[3]))
        yaw_d = float(desired[3])
        ex = float(observation.position[0]) - float(desired[0])
        ey = float(observation.position[1]) - float(desired[1])
        self.frontal_lag_m = c * ex + s * ey
        cx = float(observation.position[0]) + c * d - (float(desired[0]) + math.cos(yaw_d) * d)
        cy = float(observation.position[1]) + s * d - (float(desired[1]) + math.sin(yaw_d) * d)
        self.lateral_lag_m = -s * cx + c * cy
        # A lag time of 0 turns its cue off (the estimated centre alone).
        w_cue = w + (self.heading_lag_rad / p.heading_lag_s if p.heading_lag_s > 0.0 else 0.0)
        # The cues are read at the centre: a turn about it shows no sideways motion there, so
        # it is read as a turn, not as a side step (at d = 0 the paper's cues exactly).
        lateral = w * d + (self.lateral_lag_m / p.lateral_lag_s if p.lateral_lag_s > 0.0 else 0.0)
        velocity = observation.velocity.copy()
        velocity[0] -= s * lateral
        velocity[1] += c * lateral
        velocity[3] = w_cue
        self.decide(
            PlannerObservation(
                observation.time_s,
                observation.position,
                velocity,
                observation.force,
                observation.joystick,
            )
        )
        current = self.fsm.current
        if (
            self.fsm.last_transition_s == observation.time_s
            and self.fsm.time_in_state(observation.time_s) > 0.0
            and current.active_components[0]
            and self.template[0] != 0.0
            and p.frontal_lag_s > 0.0
        ):
            # A self-transition: V also closes the frontal offset the plan has left behind,
            # never reversing the walk.
            f = self.template[0] + self.frontal_lag_m / p.frontal_lag_s
            f = math.copysign(max(0.0, f * math.copysign(1.0, self.template[0])), self.template[0])
            new = (f, self.template[1], self.template[2])
            self.template = self.template_params.saturate(current.project(new))
            self._template_array = np.array(self.template)
        f, lat, angular = self.template
        if self.fsm.current in _TURNING:
            # A rigid turn at rate w about the point d ahead: X moves sideways at -w d.
            lat = lat - angular * d
        sample = self.trajectory.step((f, lat, angular))
        return PlannerOutput(sample, self.fsm.current, np.array((f, lat, angular)))

    def telemetry(self) -> dict[str, float | str]:
        out = super().telemetry()
        out["rotation_centre_m"] = self.centre.offset_m
        out["heading_lag_rad"] = self.heading_lag_rad
        out["lateral_lag_m"] = self.lateral_lag_m
        return out
