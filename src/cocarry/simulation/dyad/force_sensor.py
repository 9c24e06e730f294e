"""The robot's wrist sensing, summed at X: latency, white noise, first-order low-pass."""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from cocarry.errors import InvalidParameter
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
        if self.noise_std.shape != (4,):
            raise InvalidParameter(
                "robot.force_noise_std", self.noise_std.tolist(), "4 values (fx, fy, fz, tau_z)"
            )
        if np.shape(initial) != (4,):
            raise InvalidParameter("initial", initial, "4 values (fx, fy, fz, tau_z)")
        delay = round(latency_s / period_s)
        self._buffer: deque[list[float]] = deque(
            [[float(v) for v in initial]] * (delay + 1), maxlen=delay + 1
        )
        self._alpha = -math.expm1(-2.0 * math.pi * cutoff_hz * period_s)
        self._noise = NoiseBlock(rng, 4)
        self._sigma = self.noise_std.tolist()
        self._value = [float(v) for v in initial]
        self.value = np.array(self._value)

    def push(self, true_wrench: Vector | Sequence[float]) -> None:
        """Feed the true wrench (fx, fy, fz, tau_z) of the tick that just ended."""
        if isinstance(true_wrench, np.ndarray):
            self._buffer.append(true_wrench.astype(float).tolist())
        else:
            self._buffer.append(list(true_wrench))

    def read(self) -> Vector:
        """The measurement available now."""
        x0, x1, x2, x3 = self._buffer[0]
        n0, n1, n2, n3 = self._noise.row()
        s0, s1, s2, s3 = self._sigma
        v0, v1, v2, v3 = self._value
        a = self._alpha
        new = [
            v0 + a * (x0 + s0 * n0 - v0),
            v1 + a * (x1 + s1 * n1 - v1),
            v2 + a * (x2 + s2 * n2 - v2),
            v3 + a * (x3 + s3 * n3 - v3),
        ]
        if not math.isfinite(new[0] + new[1] + new[2] + new[3]):
            # A non-finite sample is reported as such, but never enters the filter's state:
            # one NaN would otherwise keep the output NaN for the rest of the run.
            self.value = np.full(4, math.nan)
            return self.value
        self._value = new
        self.value = np.array(new)
        return self.value
