"""Parameters of the walking pattern generator (Herdt, Perrin, Wieber, IROS 2010).

Robot dimensions default to HRP-2-like values: CoM height 0.8 m, feet 0.22 m x 0.14 m,
feet 0.2 m apart (centre to centre) when standing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from cocarry.errors import InvalidParameter
from cocarry.parameters import Parameters, param


def _is_multiple(value: float, period: float) -> bool:
    ratio = value / period
    return abs(ratio - round(ratio)) < 1e-9


@dataclass(frozen=True)
class WalkingParameters(Parameters):
    """Every constant of the walking MPC, its step timing, its feet and its limits."""

    # Timing of the MPC.
    sampling_period_s: float = param(0.1, "s", "MPC sampling period T", gt=0)
    horizon_samples: int = param(16, "-", "MPC horizon N, in samples", ge=2, le=100)
    # Linear inverted pendulum.
    com_height_m: float = param(0.8, "m", "constant CoM height above the ground", gt=0)
    gravity_m_s2: float = param(9.81, "m/s^2", "gravity acceleration", gt=0)
    # Cost weights.
    velocity_weight: float = param(1.0, "-", "weight of the CoM velocity tracking error", ge=0)
    mean_velocity_weight: float = param(
        100.0,
        "-",
        "weight of the error of the mean CoM velocity over the horizon (one stride), "
        "in steady walking",
        ge=0,
    )
    transient_mean_velocity_weight: float = param(
        10.0,
        "-",
        "weight of the same error while starting, stopping or standing",
        ge=0,
    )
    periodicity_weight: float = param(
        10.0,
        "-",
        "weight of the CoM velocity and acceleration at t_N differing from now, in steady walking",
        ge=0,
    )
    jerk_weight: float = param(1e-5, "-", "weight of the CoM jerk", gt=0)
    zmp_centring_weight: float = param(
        1e-6, "-", "weight of the ZMP distance to the centre of its support polygon", gt=0
    )
    # Step timing.
    step_duration_s: float = param(0.8, "s", "duration of one step, double support included", gt=0)
    double_support_duration_s: float = param(
        0.2, "s", "double support at the end of each step", gt=0
    )
    start_double_support_s: float = param(
        0.4, "s", "double support before the first lift-off when walking starts", gt=0
    )
    landing_freeze_s: float = param(
        0.1, "s", "the swing foot's landing is frozen this long before touchdown", ge=0
    )
    standing_threshold: float = param(
        1e-3, "m/s, rad/s", "references below this on every axis count as zero", gt=0
    )
    # Feet.
    foot_length_m: float = param(0.22, "m", "foot sole length (x in the foot frame)", gt=0)
    foot_width_m: float = param(0.14, "m", "foot sole width (y in the foot frame)", gt=0)
    feet_spacing_m: float = param(
        0.2, "m", "lateral distance between foot centres when standing", gt=0
    )
    zmp_margin_x_m: float = param(0.02, "m", "ZMP security margin along the foot length", ge=0)
    zmp_margin_y_m: float = param(0.02, "m", "ZMP security margin along the foot width", ge=0)
    stop_capture_half_extent_m: float = param(
        0.03,
        "m",
        "when the plan ends standing, the final capture point lies within this of the centre",
        gt=0,
    )
    # Kinematic polygon of a footstep in the frame of the previous foot (left foot relative
    # to the right one; mirrored in y for the right foot).
    step_forward_max_m: float = param(0.45, "m", "longest step forward", gt=0)
    step_backward_max_m: float = param(0.3, "m", "longest step backward", gt=0)
    step_lateral_min_m: float = param(0.18, "m", "narrowest lateral distance between feet", gt=0)
    step_lateral_max_m: float = param(0.55, "m", "widest lateral distance between feet", gt=0)
    step_corner_cut_m: float = param(
        0.1,
        "m",
        "the box's two outer corners are cut by this along each axis (the region is a "
        "hexagon: a long step forward or backward cannot also be a wide one)",
        ge=0,
    )
    # Foot orientation.
    max_relative_yaw_rad: float = param(0.45, "rad", "largest yaw between the two feet", gt=0)
    max_foot_yaw_rate_rad_s: float = param(
        1.5, "rad/s", "largest mean yaw rate of a swing foot", gt=0
    )
    hip_yaw_inward_max_rad: float = param(
        0.5236,
        "rad",
        "hip-yaw joint range, toe in (foot yaw towards the other foot, relative to the body "
        "yaw), the same for both legs; HRP-2: 30 deg",
        gt=0,
    )
    hip_yaw_outward_max_rad: float = param(
        0.7854,
        "rad",
        "hip-yaw joint range, toe out (foot yaw away from the other foot, relative to the body "
        "yaw); HRP-2: 45 deg",
        gt=0,
    )
    max_angular_acceleration_rad_s2: float = param(
        1.0, "rad/s^2", "largest rate of change of the yaw-rate reference", gt=0
    )
    first_swing_foot: str = param(
        "auto",
        "-",
        "the foot that swings first when walking starts; auto: the one on the side of the "
        "motion, or of the turn",
        choices=("auto", "left", "right"),
    )
    # Swing foot.
    swing_height_m: float = param(0.05, "m", "lift height of the swing foot", gt=0)
    # Reference velocity limits, robot frame.
    max_forward_velocity_m_s: float = param(0.5, "m/s", "largest forward reference", gt=0)
    max_backward_velocity_m_s: float = param(0.3, "m/s", "largest backward reference", gt=0)
    max_lateral_velocity_m_s: float = param(0.2, "m/s", "largest lateral reference", gt=0)
    max_angular_velocity_rad_s: float = param(0.5, "rad/s", "largest yaw-rate reference", gt=0)
    # Solver.
    qp_solver: str = param(
        "daqp", "-", "dense QP solver", choices=("daqp", "proxsuite", "quadprog")
    )
    qp_iteration_limit: int = param(1000, "-", "active-set iteration limit per solve", ge=1)
    recovery_slack_weight: float = param(
        1e4,
        "1/m^2",
        "when a sample's QP is infeasible even after its stop was deferred, it is solved again "
        "with its balance bounds soft (the ZMP polygons widened by up to the security margin, "
        "the capture point's bound at t_N), the widening costing this per m^2; 0: no "
        "recovery, the generator keeps its last plan and the legs stop (the behaviour before "
        "session 7)",
        ge=0,
    )

    def validate(self) -> None:
        T = self.sampling_period_s
        for key in ("step_duration_s", "double_support_duration_s", "start_double_support_s"):
            value = getattr(self, key)
            if not _is_multiple(value, T):
                raise InvalidParameter(key, value, f"a multiple of sampling_period_s = {T}")
        if not _is_multiple(self.landing_freeze_s, T):
            raise InvalidParameter(
                "landing_freeze_s", self.landing_freeze_s, f"a multiple of sampling_period_s = {T}"
            )
        if self.double_support_duration_s >= self.step_duration_s - T + 1e-12:
            raise InvalidParameter(
                "double_support_duration_s",
                self.double_support_duration_s,
                "shorter than step_duration_s minus one sample",
            )
        if self.landing_freeze_s > self.single_support_samples * T - T + 1e-12:
            raise InvalidParameter(
                "landing_freeze_s",
                self.landing_freeze_s,
                "shorter than the single support minus one sample",
            )
        if self.zmp_margin_x_m >= self.foot_length_m / 2:
            raise InvalidParameter("zmp_margin_x_m", self.zmp_margin_x_m, "< foot_length_m / 2")
        if self.zmp_margin_y_m >= self.foot_width_m / 2:
            raise InvalidParameter("zmp_margin_y_m", self.zmp_margin_y_m, "< foot_width_m / 2")
        if self.step_lateral_min_m < self.foot_width_m:
            raise InvalidParameter(
                "step_lateral_min_m", self.step_lateral_min_m, ">= foot_width_m (no collision)"
            )
        if not self.step_lateral_min_m <= self.feet_spacing_m <= self.step_lateral_max_m:
            raise InvalidParameter(
                "feet_spacing_m",
                self.feet_spacing_m,
                "between step_lateral_min_m and step_lateral_max_m",
            )
        if self.max_relative_yaw_rad >= math.pi / 2:
            raise InvalidParameter("max_relative_yaw_rad", self.max_relative_yaw_rad, "< pi/2")
        if self.step_corner_cut_m >= min(
            self.step_lateral_max_m - self.step_lateral_min_m,
            self.step_forward_max_m,
            self.step_backward_max_m,
        ):
            raise InvalidParameter(
                "step_corner_cut_m",
                self.step_corner_cut_m,
                "smaller than the box's lateral span and its forward and backward extents",
            )

    def velocity_limits(self) -> tuple[float, float, float, float]:
        """The reference velocity limits: forward, backward, lateral [m/s] and yaw rate
        [rad/s], each a magnitude (what a planner asking the legs must stay within)."""
        return (
            self.max_forward_velocity_m_s,
            self.max_backward_velocity_m_s,
            self.max_lateral_velocity_m_s,
            self.max_angular_velocity_rad_s,
        )

    def min_separation_m(self, relative_yaw_rad: float) -> float:
        """Lateral distance between the centres of two feet, along one foot's y axis, that
        keeps their soles apart when the other foot is turned by ``relative_yaw_rad``.

        The sole is a rectangle of half length a and half width b; turned by theta, it
        reaches b + a |sin theta| + b cos theta from its centre along the first foot's y
        axis (a separating axis), and the first foot reaches b.
        """
        a, b = self.foot_length_m / 2, self.foot_width_m / 2
        theta = abs(relative_yaw_rad)
        return b + a * math.sin(theta) + b * math.cos(theta)

    @property
    def step_samples(self) -> int:
        """Samples per step."""
        return round(self.step_duration_s / self.sampling_period_s)

    @property
    def double_support_samples(self) -> int:
        """Samples of double support at the end of each step."""
        return round(self.double_support_duration_s / self.sampling_period_s)

    @property
    def single_support_samples(self) -> int:
        """Samples of single support (the swing) per step."""
        return self.step_samples - self.double_support_samples

    @property
    def start_samples(self) -> int:
        """Samples of double support before the first lift-off."""
        return round(self.start_double_support_s / self.sampling_period_s)

    @property
    def freeze_samples(self) -> int:
        """Samples before touchdown during which the landing is frozen."""
        return round(self.landing_freeze_s / self.sampling_period_s)
