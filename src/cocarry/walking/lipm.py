"""Linear inverted pendulum with the CoM jerk as input (the cart-table model)."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from cocarry.errors import InvalidParameter

FloatArray = NDArray[np.float64]


def _readonly(array: FloatArray) -> FloatArray:
    array.setflags(write=False)
    return array


class LinearInvertedPendulum:
    """One horizontal axis of the CoM at constant height, state (position, velocity, acceleration).

    The ZMP is ``z = c - (h / g) * c_dd`` and the input is the piecewise-constant jerk, so the
    discrete integration is exact at any period.

    Args:
        com_height_m: Constant CoM height h in [m].
        gravity_m_s2: Gravity g in [m/s^2].
    """

    def __init__(self, com_height_m: float, gravity_m_s2: float = 9.81) -> None:
        if not com_height_m > 0 or not gravity_m_s2 > 0:
            raise InvalidParameter("com_height_m", com_height_m, "> 0 with gravity > 0")
        self.com_height_m = float(com_height_m)
        self.gravity_m_s2 = float(gravity_m_s2)
        self.zmp_row = _readonly(np.array([1.0, 0.0, -self.com_height_m / self.gravity_m_s2]))

    @property
    def omega_rad_s(self) -> float:
        """Natural frequency sqrt(g / h) in [1/s]."""
        return math.sqrt(self.gravity_m_s2 / self.com_height_m)

    @staticmethod
    def transition(period_s: float) -> tuple[FloatArray, FloatArray]:
        """Exact discrete dynamics ``x+ = A x + B jerk`` over ``period_s``.

        Herdt 2010, Sec. II (dynamics): the triple integrator sampled at T.
        """
        T = period_s
        A = np.array([[1.0, T, T * T / 2.0], [0.0, 1.0, T], [0.0, 0.0, 1.0]])
        B = np.array([T**3 / 6.0, T * T / 2.0, T])
        return A, B

    def zmp(self, state: FloatArray) -> FloatArray:
        """ZMP of one or more states (last axis: position, velocity, acceleration) in [m]."""
        return np.asarray(state, dtype=float) @ self.zmp_row

    def integrate(self, state: FloatArray, jerk: float, period_s: float) -> FloatArray:
        """State after ``period_s`` [s] of constant ``jerk`` [m/s^3]."""
        A, B = self.transition(period_s)
        return A @ np.asarray(state, dtype=float) + B * jerk

    def prediction_matrices(
        self, period_s: float, horizon: int
    ) -> dict[str, tuple[FloatArray, FloatArray]]:
        """Herdt 2010, Sec. II (recursive prediction): ``X_k = Ps x0 + Pu U``, k = 1..N.

        Returns:
            ``{"position" | "velocity" | "acceleration" | "zmp": (Ps (N, 3), Pu (N, N))}``,
            read-only arrays.
        """
        A, B = self.transition(period_s)
        Ps = np.zeros((3, horizon, 3))
        Pu = np.zeros((3, horizon, horizon))
        Ak = np.eye(3)
        # Effect of jerk i on sample k + 1 is A^(k - i) B: each power computed once.
        effects = [np.linalg.matrix_power(A, j) @ B for j in range(horizon)]
        for k in range(horizon):
            Ak = A @ Ak
            Ps[:, k, :] = Ak
            for i in range(k + 1):
                Pu[:, k, i] = effects[k - i]
        out = {
            "position": (Ps[0], Pu[0]),
            "velocity": (Ps[1], Pu[1]),
            "acceleration": (Ps[2], Pu[2]),
        }
        ratio = self.com_height_m / self.gravity_m_s2
        out["zmp"] = (Ps[0] - ratio * Ps[2], Pu[0] - ratio * Pu[2])
        return {k: (_readonly(v[0].copy()), _readonly(v[1].copy())) for k, v in out.items()}

    def closed_form_fixed_zmp(
        self, position_m: float, velocity_m_s: float, zmp_m: float, time_s: float
    ) -> tuple[float, float]:
        """Closed-form CoM (position, velocity) after ``time_s`` with the ZMP held at ``zmp_m``.

        ``c_dd = omega^2 (c - z)`` gives ``c(t) = z + (c0 - z) cosh(w t) + v0 / w sinh(w t)``.
        """
        w = self.omega_rad_s
        ch, sh = math.cosh(w * time_s), math.sinh(w * time_s)
        position = zmp_m + (position_m - zmp_m) * ch + velocity_m_s / w * sh
        velocity = (position_m - zmp_m) * w * sh + velocity_m_s * ch
        return position, velocity
