"""Checks of the wrist force measurement: tare, NaN, stuck values, spikes and bias steps."""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from cocarry.safety.safety_parameters import SafetyParameters

Vector = NDArray[np.float64]


@dataclass(slots=True)
class SensorCheck:
    """One tick's verdict on the measurement.

    Attributes:
        force: The force to use (fx, fy, fz, tau_z) [N], [N.m]: tared and bias-corrected; the
            last good value while a fault lasts; always finite.
        valid: False while the measurement cannot be used at all (NaN, stuck, bad tare).
        non_finite: A NaN or inf reading this tick.
        stuck: Identical readings on every axis for ``stuck_s``.
        dropout: The reading is exactly zero on every axis (no data).
        spike: A step beyond any interaction is being held out.
        bias_n: The horizontal bias compensated now [N].
        bad_tare: The start-up offset is beyond ``tare_max_n``.
    """

    force: Vector
    valid: bool
    non_finite: bool
    stuck: bool
    dropout: bool
    spike: bool
    bias_n: float
    bad_tare: bool


class SensorMonitor:
    """Cleans the force reading before the law sees it, every control tick.

    - Tare: while the robot holds the object alone at rest (the mass-estimation window), the
      horizontal force and the yaw torque are zero in truth; their mean is the sensor's
      offset, subtracted from then on (an offset under ``tare_min_n`` is noise and kept).
    - NaN/inf and stuck readings (bit-identical on every axis for ``stuck_s``: a real sensor's
      noise never repeats) make the reading invalid; the last good value is reported.
    - A horizontal change over ``step_window_s`` larger than ``step_threshold_n`` is faster than
      any interaction through the table: the value from before the step is held. If the
      reading returns within ``spike_max_s`` it was a spike. If it stays, and stays put (its
      size at the end within ``bias_steady_n`` of its size half-way, at most ``bias_max_n``),
      it is a bias step: a sensor offset does not change as the hands move, a partner's
      force does. Its size is compensated from then on (a second step back removes it).
      A step that grows or fades is a real change of the interaction and is used as read.
    - A horizontal reading above ``plausible_max_n`` is invalid however long it lasts.

    Args:
        params: The supervisor's parameters.
        period_s: Control period [s].
    """

    def __init__(self, params: SafetyParameters, period_s: float) -> None:
        self.params = params
        self.period_s = period_s
        self._window = max(1, round(params.step_window_s / period_s))
        self._stuck_ticks = max(2, round(params.stuck_s / period_s))
        self._history: deque[tuple[float, float]] = deque(maxlen=self._window + 1)
        self.tare = np.zeros(4)
        self.bias = np.zeros(4)
        self._tare_sum = np.zeros(4)
        self._tare_count = 0
        self._tared = False
        self.bad_tare = False
        self._last_raw: list[float] | None = None
        self._same = 0
        self._last_good = np.zeros(4)
        self._step_start: float | None = None
        self._step_before = (0.0, 0.0)
        self._step_mid: tuple[float, float] | None = None
        #: Steps judged to be real changes of the interaction, not sensor faults.
        self.real_steps = 0

    def check(self, time_s: float, raw: Vector, taring: bool) -> SensorCheck:
        """Check this tick's reading.

        Args:
            time_s: Controller time [s].
            raw: The sensor's reading (fx, fy, fz, tau_z) [N], [N.m].
            taring: The robot holds the object alone at rest (the tare window).
        """
        if isinstance(raw, np.ndarray) and raw.shape == (4,):
            values = raw.tolist()
        else:
            values = [float(v) for v in np.asarray(raw, dtype=float).reshape(-1)]
        p = self.params
        # A sum is finite only if every term is (inf - inf and anything + nan are nan).
        if len(values) != 4 or not math.isfinite(values[0] + values[1] + values[2] + values[3]):
            return self._verdict(False, non_finite=True)
        if values == [0.0, 0.0, 0.0, 0.0]:
            # Exact zeros on every axis: no real sensor with noise reads that (a dropout).
            return self._verdict(False, dropout=True)
        if values == self._last_raw:
            self._same += 1
        else:
            self._same = 0
        self._last_raw = values
        if self._same + 1 >= self._stuck_ticks:
            return self._verdict(False, stuck=True)
        reading = np.array(values)
        if taring:
            self._tare_sum += reading
            self._tare_count += 1
        elif not self._tared:
            self._finish_tare()
        if self.bad_tare:
            return self._verdict(False)
        force = reading - self.tare - self.bias
        if math.hypot(float(force[0]), float(force[1])) > p.plausible_max_n and not taring:
            # No one carrying a table pushes this hard: a sensor fault, whatever its length.
            # Bridged by the value from before it like a spike, then invalid.
            if self._step_start is None:
                before = self._history[0] if self._history else tuple(self._last_good[:2])
                self._step_start = time_s
                self._step_before = (float(before[0]), float(before[1]))
            if time_s - self._step_start < p.spike_max_s:
                bridged = self._last_good.copy()
                bridged[0], bridged[1] = self._step_before
                bridged[2] = force[2]
                self._last_good = bridged
                return self._verdict(True, spike=True)
            return self._verdict(False, spike=True)
        if not taring:
            held = self._steps(time_s, force)
            if held is not None:
                force[0], force[1] = held
                self._last_good = force
                return self._verdict(True, spike=True)
        self._last_good = force
        return self._verdict_fast()

    def _finish_tare(self) -> None:
        self._tared = True
        if self._tare_count == 0:
            return
        mean = self._tare_sum / self._tare_count
        p = self.params
        offset = np.array([mean[0], mean[1], 0.0, mean[3]])
        horizontal = math.hypot(offset[0], offset[1])
        if horizontal > p.tare_max_n:
            self.bad_tare = True
            return
        if horizontal < p.tare_min_n:
            offset[0] = offset[1] = 0.0
        if abs(offset[3]) < 0.2 * p.tare_min_n:
            offset[3] = 0.0
        self.tare = offset

    def _steps(self, time_s: float, force: Vector) -> tuple[float, float] | None:
        """The held (fx, fy) while a step is being judged, else None."""
        p = self.params
        fx, fy = float(force[0]), float(force[1])
        if self._step_start is not None:
            bx, by = self._step_before
            elapsed = time_s - self._step_start
            if elapsed >= p.step_window_s and math.hypot(fx - bx, fy - by) < p.spike_return_n:
                self._end_step()
                return None
            if self._step_mid is None and elapsed >= 0.5 * p.spike_max_s:
                self._step_mid = (fx - bx, fy - by)
            if elapsed >= p.spike_max_s:
                mx, my = self._step_mid if self._step_mid is not None else (fx - bx, fy - by)
                dx, dy = fx - bx, fy - by
                steady = math.hypot(dx - mx, dy - my) < p.bias_steady_n
                if steady and math.hypot(dx, dy) <= p.bias_max_n:
                    # It stayed, and it does not follow the motion as a partner's force would:
                    # a bias step of this size, compensated from now on.
                    self.bias[0] += dx
                    self.bias[1] += dy
                    if math.hypot(self.bias[0], self.bias[1]) < p.spike_return_n:
                        self.bias[:2] = 0.0
                    force[0], force[1] = bx, by
                else:
                    # A real change of the interaction (it grows or fades as the hands move):
                    # the reading is used as it is.
                    self.real_steps += 1
                self._end_step()
                return None
            return (bx, by)
        history = self._history
        if len(history) == history.maxlen:
            ox, oy = history[0]
            if math.hypot(fx - ox, fy - oy) > p.step_threshold_n:
                self._step_start = time_s
                self._step_before = (ox, oy)
                return (ox, oy)
        history.append((fx, fy))
        return None

    def _end_step(self) -> None:
        self._step_start = None
        self._step_mid = None
        self._history.clear()

    def _verdict_fast(self) -> SensorCheck:
        """The usual tick's verdict: a valid reading, nothing to report."""
        bias = self.bias
        bias_n = math.hypot(bias[0], bias[1]) if bias[0] or bias[1] else 0.0
        return SensorCheck(self._last_good, True, False, False, False, False, bias_n, False)

    def _verdict(
        self,
        valid: bool,
        non_finite: bool = False,
        stuck: bool = False,
        spike: bool = False,
        dropout: bool = False,
    ) -> SensorCheck:
        return SensorCheck(
            force=self._last_good.copy(),
            valid=valid,
            non_finite=non_finite,
            stuck=stuck,
            dropout=dropout,
            spike=spike,
            bias_n=math.hypot(float(self.bias[0]), float(self.bias[1])),
            bad_tare=self.bad_tare,
        )
