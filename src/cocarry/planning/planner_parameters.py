"""Parameters of the planners, one frozen set per component."""

from __future__ import annotations

from dataclasses import dataclass

from cocarry.errors import InvalidParameter
from cocarry.parameters import Parameters, param


@dataclass(frozen=True)
class TemplateParameters(Parameters):
    """The smoothing of V (11) and the default templates set on a transition (III.C)."""

    rise_time_s: float = param(
        0.6, "s", "10-90 % rise time of the filter (11) on a step of V", gt=0.01, le=20.0
    )
    walk_speed: float = param(
        0.3, "m/s", "default |frontal| V of Walk and Walk/Turn", gt=0.0, le=1.5
    )
    side_speed: float = param(0.2, "m/s", "default |lateral| V of Side", gt=0.0, le=1.0)
    turn_rate: float = param(
        0.3, "rad/s", "default |angular| V of Turn and Walk/Turn", gt=0.0, le=2.0
    )
    max_walk_speed: float = param(1.0, "m/s", "saturation of |frontal| V", gt=0.0, le=2.0)
    max_side_speed: float = param(0.5, "m/s", "saturation of |lateral| V", gt=0.0, le=1.5)
    max_turn_rate: float = param(1.0, "rad/s", "saturation of |angular| V", gt=0.0, le=3.0)

    def validate(self) -> None:
        for name, value, limit in (
            ("walk_speed", self.walk_speed, self.max_walk_speed),
            ("side_speed", self.side_speed, self.max_side_speed),
            ("turn_rate", self.turn_rate, self.max_turn_rate),
        ):
            if value > limit:
                raise InvalidParameter(name, value, f"<= its saturation {limit}")

    def saturate(self, template: tuple[float, float, float]) -> tuple[float, float, float]:
        """Clamp V component-wise to the saturation limits."""
        limits = (self.max_walk_speed, self.max_side_speed, self.max_turn_rate)
        return tuple(max(-lim, min(lim, v)) for v, lim in zip(template, limits, strict=True))  # type: ignore[return-value]


@dataclass(frozen=True)
class FollowerParameters(Parameters):
    """Thresholds of the proactive follower's reactive sequencing (III.C).

    Velocities are the object's measured velocity dX in the local frame (frontal, lateral,
    angular); forces are the measured F in the same frame. Motion thresholds trigger a
    primitive; lower rest thresholds (hysteresis) end it. Force thresholds are higher so that a
    slowly growing push still triggers a primitive.
    """

    motion_velocity: tuple[float, float, float] = param(
        (0.08, 0.06, 0.15), "m/s, m/s, rad/s", "velocity that starts a motion", gt=0.0, length=3
    )
    rest_velocity: tuple[float, float, float] = param(
        (0.04, 0.04, 0.04),
        "m/s, m/s, rad/s",
        "velocity below which a motion ends",
        gt=0.0,
        length=3,
    )
    rest_fraction: float = param(
        0.4,
        "-",
        "a motion also ends when the partner slows the object below this fraction of V",
        ge=0.0,
        lt=1.0,
    )
    motion_force: tuple[float, float, float] = param(
        (30.0, 30.0, 20.0), "N, N, N.m", "force that starts a motion", gt=0.0, length=3
    )
    self_transition_period_s: float = param(
        1.0, "s", "period of the self-transitions that update V", gt=0.0, le=10.0
    )
    min_dwell_s: float = param(
        0.3, "s", "time in a primitive before another transition is considered", ge=0.0, le=5.0
    )

    def validate(self) -> None:
        for i, axis in enumerate(("frontal", "lateral", "angular")):
            if self.rest_velocity[i] >= self.motion_velocity[i]:
                raise InvalidParameter(
                    f"rest_velocity[{i}]",
                    self.rest_velocity[i],
                    f"< motion_velocity[{i}] = {self.motion_velocity[i]} ({axis} hysteresis)",
                )


@dataclass(frozen=True)
class LeaderParameters(Parameters):
    """The joystick leader (Section IV): constant amplitudes, set by the operator's d-pad."""

    walk_speed: float = param(
        0.3, "m/s", "|frontal| V while Walk or Walk/Turn is held", gt=0.0, le=1.5
    )
    side_speed: float = param(0.2, "m/s", "|lateral| V while Side is held", gt=0.0, le=1.0)
    turn_rate: float = param(
        0.3, "rad/s", "|angular| V while Turn or Walk/Turn is held", gt=0.0, le=2.0
    )
    transit_dwell_s: float = param(
        0.5,
        "s",
        "time spent in an intermediate primitive (e.g. Stop between Walk and Side)",
        ge=0.0,
        le=5.0,
    )
