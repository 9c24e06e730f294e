"""The wrist force checked against a second, independent estimate: a slow drift of the sensor.

One wrist sensor cannot tell a slow drift of its offset from the partner's own slowly
changing force (docs/safety.md, "The bias detector's model"). A robot that measures the
hands' force a second time, through other sensors, can: the humanoid's soles and its own
motion give it by Newton for the whole robot (:mod:`cocarry.sensing.hands_force_from_soles`).
Both estimates see the partner's force; only the wrist's sees its own offset. Their
difference, low-passed, is the wrist sensor's drift.

Each tick, with ``F`` the wrist's horizontal reading (tared, before this check's correction)
and ``S`` the second estimate:

1. ``S`` goes through the model of the wrist's own chain (its first-order low-pass, the gain
   ``a`` of :class:`SensorMonitor`), so that both carry the same lag:
   ``S'_k = S'_(k-1) + a (S_k - S'_(k-1))``;
2. the residual ``r = F - S'`` is low-passed by two first-order stages of time constant
   ``drift_filter_s`` (critically damped: the footfalls' ripple of ``S`` goes, a drift of a
   few newtons per second stays);
3. ``|r|`` over ``drift_threshold_n``: a drift; from then on the residual is the sensor's
   offset and is subtracted from the reading (faded in over ``drift_ramp_s``), the law sees
   the partner's force without it. Under ``drift_release_n`` again: over, nothing subtracted.
   Over ``drift_max_n``: the sensor is not trusted at all (the reading is unusable: the
   supervisor holds the hands, as for any sensor fault).

The thresholds come from the residual measured without a fault (docs/safety.md, "A slow
drift: the cross-check with the soles").

Where the host gives no second estimate (the dyad, the live app) the check never runs.
"""

from __future__ import annotations

import math

from cocarry.safety.safety_parameters import SafetyParameters


class WrenchCrossCheck:
    """Compares the wrist's horizontal force with a second estimate; estimates its drift.

    Args:
        params: The supervisor's parameters (the ``drift_*`` keys).
        period_s: Control period [s].
        sensor_alpha: Gain per tick of the wrist chain's first-order low-pass (1: none).
    """

    def __init__(self, params: SafetyParameters, period_s: float, sensor_alpha: float) -> None:
        self.params = params
        self.period_s = period_s
        self._alpha = sensor_alpha
        self._gain = -math.expm1(-period_s / params.drift_filter_s)
        #: True once the host has given a second estimate (the check runs).
        self.available = False
        self._second = (0.0, 0.0)
        self._stage = (0.0, 0.0)
        self._residual = (0.0, 0.0)
        #: The drift being subtracted from the reading (x, y) [N]; zeros when none.
        self.correction = (0.0, 0.0)
        #: A drift is detected (compensated).
        self.detected = False
        #: The drift is beyond ``drift_max_n``: the reading is not to be used.
        self.unusable = False
        self._detected_at = 0.0
        #: The last second estimate received (x, y) [N].
        self.second_xy = (math.nan, math.nan)

    @property
    def residual_n(self) -> float:
        """The low-passed residual's size [N] (NaN before the first estimate)."""
        if not self.available:
            return math.nan
        return math.hypot(*self._residual)

    @property
    def correction_n(self) -> float:
        """The size of the drift subtracted now [N] (NaN before the first estimate)."""
        if not self.available:
            return math.nan
        cx, cy = self.correction
        return math.hypot(cx, cy) if cx or cy else 0.0

    def step(
        self, time_s: float, wrist_xy: tuple[float, float], second_xy: tuple[float, float]
    ) -> None:
        """One tick.

        Args:
            time_s: Controller time [s].
            wrist_xy: The wrist's horizontal reading (tared, without this check's
                correction) [N].
            second_xy: The second estimate of the same force [N], same tick and frame.
        """
        p = self.params
        sx, sy = float(second_xy[0]), float(second_xy[1])
        if not math.isfinite(sx + sy) or not math.isfinite(wrist_xy[0] + wrist_xy[1]):
            return  # nothing to compare this tick; the filters hold
        self.second_xy = (sx, sy)
        if not self.available:
            self.available = True
            self._second = (sx, sy)
        a, g = self._alpha, self._gain
        # 1. the second estimate through the wrist chain's low-pass
        qx, qy = self._second
        qx += a * (sx - qx)
        qy += a * (sy - qy)
        self._second = (qx, qy)
        # 2. the residual, low-passed twice
        rx, ry = wrist_xy[0] - qx, wrist_xy[1] - qy
        ux, uy = self._stage
        ux += g * (rx - ux)
        uy += g * (ry - uy)
        self._stage = (ux, uy)
        vx, vy = self._residual
        vx += g * (ux - vx)
        vy += g * (uy - vy)
        self._residual = (vx, vy)
        size = math.hypot(vx, vy)
        # 3. detection with hysteresis; the residual is the drift while detected
        if self.detected:
            if size < p.drift_release_n:
                self.detected = False
        elif size > p.drift_threshold_n:
            self.detected = True
            self._detected_at = time_s
        self.unusable = self.detected and size > p.drift_max_n
        if self.detected:
            fade = min(1.0, (time_s - self._detected_at) / p.drift_ramp_s)
            self.correction = (fade * vx, fade * vy)
        else:
            self.correction = (0.0, 0.0)
