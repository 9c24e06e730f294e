"""A second-order Butterworth low-pass on a few channels, run per tick on plain floats.

A partner's intention changes slowly (its ramps last half a second or more); the wrist force
of a walking humanoid also carries the hands' and the whole-body controller's jitter at a
few hertz, which an estimator reads as quick reversals of intent. This filter keeps what is
below ``cutoff_hz``. Designed by ``scipy.signal.butter``; direct form II transposed.
"""

from __future__ import annotations

from collections.abc import Sequence

from scipy.signal import butter

from cocarry.errors import InvalidParameter


class LowPassFilter:
    """A low-pass on ``channels`` parallel signals.

    Args:
        cutoff_hz: The -3 dB frequency [Hz], below the Nyquist frequency.
        period_s: Sampling period [s].
        channels: How many signals are filtered together.

    Raises:
        InvalidParameter: A cutoff that is not in (0, Nyquist).
    """

    def __init__(self, cutoff_hz: float, period_s: float, channels: int) -> None:
        nyquist = 0.5 / period_s
        if not 0.0 < cutoff_hz < nyquist:
            raise InvalidParameter("cutoff_hz", cutoff_hz, f"in (0, {nyquist}) Hz")
        b, a = butter(2, cutoff_hz, fs=1.0 / period_s)
        self._b = (float(b[0]), float(b[1]), float(b[2]))
        self._a = (float(a[1]), float(a[2]))
        self.channels = channels
        self._state: list[list[float]] | None = None

    def reset(self) -> None:
        """Forget the past: the next sample starts the filter in steady state."""
        self._state = None

    def step(self, values: Sequence[float]) -> tuple[float, ...]:
        """Filter one sample of every channel."""
        b0, b1, b2 = self._b
        a1, a2 = self._a
        if self._state is None:
            # Steady state on the first sample (unit gain at DC).
            self._state = [[(b1 - a1) * x + (b2 - a2) * x, (b2 - a2) * x] for x in values]
        out = []
        for x, z in zip(values, self._state, strict=True):
            y = b0 * x + z[0]
            z[0] = b1 * x - a1 * y + z[1]
            z[1] = b2 * x - a2 * y
            out.append(y)
        return tuple(out)
