"""The fast dyad simulator: table, hand servo, wrist sensing, partner, walls.

``DyadSimulator`` is imported lazily: scenarios import this package's parameter sets, and the
simulator imports scenarios.
"""

from typing import TYPE_CHECKING, Any

from cocarry.simulation.dyad.force_sensor import ForceSensor
from cocarry.simulation.dyad.hand_servo import HandServo
from cocarry.simulation.dyad.robot_parameters import RobotParameters
from cocarry.simulation.dyad.table_body import TableBody, TableParameters

if TYPE_CHECKING:
    from cocarry.simulation.dyad.dyad_simulator import DyadSimulator


def __getattr__(name: str) -> Any:
    if name == "DyadSimulator":
        from cocarry.simulation.dyad.dyad_simulator import DyadSimulator

        return DyadSimulator
    raise AttributeError(name)


__all__ = [
    "DyadSimulator",
    "ForceSensor",
    "HandServo",
    "RobotParameters",
    "TableBody",
    "TableParameters",
]
