"""An energy tank that keeps the variable-gain admittance passive (beyond the paper).

Storage of the admittance (3) about its desired trajectory, per axis, with e = X - Xd:
``S = 1/2 K e^2``. With constant K and the law's own motion, ``dS/dt = -B de^2 - F' de``: the
energy the robot gives the object through the port (F', de) is bounded by the decrease of S
(passive). Two things break that balance: a change of K changes S by ``1/2 dK e^2`` without
any work at the port, and the safety supervisor, which changes the command after the law
(its speed, acceleration and reach limits, the faded force of a bumpless start): the hands
then do not move as (3) says, and the balance is off by what the change did.

Everything the damping dissipated is metered: the share ``intake`` refills the tank T (which
pays every rise of K; K may only rise as far as T can pay), the rest, and what T spills when
full, goes to a reserve R of energy the robot has absorbed and not kept. What the measured
port power and storage change show beyond the law's own balance (:meth:`EnergyTank.draw`:
the supervisor's changes, and the discretisation) is paid from R, then from T; when T would
go below its floor, K is lowered until the storage it releases refills it, and what even that
cannot pay of a supervisor's change is booked as the supervisor's (``supervisor_unpaid_j``,
U). So ``W + S + T + R = S(0) + T(0) + U`` at every tick, with T >= floor and R >= 0: the
energy the robot gives through the port never exceeds ``S(0) + T(0)``, unless the
supervisor's own limits gave more than all the energy absorbed so far (docs/control.md,
"Beyond the paper", gives the proof sketch).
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
    """Meters the energy that stiffness changes and the supervisor cost, and refuses what it
    cannot pay.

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
        #: R: energy dissipated that the tank did not keep (the share beyond ``intake``, what
        #: it spilled when full), less what paid for the supervisor's changes, [J].
        self.reserve_j = 0.0
        #: Energy the tank could not take in because it was full, [J] (it went to R).
        self.spilled_j = 0.0
        self.refused_j = 0.0
        #: Energy drawn by what the law's balance does not explain (the supervisor's changes
        #: of the command, the discretisation), net of what was credited back, [J].
        self.drawn_j = 0.0
        #: Storage released by lowering K below the schedule's wish to refill the tank, [J].
        self.released_j = 0.0
        #: U: energy the safety supervisor's changes of the command put into the account that
        #: neither R, nor the tank, nor the storage could pay, [J].
        self.supervisor_unpaid_j = 0.0
        #: All the energy the supervisor's changes put into the account (paid or not) [J].
        self.supervisor_drawn_j = 0.0
        #: The largest shortfall below the floor left after :meth:`limit_stiffness` [J]:
        #: 0 while the guarantee holds.
        self.deficit_j = 0.0
        self._supervisor_draw = 0.0

    def _take(self, energy_j: float) -> None:
        """Add ``energy_j`` >= 0, spilling what exceeds the capacity into R."""
        room = self.params.capacity_j - self.energy_j
        taken = min(energy_j, max(0.0, room))
        self.energy_j += taken
        self.spilled_j += energy_j - taken
        self.reserve_j += energy_j - taken

    def _dissipated(self, energy_j: float) -> None:
        """``energy_j`` >= 0 dissipated: ``intake`` of it to the tank, the rest to R."""
        share = self.params.intake * energy_j
        self.reserve_j += energy_j - share
        self._take(share)

    def charge(self, dissipated_j: float) -> None:
        """Take in ``intake`` of the energy the damping dissipated over a tick (the rest: R)."""
        self._dissipated(max(0.0, dissipated_j))

    def draw(self, energy_j: float, supervisor: bool = False) -> None:
        """Pay ``energy_j`` that entered the account outside the law's balance (> 0), from R
        first, then from the tank; what left it (< 0: dissipated beyond the estimate) is
        taken in as dissipation.

        The level may go below the floor here; the next :meth:`limit_stiffness` restores it
        from the storage, and what it cannot restore of a draw made ``supervisor`` (the safety
        supervisor changed the command over the tick) is booked as
        :attr:`supervisor_unpaid_j` instead of leaving the tank below its floor.
        """
        self.drawn_j += energy_j
        self._supervisor_draw = 0.0
        if energy_j < 0.0:
            self._dissipated(-energy_j)
            return
        if supervisor:
            self.supervisor_drawn_j += energy_j
        from_reserve = min(energy_j, self.reserve_j)
        self.reserve_j -= from_reserve
        rest = energy_j - from_reserve
        self.energy_j -= rest
        self._supervisor_draw = rest if supervisor else 0.0

    def limit_stiffness(
        self, k_now: Vector, k_wanted: Vector, error: Vector, lowerable: Vector | None = None
    ) -> Vector:
        """The stiffness the tank can pay for: rises are scaled down to what it holds.

        Lowering K releases ``1/2 |dK| e^2`` back into the tank (beyond its capacity: into
        R). When the tank is below its floor even so (a draw emptied it), the stiffness of
        the ``lowerable`` axes (default: all) is lowered further, by one fraction on all of
        them, until the storage released refills the tank to its floor, K = 0 at most.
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
        if need > 0.0 and need > available:
            scale = max(0.0, available) / need
            k[rises] = k_now[rises] + scale * (k_wanted[rises] - k_now[rises])
            self.refused_j += need - max(0.0, available)
        paid = float(np.sum(0.5 * (k - k_now) * e2))
        energy = self.energy_j - paid
        short = self.params.floor_j - energy
        if short > 0.0:
            axes = np.ones(k.shape, bool) if lowerable is None else np.asarray(lowerable, bool)
            releasable = float(np.sum(0.5 * k[axes] * e2[axes]))
            if releasable > 0.0:
                fraction = min(1.0, short / releasable)
                k[axes] *= 1.0 - fraction
                energy += fraction * releasable
                self.released_j += fraction * releasable
            short = self.params.floor_j - energy
            booked = min(max(short, 0.0), self._supervisor_draw)
            self.supervisor_unpaid_j += booked
            energy += booked
            self.deficit_j = max(self.deficit_j, self.params.floor_j - energy)
        self._supervisor_draw = 0.0
        over = energy - self.params.capacity_j
        if over > 0.0:
            self.spilled_j += over
            self.reserve_j += over
            energy = self.params.capacity_j
        self.energy_j = energy
        return k
