"""One injected fault of a scenario's ``[[faults]]`` list: what fails, when, and by how much."""

from __future__ import annotations

from dataclasses import dataclass

from cocarry.errors import InvalidParameter
from cocarry.parameters import Parameters, param

#: Fault kinds, and the unit of their ``value`` (None: the kind takes no value).
FAULT_KINDS: dict[str, str | None] = {
    "force_nan": None,
    "force_dropout": None,
    "force_spike": "N",
    "force_bias": "N",
    "force_drift": "N",
    "force_stuck": None,
    "walking_solver_failure": None,
    "partner_freeze": None,
    "partner_release": None,
    "input_loss": None,
}
#: The wrench components a force fault may act on.
FAULT_AXES = ("x", "y", "z", "yaw")


@dataclass(frozen=True)
class Fault(Parameters):
    """A fault active from ``start_s`` for ``duration_s`` (simulated time).

    Kinds: ``force_nan`` (NaN enters the sensor, inside its filter), ``force_dropout`` (the
    sensor reads zero), ``force_spike`` and ``force_bias`` (``value`` [N] added on ``axis``
    before the sensor's filter), ``force_drift`` (the sensor's offset on ``axis`` grows
    linearly from 0 at ``start_s`` to ``value`` [N] at ``start_s + duration_s`` and then stays
    there: a drifted offset does not return by itself), ``force_stuck`` (the reading freezes
    at its last value), ``walking_solver_failure`` (every walking QP solve fails),
    ``partner_freeze`` (the partner stops and holds the table where it is),
    ``partner_release`` (the partner lets go), ``input_loss`` (the leader's device is lost).
    """

    kind: str = param("force_nan", "-", "what fails", choices=list(FAULT_KINDS))
    start_s: float = param(5.0, "s", "when it starts", ge=0.0, le=3600.0)
    duration_s: float = param(0.1, "s", "how long it lasts", gt=0.0, le=3600.0)
    value: float | None = param(
        None,
        "N",
        "size of a force_spike or force_bias; the offset a force_drift reaches at its end",
        ge=-1000.0,
        le=1000.0,
    )
    axis: str = param(
        "x", "-", "component of a force_spike, force_bias or force_drift", choices=FAULT_AXES
    )

    def validate(self) -> None:
        unit = FAULT_KINDS[self.kind]
        if unit is not None and self.value is None:
            raise InvalidParameter("value", None, f"a number in [{unit}] for kind {self.kind!r}")
        if unit is None and self.value is not None:
            raise InvalidParameter("value", self.value, f"no value for kind {self.kind!r}")

    @property
    def end_s(self) -> float:
        return self.start_s + self.duration_s

    def active(self, time_s: float) -> bool:
        return self.start_s <= time_s < self.end_s

    def drift_n(self, time_s: float) -> float:
        """A ``force_drift``'s offset at ``time_s`` [N]: 0 before, a ramp, then ``value``."""
        if self.value is None or time_s < self.start_s:
            return 0.0
        return self.value * min(1.0, (time_s - self.start_s) / self.duration_s)
