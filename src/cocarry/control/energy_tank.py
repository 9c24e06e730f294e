"""An energy tank that keeps the variable-gain admittance passive (beyond the paper).

Storage of the admittance (3) about its equilibrium X0, per axis, with e = X - X0:
``S = 1/2 K e^2``. With constant K, ``dS/dt = -B de^2 - F de``: the power the robot gives
the object through the port (F, de) is bounded by the decrease of S (passive). A change of K
changes S by ``1/2 dK e^2`` without any work at the port: raising K could inject energy.
The tank stores a share of the power the damping dissipates and pays for every rise of K;
K may only rise as far as the tank can pay, so ``S + T`` never grows, and the energy the
robot gives through the port never exceeds ``S(0) + T(0)`` plus the dissipated share
(docs/control.md, "Beyond the paper", gives the proof sketch).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from cocarry.parameters import Parameters, param

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class EnergyTankParameters(Parameters):
    """The tank's capacity and what it takes in."""

    initial_j: float = param(1.0, "J", "energy in the tank at start", ge=0.0, le=1e3)
    capacity_j: float = param(2.0, "J", "most energy the tank holds", gt=0.0, le=1e4)
    floor_j: float = param(0.01, "J", "energy kept in the tank at all times", ge=0.0, le=10.0)
    intake: float = param(
        0.5, "-", "share of the power dissipated by B that refills the tank", ge=0.0, le=1.0
    )


class EnergyTank:
    """Meters the energy that stiffness changes cost, and refuses what it cannot pay.

    Args:
        params: Capacity, floor and intake.
    """

    def __init__(self, params: EnergyTankParameters) -> None:
        if params.floor_j > params.initial_j or params.initial_j > params.capacity_j:
            from cocarry.errors import InvalidParameter

            raise InvalidParameter(
                "tank.initial_j",
                params.initial_j,
                f"within [floor_j, capacity_j] = [{params.floor_j}, {params.capacity_j}]",
            )
        self.params = params
        self.energy_j = params.initial_j
        #: Energy the tank could not take in because it was full, [J] (it is dissipated).
        self.spilled_j = 0.0
        self.refused_j = 0.0

    def charge(self, dissipated_j: float) -> None:
        """Take in ``intake`` of the energy the damping dissipated over a tick."""
        gain = self.params.intake * max(0.0, dissipated_j)
        room = self.params.capacity_j - self.energy_j
        taken = min(gain, room)
        self.energy_j += taken
        self.spilled_j += gain - taken

    def limit_stiffness(self, k_now: Vector, k_wanted: Vector, error: Vector) -> Vector:
        """The stiffness the tank can pay for: rises are scaled down to what it holds.

        Lowering K releases ``1/2 |dK| e^2`` back into the tank (up to its capacity).
        """
        k_now = np.asarray(k_now, dtype=float)
        k_wanted = np.asarray(k_wanted, dtype=float)
        e2 = np.square(np.asarray(error, dtype=float))
        cost = 0.5 * (k_wanted - k_now) * e2
        rises = cost > 0.0
        need = float(np.sum(cost[rises]))
        back = float(-np.sum(cost[~rises]))
        available = self.energy_j + back - self.params.floor_j
        k = k_wanted.copy()
        if need > available:
            scale = max(0.0, available) / need
            k[rises] = k_now[rises] + scale * (k_wanted[rises] - k_now[rises])
            self.refused_j += need - max(0.0, available)
        paid = float(np.sum(0.5 * (k - k_now) * e2))
        self.energy_j = min(self.params.capacity_j, self.energy_j - paid)
        return k
