"""A notch filter at the walking robot's step frequencies on the force a planner reads.

On a walking humanoid the wrist force carries the gait's own dynamics: the body sways
left-right once per two-step cycle and bumps at every step, and the hands, held by a
whole-body controller on that body, push the object back and forth with it. A planner that
thresholds F (the paper's follower) or estimates an intention from it reads these as the
partner's cues. This filter removes them at their known frequencies, ``harmonics / step``,
with one second-order IIR notch per frequency (designed by ``scipy.signal.iirnotch``, run
per tick on plain floats), on fx, fy and tau_z; fz, which no planner reads, passes. The
velocity dX a planner reads (the admittance's output, which the sway in F drives through
(3)) goes through the same notches on x, y and yaw. The admittance law keeps the raw F:
only the cues are conditioned.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray
from scipy.signal import iirnotch

from cocarry.errors import InvalidParameter
from cocarry.sensing.gait_force_parameters import GaitForceParameters

Vector = NDArray[np.float64]
_CHANNELS = (0, 1, 3)


class _Notches:
    """Cascaded notches on components (0, 1, 3) of a 4-vector."""

    def __init__(self, params: GaitForceParameters, period_s: float) -> None:
        self.params = params
        rate = 1.0 / period_s
        self._sections: list[tuple[float, float, float, float, float]] = []
        for h in params.harmonics:
            f = h / params.step_period_s
            if not f < 0.5 * rate:
                raise InvalidParameter(
                    "harmonics", list(params.harmonics), f"frequencies below {0.5 * rate} Hz"
                )
            b, a = iirnotch(f, params.quality, fs=rate)
            self._sections.append((float(b[0]), float(b[1]), float(b[2]), float(a[1]), float(a[2])))
        # Direct form II transposed state per section and channel: (z1, z2).
        self._state: list[list[list[float]]] = []
        self._started = False

    def reset(self, wrench: Sequence[float]) -> None:
        """Start in steady state on ``wrench`` (a notch passes a constant unchanged)."""
        self._state = []
        for _b0, b1, b2, a1, a2 in self._sections:
            per_channel = []
            for i in _CHANNELS:
                x = float(wrench[i])
                # Steady state of DF2T for a constant input x (output x, unit DC gain).
                z2 = (b2 - a2) * x
                z1 = (b1 - a1) * x + z2
                per_channel.append([z1, z2])
            self._state.append(per_channel)
        self._started = True

    def step(self, wrench: Vector) -> Vector:
        """Filter one sample; returns a new array."""
        values = np.asarray(wrench, dtype=float).tolist()
        if not self._started:
            self.reset(values)
        out = list(values)
        for (b0, b1, b2, a1, a2), per_channel in zip(self._sections, self._state, strict=True):
            for j, i in enumerate(_CHANNELS):
                z = per_channel[j]
                x = out[i]
                y = b0 * x + z[0]
                z[0] = b1 * x - a1 * y + z[1]
                z[1] = b2 * x - a2 * y
                out[i] = y
        return np.array(out)


class GaitForceFilter:
    """The notches on (fx, fy, tau_z) of F and on (x, y, yaw) of dX, as a planner reads them.

    Args:
        params: Step period, harmonics, quality.
        period_s: Sampling period [s] (the control period).

    Raises:
        InvalidParameter: A notched frequency at or above the Nyquist frequency.
    """

    def __init__(self, params: GaitForceParameters, period_s: float) -> None:
        self.params = params
        self.force = _Notches(params, period_s)
        self.velocity = _Notches(params, period_s)

    def step(self, wrench: Vector, velocity: Vector) -> tuple[Vector, Vector]:
        """Filter one tick's wrench (fx, fy, fz, tau_z) and velocity (x, y, z, yaw)."""
        return self.force.step(wrench), self.velocity.step(velocity)
