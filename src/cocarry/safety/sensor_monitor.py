"""Checks of the wrist force measurement: tare, NaN, stuck values, spikes and bias steps."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from cocarry.safety.safety_parameters import SafetyParameters

Vector = NDArray[np.float64]
_ZEROS = [0.0, 0.0, 0.0, 0.0]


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
        spike: A step beyond any interaction is being compensated while it is judged.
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
    - Bias steps and spikes, on a model of the sensing chain (see :meth:`_steps`): the
      wrist sensor low-passes the wrench at its input, ``F_k = F_(k-1) + a (w_k - F_(k-1))``
      with ``a = 1 - exp(-2 pi f_c T)``, so its input is recovered from two readings,
      ``w_k = (F_k - (1 - a) F_(k-1)) / a``. The wrench a table transmits is continuous: its
      input changes from one tick to the next by a few newtons (the table's inertia times
      the hands' change of acceleration, the partner's arm impedance times the change of the
      relative velocity: 12.9 N at most on the population's worst adaptive run). A change
      of ``w`` within one tick larger than ``step_threshold_n`` (or, with a noisy partner,
      than ``step_noise_factor`` times the running mean one-tick change) is the sensor's
      own: it is
      compensated at once, through the same filter, so the law never sees it and the robot
      does not move under it (no hold, no delay). If the input steps back within
      ``spike_max_s`` it was a spike. If it stays and stays put (the reading's change over
      the second half of ``spike_max_s`` within ``bias_steady_n``: the robot does not move
      under the compensated step, so a bias leaves the interaction as it was, while a partner
      who stopped dead is walked into; at most ``bias_max_n``) it is a bias and stays
      compensated (a second step back removes it).
      A step after which the reading moves on is a real change of the interaction (a
      partner stopping dead): the compensation is released through the filter, within a
      few ticks, and the reading is used as it is.
    - A horizontal reading above ``plausible_max_n`` is invalid however long it lasts.

    Args:
        params: The supervisor's parameters.
        period_s: Control period [s].
        sensor_cutoff_hz: Cut-off of the sensor's first-order low-pass [Hz]; None: the
            reading is the sensor's input (no filter).
    """

    def __init__(
        self, params: SafetyParameters, period_s: float, sensor_cutoff_hz: float | None = None
    ) -> None:
        self.params = params
        self.period_s = period_s
        self._stuck_ticks = max(2, round(params.stuck_s / period_s))
        #: The sensor filter's gain per tick (1: no filter).
        self.alpha = (
            1.0
            if sensor_cutoff_hz is None
            else -math.expm1(-2.0 * math.pi * sensor_cutoff_hz * period_s)
        )
        self.tare = np.zeros(4)
        self._tare_values = (0.0, 0.0, 0.0, 0.0)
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
        # The previous tared reading and the input it implies (None: no valid previous tick).
        self._previous: tuple[float, float] | None = None
        self._input = (0.0, 0.0)
        # The bias at the sensor's input: accepted, plus the step being judged; and its
        # image through the sensor's filter, which is what the reading carries.
        self._accepted = (0.0, 0.0)
        self._pending = (0.0, 0.0)
        self._filtered = (0.0, 0.0)
        self._step_mid: tuple[float, float] | None = None
        self._implausible_since: float | None = None
        # The running mean one-tick change of the input [N] (steps excluded), and its gain.
        self._jump_level = 0.0
        self._jump_gain = -math.expm1(-period_s / params.step_noise_s)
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
            self._previous = None
            return self._verdict(False, non_finite=True)
        if values == _ZEROS:
            # Exact zeros on every axis: no real sensor with noise reads that (a dropout).
            self._previous = None
            return self._verdict(False, dropout=True)
        if values == self._last_raw:
            self._same += 1
        else:
            self._same = 0
        self._last_raw = values
        if self._same + 1 >= self._stuck_ticks:
            self._previous = None
            return self._verdict(False, stuck=True)
        if taring:
            self._tare_sum += np.array(values)
            self._tare_count += 1
        elif not self._tared:
            self._finish_tare()
        if self.bad_tare:
            return self._verdict(False)
        # Plain floats: at control rate, cheaper than numpy on four numbers.
        t0, t1, t2, t3 = self._tare_values
        f0, f1, f2, f3 = values[0] - t0, values[1] - t1, values[2] - t2, values[3] - t3
        if not taring:
            self._steps(time_s, f0, f1)
            bx, by = self._filtered
            f0 -= bx
            f1 -= by
        force = np.array([f0, f1, f2, f3])
        if not taring and math.hypot(f0, f1) > p.plausible_max_n:
            # No one carrying a table pushes this hard: a sensor fault, whatever its length.
            # Bridged by the last good value like a spike, then invalid.
            if self._implausible_since is None:
                self._implausible_since = time_s
            bridged = self._last_good.copy()
            bridged[2] = force[2]
            self._last_good = bridged
            valid = time_s - self._implausible_since < p.spike_max_s
            return self._verdict(valid, spike=True)
        self._implausible_since = None
        self._last_good = force
        if self._step_start is not None:
            return self._verdict(True, spike=True)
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
        t0, t1, t2, t3 = offset.tolist()
        self._tare_values = (t0, t1, t2, t3)

    def _steps(self, time_s: float, fx: float, fy: float) -> None:
        """Update the bias estimate from this tick's tared horizontal reading (fx, fy) [N]."""
        p = self.params
        a = self.alpha
        previous = self._previous
        self._previous = (fx, fy)
        if previous is None:
            # No valid reading before this one: the sensor's input is not known yet.
            self._input = (fx, fy)
            return
        # The sensor's input, from its filter: w_k = (F_k - (1 - a) F_(k-1)) / a.
        wx = (fx - (1.0 - a) * previous[0]) / a
        wy = (fy - (1.0 - a) * previous[1]) / a
        jx, jy = wx - self._input[0], wy - self._input[1]
        self._input = (wx, wy)
        jump = math.hypot(jx, jy)
        # The threshold rises above the floor with the input's own noise (a noisy partner's
        # one-tick changes), so that noise alone is never taken for a step.
        threshold = max(p.step_threshold_n, p.step_noise_factor * self._jump_level)
        if jump > threshold:
            if self._step_start is None:
                self._step_start = time_s
                self._step_before = previous
                self._step_mid = None
                self._pending = (jx, jy)
            else:
                qx, qy = self._pending[0] + jx, self._pending[1] + jy
                self._pending = (qx, qy)
                if math.hypot(qx, qy) < p.spike_return_n:
                    # It stepped back: a spike, over.
                    self._pending = (0.0, 0.0)
                    self._step_start = None
        else:
            self._jump_level += self._jump_gain * (jump - self._jump_level)
            if self._step_start is not None:
                self._judge(time_s, fx, fy)
        # The compensation, through the sensor's own filter.
        ix = self._accepted[0] + self._pending[0]
        iy = self._accepted[1] + self._pending[1]
        gx, gy = self._filtered
        if ix or iy or gx or gy:
            self._filtered = (gx + a * (ix - gx), gy + a * (iy - gy))

    def _judge(self, time_s: float, fx: float, fy: float) -> None:
        """Decide what the step being compensated is, once it has lasted ``spike_max_s``."""
        p = self.params
        elapsed = time_s - self._step_start  # type: ignore[operator]
        bx, by = self._step_before
        # The reading's change since the step, the step itself included.
        dx, dy = fx - bx, fy - by
        if self._step_mid is None and elapsed >= 0.5 * p.spike_max_s:
            self._step_mid = (dx, dy)
        if elapsed < p.spike_max_s:
            return
        mx, my = self._step_mid if self._step_mid is not None else (dx, dy)
        qx, qy = self._pending
        steady = math.hypot(dx - mx, dy - my) < p.bias_steady_n
        if steady and math.hypot(qx + self._accepted[0], qy + self._accepted[1]) <= p.bias_max_n:
            # It stayed, and stayed put: the sensor's offset changed. Compensated from now on.
            ax, ay = self._accepted[0] + qx, self._accepted[1] + qy
            if math.hypot(ax, ay) < p.spike_return_n:
                ax = ay = 0.0
            self._accepted = (ax, ay)
            self.bias[0], self.bias[1] = ax, ay
        else:
            # The reading moved on after the step: the interaction changed; used as read.
            self.real_steps += 1
        self._pending = (0.0, 0.0)
        self._step_start = None
        self._step_mid = None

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
