"""The trajectory-referenced admittance law of Section II, as a pure per-axis rule.

The robot measures F, the force its hands apply on the object, and computes the hands' pose X
such that (3) holds; X then position-controls the hands. With X0 from (4), the standalone
closed loop is (5): X converges to Xd.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from mypy_extensions import mypyc_attr
from numpy.typing import NDArray

from cocarry.control.admittance_gains import AdmittanceGains
from cocarry.control.axes import GRAVITY
from cocarry.errors import InvalidParameter, SensorFault

Vector = NDArray[np.float64]
_GRAVITY_LIST = GRAVITY.tolist()
_AXES = (0, 1, 2, 3)


@dataclass(slots=True)
class AdmittanceState:
    """Mutable state of the law: the output X and its velocity, per axis (x, y, z, yaw)."""

    position: Vector = field(default_factory=lambda: np.zeros(4))
    velocity: Vector = field(default_factory=lambda: np.zeros(4))

    def copy(self) -> AdmittanceState:
        return AdmittanceState(self.position.copy(), self.velocity.copy())


# Compiled by mypyc (tools/build_compiled.py): subclasses elsewhere stay interpreted.
@mypyc_attr(allow_interpreted_subclasses=True)
class AdmittanceLaw:
    """Per-axis admittance (3) with the equilibrium trajectory (4).

    The law is discretised exactly for inputs held over a control period: per axis,
    ``B dX + K X = K X0 - F`` is a first-order system whose zero-order-hold solution is used,
    so the update is unconditionally stable for any gain and period. Axes with K = 0 are pure
    dampers (``F = -B dX`` plus the feed-forward).

    Attributes:
        gains: K and B.
        period_s: Control period in [s].
        mass: Predicted inertia M per axis (this partner's share) used in (4), [kg], [kg.m^2].
    """

    def __init__(self, gains: AdmittanceGains, period_s: float) -> None:
        if not (period_s > 0.0 and np.isfinite(period_s)):
            raise InvalidParameter("control.period_s", period_s, "a finite number > 0 in [s]")
        self.gains = gains
        self.period_s = period_s
        self._set_factors(gains.stiffness, gains.damping)
        self.mass = np.zeros(4)
        self.state = AdmittanceState()
        #: X0 of (4) at the last step, from its drive (Xd on axes where K = 0).
        self.last_equilibrium = np.zeros(4)
        self._mass_list = [0.0] * 4

    def _set_factors(self, stiffness: Vector, damping: Vector) -> None:
        """K, B and the per-step factors of (3) derived from them (and their float copies)."""
        self._k = stiffness
        self._b = damping
        period_s = self.period_s
        rate = self._k / self._b
        # phi = (1 - exp(-a dt)) / a, the ZOH integral of exp(-a t) over one period (dt if a = 0).
        with np.errstate(divide="ignore", invalid="ignore"):
            phi = np.where(rate > 0.0, -np.expm1(-rate * period_s) / rate, period_s)
        self._gain_per_step = phi / self._b
        self._inverse_k = np.where(self._k > 0.0, 1.0 / np.where(self._k > 0.0, self._k, 1.0), 0.0)
        self._no_k = (self._k <= 0.0).astype(float)
        self._inverse_b = 1.0 / self._b
        self._k_list = self._k.tolist()
        self._b_list = self._b.tolist()
        self._gain_list = self._gain_per_step.tolist()
        self._ib_list = self._inverse_b.tolist()
        self._ik_list = self._inverse_k.tolist()
        self._nk_list = self._no_k.tolist()

    def set_mass(self, mass: Vector) -> None:
        """Set the predicted inertia M per axis used in (4)."""
        mass = np.asarray(mass, dtype=float)
        if mass.shape != (4,) or not np.all(np.isfinite(mass)) or np.any(mass < 0.0):
            raise InvalidParameter("control.mass", mass.tolist(), "4 finite values >= 0")
        self.mass = mass.copy()
        self._mass_list = mass.tolist()

    def reset(self, position: Vector, velocity: Vector | None = None) -> None:
        """Restart from the hands' pose ``position``, at rest unless ``velocity`` is given."""
        self.state = AdmittanceState(
            np.array(position, dtype=float),
            np.zeros(4) if velocity is None else np.array(velocity, dtype=float),
        )

    def drive(self, xd: Vector, dxd: Vector, ddxd: Vector) -> Vector:
        """K X0 of (4), defined on every axis (also where K = 0)."""
        # (4) K X0 = M (ddXd - G) + B dXd + K Xd
        return self.mass * (ddxd - GRAVITY) + self._b * dxd + self._k * xd

    def equilibrium(self, drive: Vector, xd: Vector) -> Vector:
        """X0 of (4) from the drive; equal to Xd on axes where K = 0."""
        return drive * self._inverse_k + xd * self._no_k

    def force(self, drive: Vector) -> Vector:
        """The force (3) the law prescribes at the current state: F = -B dX + K (X0 - X)."""
        # (3) F = -B dX + K (X0 - X), with K X0 = drive
        return drive - self._b * self.state.velocity - self._k * self.state.position

    def step(self, force_measured: Vector, xd: Vector, dxd: Vector, ddxd: Vector) -> Vector:
        """Advance one control period and return the new X (a view of the state).

        Args:
            force_measured: F measured at X, world frame (fx, fy, fz, tau_z) in [N], [N.m]:
                the force the robot's hands apply on the object.
            xd: Desired trajectory Xd.
            dxd: Its velocity.
            ddxd: Its acceleration.

        Raises:
            SensorFault: ``force_measured`` is not finite; the caller decides the fallback.
        """
        f = force_measured.tolist()
        # A sum is finite only if every term is (inf - inf and anything + nan are nan).
        if not math.isfinite(sum(f)):
            raise SensorFault(f"non-finite force measurement {force_measured!r}")
        # Scalar code over the four axes: at control rate, cheaper than numpy on 4 numbers.
        x, v, a = xd.tolist(), dxd.tolist(), ddxd.tolist()
        pos = self.state.position.tolist()
        k, b, g, m, ib = self._k_list, self._b_list, self._gain_list, self._mass_list, self._ib_list
        ik, nk = self._ik_list, self._nk_list
        x0 = [0.0, 0.0, 0.0, 0.0]
        new_pos = [0.0, 0.0, 0.0, 0.0]
        new_vel = [0.0, 0.0, 0.0, 0.0]
        for i in _AXES:
            k_i, x_i, p_i = k[i], x[i], pos[i]
            # (4) K X0 = M (ddXd - G) + B dXd + K Xd
            d = m[i] * (a[i] - _GRAVITY_LIST[i]) + b[i] * v[i] + k_i * x_i
            x0[i] = d * ik[i] + x_i * nk[i]
            # (3) solved for X:  B dX + K X = K X0 - F, exact over the period for held inputs.
            net = d - f[i]
            p = p_i + (net - k_i * p_i) * g[i]
            new_pos[i] = p
            new_vel[i] = (net - k_i * p) * ib[i]
        self.last_equilibrium = np.array(x0)
        s = self.state
        s.position = np.array(new_pos)
        s.velocity = np.array(new_vel)
        return s.position
