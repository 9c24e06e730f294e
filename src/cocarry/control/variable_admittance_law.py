"""The admittance law (3)-(4) with gains that may change at every tick (beyond the paper).

The paper's K and B are constant (Table II). This law is the same per-axis rule, exactly
discretised over a period for held inputs, whose K and B are set before each step by a gain
schedule (:class:`cocarry.control.confidence_impedance.ConfidenceImpedance`). A change of
gains re-derives the per-step factors with :class:`AdmittanceLaw`'s own method
(``_set_factors``), the state (X, dX), the inertia M and the last X0 untouched, so that the
two laws can never compute their factors differently.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from cocarry.control.admittance_gains import AdmittanceGains
from cocarry.control.admittance_law import AdmittanceLaw
from cocarry.errors import InvalidParameter

Vector = NDArray[np.float64]


class VariableAdmittanceLaw(AdmittanceLaw):
    """:class:`AdmittanceLaw` with :meth:`set_gains`; starts from ``gains``."""

    def __init__(self, gains: AdmittanceGains, period_s: float) -> None:
        super().__init__(gains, period_s)
        self.stiffness = gains.stiffness.copy()
        self.damping = gains.damping.copy()
        # The last step's own output and the force it was fed: a host that changes the
        # state after the step (the safety supervisor's limits) or feeds another force
        # than the measured one (its bumpless fade) is seen by comparing with them.
        self._own_position: Vector | None = None
        self._own_velocity: Vector | None = None
        self.fed_force: Vector | None = None

    def step(self, force_measured: Vector, xd: Vector, dxd: Vector, ddxd: Vector) -> Vector:
        """:meth:`AdmittanceLaw.step`, remembering its output and the force fed."""
        position = super().step(force_measured, xd, dxd, ddxd)
        self._own_position, self._own_velocity = position, self.state.velocity
        self.fed_force = np.array(force_measured, dtype=float)
        return position

    def state_is_own(self) -> bool:
        """True if the state is still the last step's own output (no limit changed it)."""
        own_x, own_v = self._own_position, self._own_velocity
        if own_x is None or own_v is None:
            return True
        s = self.state
        return bool(np.array_equal(s.position, own_x) and np.array_equal(s.velocity, own_v))

    def set_gains(self, stiffness: Vector, damping: Vector) -> None:
        """K and B per axis (x, y, z, yaw) for the next steps.

        Raises:
            InvalidParameter: A gain is not finite, K < 0 or B <= 0.
        """
        k = np.asarray(stiffness, dtype=float)
        b = np.asarray(damping, dtype=float)
        finite = bool(np.all(np.isfinite(k)) and np.all(np.isfinite(b)))
        if k.shape != (4,) or b.shape != (4,) or not finite:
            raise InvalidParameter("gains", [k.tolist(), b.tolist()], "4 finite K and 4 finite B")
        if np.any(k < 0.0) or np.any(b <= 0.0):
            raise InvalidParameter("gains", [k.tolist(), b.tolist()], "K >= 0 and B > 0")
        self._set_factors(k, b)
        self.stiffness, self.damping = k.copy(), b.copy()
