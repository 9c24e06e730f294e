"""A Kalman filter of the partner's intended velocity, from the force and the object's motion.

Model (docs/control.md, "Adaptive follower"), per channel c in {frontal, grasp-lateral, yaw}:

- state ``s = (e, v)``: e the partner's intended pose minus the actual one, v its intended
  velocity;
- dynamics ``de/dt = v - u`` (u the measured velocity of that channel), ``dv/dt = w`` with
  ``w`` white, of std ``intention_acceleration`` (a random walk of the intended velocity);
- measurement ``y = k (e + d u) + b (v - u) + n``: the partner's pull through its nominal
  impedance (k, b), its spring acting on the pose it perceived a reaction delay d ago
  (``p(t - d) ~ p(t) - d u``), n white of std ``force_noise_n``.

The partner's wrench is read from the robot's: quasi-statically the two balance, so the
partner's frontal and lateral force are ``-F``, and its torque about its grasp, ``L`` ahead
of X, is ``-tau + L F_lat`` (the lateral force acts on the lever L). The lateral channel
lives at the partner's grasp, where the lateral motion and the rotation of X combine; the
intended lateral velocity at X is ``v_grasp - L w``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from cocarry.errors import InvalidParameter
from cocarry.planning.adaptive_parameters import IntentionEstimatorParameters


class _ScalarImpedanceKalman:
    """The two-state filter of one channel, on plain floats (it runs at control rate)."""

    def __init__(
        self,
        stiffness: float,
        damping: float,
        delay: float,
        noise: float,
        accel: float,
        dt: float,
    ):
        self.k, self.b, self.dt = stiffness, damping, dt
        self.kd = stiffness * delay
        self.r = noise * noise
        q = accel * accel
        # Q of a white acceleration over one period, on (e, v).
        self.q00, self.q01, self.q11 = q * dt**3 / 3.0, q * dt**2 / 2.0, q * dt
        self.reset()

    def reset(self) -> None:
        self.e = 0.0
        self.v = 0.0
        # At start the partner is assumed still, within a few cm and cm/s.
        self.p00, self.p01, self.p11 = 0.02**2, 0.0, 0.05**2

    def step(self, u: float, y: float | None) -> None:
        """One period; ``y`` None: no measurement this tick (prediction only)."""
        dt = self.dt
        # Predict: e += dt (v - u); v random walk.
        e = self.e + dt * (self.v - u)
        v = self.v
        p00 = self.p00 + 2.0 * dt * self.p01 + dt * dt * self.p11 + self.q00
        p01 = self.p01 + dt * self.p11 + self.q01
        p11 = self.p11 + self.q11
        if y is None:
            self.e, self.v = e, v
            self.p00, self.p01, self.p11 = p00, p01, p11
            return
        # Update with y - k d u = k e + b (v - u).
        k, b = self.k, self.b
        innovation = y - self.kd * u - (k * e + b * (v - u))
        ph0 = p00 * k + p01 * b
        ph1 = p01 * k + p11 * b
        s = k * ph0 + b * ph1 + self.r
        g0, g1 = ph0 / s, ph1 / s
        self.e = e + g0 * innovation
        self.v = v + g1 * innovation
        self.p00 = p00 - g0 * ph0
        self.p01 = p01 - g0 * ph1
        self.p11 = p11 - g1 * ph1

    @property
    def std_v(self) -> float:
        return math.sqrt(max(self.p11, 0.0))


@dataclass(slots=True)
class IntentionEstimate:
    """The estimate in the robot's local frame at X (frontal, lateral, angular).

    Attributes:
        velocity: Intended velocity of X [m/s, m/s, rad/s].
        pose_error: Intended pose of X minus the actual one [m, m, rad].
        velocity_std: One-sigma uncertainty of ``velocity``.
    """

    velocity: tuple[float, float, float]
    pose_error: tuple[float, float, float]
    velocity_std: tuple[float, float, float]


class IntentionVelocityEstimator:
    """Estimates the partner's intended velocity and pose of X from F and dX.

    Args:
        params: The nominal partner model.
        period_s: Control period [s].
        lever_m: Distance from X to the partner's grasp [m]: the carried object's length
            between the two grasps, which the robot holding it knows.
    """

    def __init__(
        self, params: IntentionEstimatorParameters, period_s: float, lever_m: float
    ) -> None:
        if not (lever_m > 0.0 and math.isfinite(lever_m)):
            raise InvalidParameter("lever_m", lever_m, "a finite distance > 0 in [m]")
        p = params
        self.params = p
        self.period_s = period_s
        self.lever_m = lever_m
        self._frontal = _ScalarImpedanceKalman(
            p.partner_stiffness, p.partner_damping, p.partner_delay_s, p.force_noise_n,
            p.intention_acceleration, period_s,
        )  # fmt: skip
        self._grasp_lateral = _ScalarImpedanceKalman(
            p.partner_stiffness, p.partner_damping, p.partner_delay_s, p.force_noise_n,
            p.intention_acceleration, period_s,
        )  # fmt: skip
        # (A5') the yaw channel reads -tau + L F_lat: the lateral force's noise comes with it,
        # through the lever.
        yaw_noise = (
            math.hypot(p.torque_noise_nm, lever_m * p.force_noise_n)
            if p.lever_noise
            else p.torque_noise_nm
        )
        self._yaw = _ScalarImpedanceKalman(
            p.partner_stiffness_yaw,
            p.partner_damping_yaw,
            p.partner_delay_s,
            yaw_noise,
            p.intention_angular_acceleration,
            period_s,
        )
        self.estimate = IntentionEstimate((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
        self._last_horizontal: tuple[float, float] | None = None

    def reset(self) -> None:
        for channel in (self._frontal, self._grasp_lateral, self._yaw):
            channel.reset()
        self._last_horizontal = None
        self.estimate = IntentionEstimate((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))

    def step(
        self,
        velocity_local: tuple[float, float, float],
        force_local: tuple[float, float, float],
    ) -> IntentionEstimate:
        """One period.

        Args:
            velocity_local: dX as (frontal, lateral, angular) [m/s, m/s, rad/s].
            force_local: The robot's measured F as (frontal, lateral, torque) [N, N, N.m].
        """
        lever = self.lever_m
        vf, vl, w = velocity_local
        ff, fl, tau = force_local
        horizontal = (ff, fl)
        # (A7) a horizontal force equal bit for bit to the last tick's is a held value (a
        # supervisor bridging a fault), not a measurement: predict only.
        held = self.params.skip_repeated_force and horizontal == self._last_horizontal
        self._last_horizontal = horizontal
        self._frontal.step(vf, None if held else -ff)
        self._grasp_lateral.step(vl + lever * w, None if held else -fl)
        self._yaw.step(w, None if held else -tau + lever * fl)
        f, g, y = self._frontal, self._grasp_lateral, self._yaw
        self.estimate = IntentionEstimate(
            (f.v, g.v - lever * y.v, y.v),
            (f.e, g.e - lever * y.e, y.e),
            (f.std_v, math.hypot(g.std_v, lever * y.std_v), y.std_v),
        )
        return self.estimate


__all__ = ["IntentionEstimate", "IntentionVelocityEstimator"]
