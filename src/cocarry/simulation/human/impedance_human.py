"""The simulated human partner: an impedance towards its own intention, delayed and limited."""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Sequence

import numpy as np
from mypy_extensions import mypyc_attr
from numpy.typing import NDArray

from cocarry.control.axes import STANDARD_GRAVITY
from cocarry.planning.intention import IntendedTrajectory
from cocarry.planning.primitive import Primitive
from cocarry.scene.human_parameters import HumanParameters
from cocarry.scheme.role import Role
from cocarry.simulation.human.partner_model import GraspState, PartnerModel
from cocarry.simulation.noise_block import NoiseBlock

Vector = NDArray[np.float64]


# Compiled by mypyc (tools/build_compiled.py): subclasses elsewhere stay interpreted.
@mypyc_attr(allow_interpreted_subclasses=True)
class ImpedanceHuman(PartnerModel):
    """A partner that leads along a scripted intention, then follows when the robot leads.

    Leading: the intended pose of X (from the script) is mapped to the partner's grasp point
    ``table_length`` ahead along the intended heading; the partner pulls towards it through its
    impedance, feeding forward its share of the table inertia: the stiffness acts on the pose
    perceived one reaction delay ago, the damping (intrinsic to the arm) on the current
    velocity. Following: it anticipates the perceived velocity (extrapolated by
    ``anticipation_s``) with a compliant impedance. Forces are saturated and noisy.

    Args:
        params: Gains, delays, limits.
        intention: Intended trajectory of X while leading.
        table_length_m: Distance from X to the partner's grasp [m].
        table_mass_kg: Mass of the table [kg].
        period_s: Control period [s].
        rng: Random generator (explicit, for determinism).
    """

    def __init__(
        self,
        params: HumanParameters,
        intention: IntendedTrajectory,
        table_length_m: float,
        table_mass_kg: float,
        period_s: float,
        rng: np.random.Generator,
    ) -> None:
        self.params = params
        self.intention = intention
        self.length = table_length_m
        self.mass = table_mass_kg
        self.period_s = period_s
        self.rng = rng
        self._noise = NoiseBlock(rng, 3)
        self._delay = max(1, round(params.reaction_delay_s / period_s))
        self._perceived: deque[tuple[list[float], list[float]]] = deque(maxlen=self._delay + 1)
        self._leading = True
        self._role_seen = Role.FOLLOWER
        self._role_changed_at: float | None = None
        self._follow_target = [0.0, 0.0, 0.0, 0.0]
        self._height = math.nan
        self._desired: list[float] = [0.0, 0.0, 0.0, 0.0]
        # A following partner smooths what it perceives before extrapolating it.
        self._smoothing = -math.expm1(-period_s / params.perception_smoothing_s)
        self._velocity_estimate = [0.0, 0.0, 0.0, 0.0]
        self._trend_estimate = [0.0, 0.0, 0.0, 0.0]

    @property
    def leading(self) -> bool:
        return self._leading

    def intention_label(self, time_s: float) -> Primitive | None:
        return self.intention.label(time_s) if self._leading else None

    def _update_role(
        self, time_s: float, robot_role: Role, pose: list[float], velocity: list[float]
    ) -> None:
        if robot_role != self._role_seen:
            self._role_seen = robot_role
            self._role_changed_at = time_s
        if self._role_changed_at is not None and (
            time_s - self._role_changed_at >= self.params.role_switch_delay_s
        ):
            self._role_changed_at = None
            lead = self._role_seen != Role.LEADER
            if lead != self._leading:
                self._leading = lead
                self._follow_target = list(pose)
                self._velocity_estimate = list(velocity)
                self._trend_estimate = [0.0, 0.0, 0.0, 0.0]

    def _intended_grasp(self, time_s: float) -> tuple[list[float], list[float], list[float]]:
        """Intended pose, velocity and acceleration of the partner's grasp point."""
        d = self.intention.sample(time_s)
        x, y, _, yaw = d.position.tolist()
        vx, vy, _, w = d.velocity.tolist()
        ax, ay, _, dw = d.acceleration.tolist()
        c, s = math.cos(yaw), math.sin(yaw)
        length = self.length
        pose = [x + length * c, y + length * s, 0.0, yaw]
        vel = [vx - length * w * s, vy + length * w * c, 0.0, w]
        acc = [ax - length * (dw * s + w * w * c), ay + length * (dw * c - w * w * s), 0.0, dw]
        return pose, vel, acc

    def step(self, time_s: float, grasp: GraspState, robot_role: Role) -> Vector:
        return np.array(
            self.step_values(time_s, grasp.pose.tolist(), grasp.velocity.tolist(), robot_role)
        )

    def step_values(
        self,
        time_s: float,
        pose: Sequence[float],
        velocity: Sequence[float],
        robot_role: Role,
    ) -> list[float]:
        p = self.params
        # Plain lists: this runs at control rate on a handful of numbers. A host's lists are
        # kept as given (it makes new ones every tick and never changes them).
        pose_now: list[float] = pose if type(pose) is list else [float(v) for v in pose]
        vel_now: list[float] = velocity if type(velocity) is list else [float(v) for v in velocity]
        if math.isnan(self._height):
            self._height = pose_now[2]
        self._perceived.append((pose_now, vel_now))
        pose_seen, vel_seen = self._perceived[0]
        self._update_role(time_s, robot_role, pose_now, vel_now)
        grip = min(max((time_s - p.grasp_time_s) / p.grasp_ramp_s, 0.0), 1.0)
        if grip <= 0.0:
            return [0.0, 0.0, 0.0, 0.0]
        share = p.load_share * self.mass
        if self._leading:
            target, target_vel, target_acc = self._intended_grasp(time_s)
            k_xy, b_xy, k_yaw, b_yaw = p.stiffness_xy, p.damping_xy, p.stiffness_yaw, p.damping_yaw
            # The arm's viscosity is intrinsic (muscles, no delay); the position loop that
            # steers it towards the intention runs on what was perceived a delay ago.
            vel_damped = vel_now
            feedforward = (share * target_acc[0], share * target_acc[1])
        else:
            # Anticipate: extrapolate the perceived velocity by its (smoothed) trend.
            a, dt, ahead = self._smoothing, self.period_s, p.anticipation_s
            estimate, trend = self._velocity_estimate, self._trend_estimate
            target_vel = []
            for i in range(4):
                previous = estimate[i]
                estimate[i] = previous + a * (vel_seen[i] - previous)
                trend[i] += a * ((estimate[i] - previous) / dt - trend[i])
                target_vel.append(estimate[i] + ahead * trend[i])
                self._follow_target[i] += target_vel[i] * dt
            target = self._follow_target
            k_xy, b_xy = p.follower_stiffness_xy, p.follower_damping_xy
            k_yaw, b_yaw = p.follower_stiffness_yaw, p.follower_damping_yaw
            vel_damped = vel_seen
            # Being led, a person also resists a little, relative to the ground.
            feedforward = (-p.follower_drag * vel_seen[0], -p.follower_drag * vel_seen[1])
        self._desired = target
        fx = (
            k_xy * (target[0] - pose_seen[0])
            + b_xy * (target_vel[0] - vel_damped[0])
            + feedforward[0]
        )
        fy = (
            k_xy * (target[1] - pose_seen[1])
            + b_xy * (target_vel[1] - vel_damped[1])
            + feedforward[1]
        )
        norm = math.hypot(fx, fy)
        if norm > p.force_limit_n:
            fx, fy = fx * p.force_limit_n / norm, fy * p.force_limit_n / norm
        tau = k_yaw * (target[3] - pose_seen[3]) + b_yaw * (target_vel[3] - vel_damped[3])
        tau = max(-p.torque_limit_nm, min(p.torque_limit_nm, tau))
        # The vertical arm is intrinsic (no delay): it carries its share of the weight.
        fz = (
            share * STANDARD_GRAVITY
            + p.stiffness_z * (self._height - pose_now[2])
            - p.damping_z * vel_now[2]
        )
        nx, ny, nz = self._noise.row()
        sigma = p.force_noise_std_n
        return [
            grip * (fx + sigma * nx),
            grip * (fy + sigma * ny),
            grip * (fz + sigma * nz),
            grip * tau,
        ]

    def telemetry(self) -> dict[str, float | str]:
        return {
            "human_leading": float(self._leading),
            "human_target_x": float(self._desired[0]),
            "human_target_y": float(self._desired[1]),
        }
