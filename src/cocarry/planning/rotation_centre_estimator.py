"""Where along the table the dyad turns, estimated online from motion and force (beyond the paper).

The paper turns about the middle of the robot's hands (III.B) and leaves "choose the centre of
rotation dynamically" for later. When the partner swings the table, the point that stays
still is somewhere on the table's axis: at X if the partner pivots the table about the robot,
at the middle if both turn, at the partner's grasp if the robot walks around a partner who
turns on the spot. While the dyad turns (from the motion: the yaw rate) about the wrong
centre, the partner drags the robot's end sideways and the robot, holding it, feels a
lateral force that does not go away (from the force). Turning at rate w about the point d
ahead of X moves X sideways at ``-w d``; a partner who wants that pulls X that way, so the
robot's force on the object points along ``+w d``.

Two estimators (``method``):

- ``intention``: from the partner's intended motion rather than the object's.
  The Kalman filter of the adaptive follower (:class:`IntentionVelocityEstimator`) reads the
  partner's intended velocity of X, ``(v_f, v_lat, w)``, from the force through the
  partner's nominal impedance and from the motion; the point ``d`` ahead of X that the
  partner means to keep still satisfies ``v_lat = -w d``. Its least-squares value over a
  fading window of ``memory_s``,

      d = - sum(w v_lat) / sum(w^2)   over the ticks with |w| >= min_yaw_rate,  d in [0, L],

  is a ratio of the partner's own intended velocities: what the robot itself turns (which
  moves X, and so the lateral force) enters both only as far as the partner disagrees with
  it, so the estimate does not feed on the robot's own rotation. L is the lever between the
  two grasps (the centre lies on the table).
- ``lateral_force`` (the default, the first version): follows the lateral force in the
  direction of the turn, ``dd/dt = gain * F_lateral * sign(w)``, until it averages zero.
  Stable on a partner whose only lateral force is the centre's error, it runs away once the
  follower turns on its own (a heading lag, a walk read in a turn also make lateral force).
  On the population's train split it still does better than ``intention``, whose nominal
  partner model differs from each drawn partner's and reads turns about X as turns about
  points up to the far grasp (docs/results.md, issue 14, session 5).

Both forget slowly (``forget_s``) when the dyad does not turn.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from cocarry.parameters import Parameters, param
from cocarry.planning.adaptive_parameters import IntentionEstimatorParameters
from cocarry.planning.intention_velocity_estimator import IntentionVelocityEstimator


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
    method: str = param(
        "lateral_force",
        "-",
        "lateral_force: d follows the lateral force (chosen on the train split; runs away "
        "once the follower turns on its own); intention: least squares of v_lat = -w d on "
        "the partner's intended velocity (the adaptive follower's Kalman filter)",
        choices=["intention", "lateral_force"],
    )
    memory_s: float = param(
        1.5, "s", "intention: time constant of the fading window of the least squares", gt=0.0
    )
    gain: float = param(
        0.08,
        "m/(N.s)",
        "lateral_force: speed of the estimate per newton of lateral force",
        gt=0.0,
        le=10.0,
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
    """Online estimate of the centre's distance d ahead of X on the table's axis.

    Args:
        params: Method, gates, bounds.
        period_s: Control period [s].
        lever_m: Distance from X to the partner's grasp [m]; d stays within
            ``[0, min(max_offset_m, lever_m)]`` (None: ``max_offset_m`` alone).
        intention: The partner model of the ``intention`` method's Kalman filter (the
            adaptive follower's, ``planner.adaptive.estimator``); default: its defaults.
    """

    def __init__(
        self,
        params: RotationCentreParameters,
        period_s: float,
        lever_m: float | None = None,
        intention: IntentionEstimatorParameters | None = None,
    ) -> None:
        self.params = params
        self.period_s = period_s
        self._forget = math.exp(-period_s / params.forget_s)
        self._fade = math.exp(-period_s / params.memory_s)
        self.bound_m = params.max_offset_m if lever_m is None else min(params.max_offset_m, lever_m)
        self.intention = IntentionVelocityEstimator(
            intention or IntentionEstimatorParameters(), period_s, lever_m or 1.2
        )
        # A window holds the centre once it has seen a turn at min_yaw_rate for memory_s / 4.
        self._enough = 0.25 * params.min_yaw_rate**2 * params.memory_s
        self.offset_m = 0.0
        self.reset()

    def reset(self) -> None:
        self.offset_m = 0.0
        self._sum_wv = 0.0
        self._sum_ww = 0.0
        self.intention.reset()

    def update(
        self,
        velocity_local: tuple[float, float, float],
        force_local: tuple[float, float, float],
    ) -> float:
        """Add one sample; return d [m], in [0, bound_m].

        Args:
            velocity_local: dX as (frontal, lateral, angular), the robot's frame.
            force_local: The robot's force on the object (frontal, lateral, torque).
        """
        p = self.params
        if p.method == "lateral_force":
            yaw_rate, lateral_force = velocity_local[2], force_local[1]
            if abs(yaw_rate) >= p.min_yaw_rate:
                step = p.gain * lateral_force * math.copysign(1.0, yaw_rate) * self.period_s
                self.offset_m = min(self.bound_m, max(0.0, self.offset_m + step))
            else:
                self.offset_m *= self._forget
            return self.offset_m
        _, v_lat, w = self.intention.step(velocity_local, force_local).velocity
        dt = self.period_s
        self._sum_wv *= self._fade
        self._sum_ww *= self._fade
        if abs(w) >= p.min_yaw_rate:
            # v_lat = -w d, least squares over the fading window.
            self._sum_wv += w * v_lat * dt
            self._sum_ww += w * w * dt
        if self._sum_ww >= self._enough:
            self.offset_m = min(self.bound_m, max(0.0, -self._sum_wv / self._sum_ww))
        else:
            self.offset_m *= self._forget
        return self.offset_m
