"""Limits of the reference velocity, logged when a saturation starts and when it stops."""

from __future__ import annotations

import logging
import math

from cocarry.walking.walking_parameters import WalkingParameters

logger = logging.getLogger("cocarry.walking.reference_saturation")

_AXES = ("vx", "vy", "wz")


class ReferenceSaturation:
    """Clamps (vx, vy, wz) in the robot frame to the walking limits.

    A non-finite component is a fault: the whole reference is replaced by zero (the robot
    stops) and the fault is logged when it starts and when it clears.

    A saturation episode is logged once when it starts and once when it ends; it ends after
    the reference has stayed within the limits for ``release_ticks`` calls, so a reference
    riding on a limit does not log every few ticks.

    The yaw-rate bound is the smaller of ``max_angular_velocity_rad_s`` and the rate the feet
    can follow, ``max_relative_yaw_rad`` per step. The yaw rate is also rate-limited
    (``max_angular_acceleration_rad_s2``, as the trunk's yaw acceleration limit of
    jrl-walkgen's ``OrientationsPreview``) when ``period_s`` is given: it moves towards the
    requested one by at most that acceleration times the period per call. This is the body's
    dynamics, not a fault, and is not logged.

    Args:
        params: Walking parameters (velocity limits).
        release_ticks: Calls within the limits that end a saturation episode.
        period_s: Time between calls [s]; None: no yaw-acceleration limit.
    """

    def __init__(
        self, params: WalkingParameters, release_ticks: int = 100, period_s: float | None = None
    ) -> None:
        self.release_ticks = release_ticks
        self._max_dw = (
            math.inf if period_s is None else params.max_angular_acceleration_rad_s2 * period_s
        )
        self._wz = 0.0
        self._within = [0, 0, 0]
        # The feet turn by at most the relative yaw bound per step: a faster body would leave
        # them behind (beyond the hip-yaw range).
        turn = min(
            params.max_angular_velocity_rad_s, params.max_relative_yaw_rad / params.step_duration_s
        )
        self.bounds = (
            (-params.max_backward_velocity_m_s, params.max_forward_velocity_m_s),
            (-params.max_lateral_velocity_m_s, params.max_lateral_velocity_m_s),
            (-turn, turn),
        )
        self.saturated = [False, False, False]
        self.non_finite = False

    def step(self, reference_local: tuple[float, float, float]) -> tuple[float, float, float]:
        """The reference within limits (vx [m/s], vy [m/s], wz [rad/s])."""
        vx, vy, wz = self._saturate(reference_local)
        # Yaw-acceleration limit: wz moves towards the request by at most max_dw per call.
        last, step = self._wz, self._max_dw
        if wz > last + step:
            wz = last + step
        elif wz < last - step:
            wz = last - step
        self._wz = wz
        return (vx, vy, wz)

    def _saturate(self, reference_local: tuple[float, float, float]) -> tuple[float, float, float]:
        if type(reference_local) is tuple and len(reference_local) == 3 and not any(self.saturated):
            # The usual tick: three finite numbers within the limits, nothing to log.
            vx, vy, wz = reference_local
            (x0, x1), (y0, y1), (w0, w1) = self.bounds
            if x0 <= vx <= x1 and y0 <= vy <= y1 and w0 <= wz <= w1 and not self.non_finite:
                return (float(vx), float(vy), float(wz))
        try:
            values = [float(v) for v in reference_local]
        except (TypeError, ValueError):
            values = [math.nan] * 3
        if len(values) != 3:
            values = [math.nan] * 3
        bad = not all(math.isfinite(v) for v in values)
        if bad != self.non_finite:
            if bad:
                logger.error("non-finite reference velocity %r: stopping", reference_local)
            else:
                logger.warning("reference velocity finite again")
            self.non_finite = bad
        if bad:
            return (0.0, 0.0, 0.0)
        out = []
        for i, (value, (lo, hi)) in enumerate(zip(values, self.bounds, strict=True)):
            clamped = min(max(value, lo), hi)
            if clamped != value:
                self._within[i] = 0
                if not self.saturated[i]:
                    # An episode is one line at INFO (the robot's limit held, a normal event);
                    # its end is a detail (DEBUG). The CLI tallies both at the end of a run.
                    logger.info("reference %s = %.3f saturated to %.3f", _AXES[i], value, clamped)
                    self.saturated[i] = True
            elif self.saturated[i]:
                self._within[i] += 1
                if self._within[i] >= self.release_ticks:
                    logger.debug("reference %s back within limits (%.3f)", _AXES[i], value)
                    self.saturated[i] = False
            out.append(clamped)
        return (out[0], out[1], out[2])
