"""The fast dyad simulator: table, hand servo, wrist sensing, partner, walls.

``DyadSimulator`` is imported lazily (it imports the scenario package). The robot's and the
table's parameters live in ``cocarry.scene`` and are re-exported here for older imports.
"""

from typing import TYPE_CHECKING, Any

from cocarry.scene.robot_parameters import RobotParameters
from cocarry.scene.table_parameters import TableParameters
from cocarry.simulation.dyad.force_sensor import ForceSensor
from cocarry.simulation.dyad.hand_servo import HandServo
from cocarry.simulation.dyad.table_body import TableBody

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
