"""The robot's wrist sensing, summed at X: latency, white noise, first-order low-pass."""

from __future__ import annotations

import math
from collections import deque

import numpy as np
from numpy.typing import NDArray

from cocarry.simulation.noise_block import NoiseBlock

Vector = NDArray[np.float64]


class ForceSensor:
    """Measures the true wrench at X.

    Args:
        noise_std: Standard deviation of the white noise per component.
        latency_s: Pure delay [s], rounded to whole control periods.
        cutoff_hz: Cut-off of the first-order low-pass, discretised exactly.
        period_s: Control period [s].
        rng: Random generator (explicit, for determinism).
    """

    def __init__(
        self,
        noise_std: Vector,
        latency_s: float,
        cutoff_hz: float,
        period_s: float,
        rng: np.random.Generator,
        initial: Vector,
    ) -> None:
        self.noise_std = np.asarray(noise_std, dtype=float)
        delay = round(latency_s / period_s)
        self._buffer: deque[Vector] = deque(
            [np.array(initial, dtype=float)] * (delay + 1), maxlen=delay + 1
        )
        self._alpha = -math.expm1(-2.0 * math.pi * cutoff_hz * period_s)
        self._noise = NoiseBlock(rng, 4)
        self._sigma = self.noise_std.tolist()
        self._value = [float(v) for v in initial]
        self.value = np.array(self._value)

    def push(self, true_wrench: Vector) -> None:
        """Feed the true wrench of the tick that just ended."""
        self._buffer.append(np.asarray(true_wrench, dtype=float))

    def read(self) -> Vector:
        """The measurement available now."""
        true = self._buffer[0].tolist()
        noise = self._noise.row()
        a = self._alpha
        self._value = [
            v + a * (x + s * n - v)
            for v, x, s, n in zip(self._value, true, self._sigma, noise, strict=True)
        ]
        self.value = np.array(self._value)
        return self.value
